#pragma once
/// @file
/// `soarsim view`: a run file (or a real flight's file, `soarsim igc --out`) as
/// one self-contained HTML page that replays it: all code and data inlined, no
/// network. The page's code is sim/viewer/replay.html; this fills in its data:
///
///   - tracks, decimated to at most max_track_samples in all (every k-th sample,
///     k the same for every UAV, and each track's last);
///   - the true wind map (thermals and noise) at frames every
///     max(min_frame_period_s, duration / max_frames) seconds, at the mean
///     altitude of the UAVs in flight then, block-averaged to at most
///     max_cells_per_side cells a side and quantised to 8 bits per frame;
///   - the believed thermals (first detections, identifications and
///     refinements, until forgotten), PoIs and their visits, deconfliction
///     maneuvers, and the events of the timeline (detections, identifications,
///     conflicts, losses of separation, failures, visits).

#include <cstddef>
#include <string>

namespace soarsim::sim {

struct ReplayOptions {
  std::size_t max_track_samples = 150000;
  double min_frame_period_s = 30.0;
  std::size_t max_frames = 120;
  std::size_t max_cells_per_side = 128;
  double trail_s = 120.0;  ///< how much of each track is drawn behind the UAV
};

/// What a page holds, for the command's report and tests.
struct ReplayPageStats {
  std::size_t bytes = 0;
  std::size_t uavs = 0;
  std::size_t track_samples = 0;  ///< after decimation
  std::size_t track_stride = 1;
  std::size_t frames = 0;
  std::size_t events = 0;
  bool flight = false;  ///< a real flight's file, not a run's
};

/// The page for the run or flight file at path. @throws std::runtime_error
/// naming the file and what in it is missing or unreadable
std::string replay_page(const std::string& path, const ReplayOptions& options = {}, ReplayPageStats* stats = nullptr);

}  // namespace soarsim::sim
