// soarsim view FILE [--out PAGE.html] [--flight K] [--trail S]: the replay page of
// a run file, of a flight file (soarsim igc --out), or of an IGC log itself
// (analysed as soarsim igc does, with its defaults).

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "soarsim/flightlog/analysis.hpp"
#include "soarsim/flightlog/igc.hpp"
#include "soarsim/sim/flight_file.hpp"
#include "soarsim/sim/replay_page.hpp"
#include "soarsim/sim/run_output.hpp"

namespace soarsim::app {
namespace {

struct ViewOptions {
  std::string file;
  std::string out;
  int flight = 1;
  double trail_s = 120.0;
};

bool is_igc(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".igc";
}

/// The page of an IGC log: its flight analysed as `soarsim igc` does (total
/// energy, default parameters), through a flight file beside the page, removed after.
std::string igc_page(const ViewOptions& o, const std::string& out, const sim::ReplayOptions& options,
                     sim::ReplayPageStats& stats) {
  namespace fl = flightlog;
  const fl::IgcFile file = fl::read_igc(o.file);
  const fl::FlightAnalysis a = fl::analyse_flight(fl::read_flight(file, o.flight - 1));
  const std::string flight_file = out + ".flight.tmp-" + std::to_string(::getpid());
  sim::write_flight_file(flight_file, o.file, a, fl::AltitudeSignal::total_energy);
  try {
    std::string page = sim::replay_page(flight_file, options, &stats);
    std::filesystem::remove(flight_file);
    return page;
  } catch (...) {
    std::filesystem::remove(flight_file);
    throw;
  }
}

int view(const ViewOptions& o) {
  if (!output_file_usable(o.out)) return kExitBadInput;
  const std::string out =
      o.out.empty() ? std::filesystem::path(o.file).replace_extension(".html").string() : o.out;
  sim::ReplayOptions options;
  options.trail_s = o.trail_s;
  sim::ReplayPageStats stats;
  std::string page;
  try {
    page = is_igc(o.file) ? igc_page(o, out, options, stats) : sim::replay_page(o.file, options, &stats);
  } catch (const std::runtime_error& e) {  // not a run, flight or IGC file (IgcError too): bad input
    print_error(e.what());
    return kExitBadInput;
  }
  sim::write_text_atomically(out, page);
  std::cout << "soarsim view " << o.file << "\n"
            << (stats.flight ? "a real flight" : "a run") << ": " << stats.uavs << " track(s), "
            << stats.track_samples << " samples (every " << stats.track_stride << "), " << stats.frames
            << " wind-map frames, " << stats.events << " events\n"
            << "output      " << out << " (" << stats.bytes / 1024 << " KiB)\n";
  return kExitOk;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Write a self-contained HTML page that replays a run file, a flight file or an IGC log.");
  cmd->add_option("file", o->file, "Run file (HDF5), flight file (soarsim igc --out) or IGC log (.igc)")->required();
  cmd->add_option("--flight", o->flight, "For an IGC log: which flight of the file (1-based, default 1)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--out", o->out, "The page (default: the file's name with .html)");
  cmd->add_option("--trail", o->trail_s, "Seconds of track drawn behind each UAV (default 120)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 1e7));
  return [o] { return view(*o); };
}

}  // namespace soarsim::app
