#pragma once
/// @file
/// Predicted paths indexed in space and time, for the checks that ask, state
/// after state, whether a point at a time comes close to any of them (the
/// deconfliction planner's). Each path is cut into pieces of a few samples, each
/// piece's box is registered in the cells of a plane grid it comes within reach
/// of, and a query looks only at its own cell's pieces whose span holds its time:
/// a cost set by the local traffic, not by the team's size. The answer is exact:
/// every path whose linear interpolation at t is within reach of the point is
/// among the candidates (others may be too).

#include <cstdint>
#include <span>
#include <vector>

#include "soarsim/planner/conflict.hpp"

namespace soarsim::planner {

class PathIndex {
 public:
  /// reach: how near counts (horizontal in both plane axes, and vertical).
  PathIndex(std::span<const PredictedPath> paths, const SeparationMinima& reach);

  /// Whether pred(k) holds for a path k that may be within reach of p at t_s;
  /// pred sees each such path at most once and the first true ends the search.
  template <class Pred>
  bool any(const Vec3& p, double t_s, Pred&& pred) const {
    const std::int64_t cell = cell_of(p);
    if (cell < 0) return false;
    std::uint32_t last = kNoPath;
    for (std::uint32_t e = offsets_[cell]; e < offsets_[cell + 1]; ++e) {
      const Piece& piece = pieces_[entries_[e]];
      if (piece.path == last || t_s < piece.t0_s || t_s > piece.t1_s || piece.clear_of(p, reach_)) continue;
      last = piece.path;
      if (pred(static_cast<std::size_t>(piece.path))) return true;
    }
    return false;
  }

  /// Samples per piece (its last is the next piece's first).
  static constexpr std::size_t kSamplesPerPiece = 8;
  /// At most this many cells along each axis (wider cells for a wider extent).
  static constexpr std::int64_t kMaxCellsPerAxis = 256;

 private:
  static constexpr std::uint32_t kNoPath = 0xffffffffu;

  struct Piece {
    std::uint32_t path = 0;
    double t0_s = 0.0, t1_s = 0.0;
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    /// As SpaceTimeCheck's boxes: clear when at least the reach away on one axis.
    bool clear_of(const Vec3& p, const SeparationMinima& m) const {
      return p.x() <= lo.x() - m.horizontal_m || p.x() >= hi.x() + m.horizontal_m ||
             p.y() <= lo.y() - m.horizontal_m || p.y() >= hi.y() + m.horizontal_m ||
             p.z() <= lo.z() - m.vertical_m || p.z() >= hi.z() + m.vertical_m;
    }
  };

  /// The cell p is in, or -1 outside the grid (NaN included).
  std::int64_t cell_of(const Vec3& p) const {
    const double fx = (p.x() - x0_m_) / cell_m_, fy = (p.y() - y0_m_) / cell_m_;
    if (!(fx >= 0.0 && fx < static_cast<double>(nx_) && fy >= 0.0 && fy < static_cast<double>(ny_))) return -1;
    return static_cast<std::int64_t>(fy) * nx_ + static_cast<std::int64_t>(fx);
  }

  SeparationMinima reach_;
  std::vector<Piece> pieces_;
  double x0_m_ = 0.0, y0_m_ = 0.0, cell_m_ = 1.0;
  std::int64_t nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> offsets_;  ///< per cell, into entries_ (CSR), one more than cells
  std::vector<std::uint32_t> entries_;  ///< piece indices, by cell, ascending within a cell
};

}  // namespace soarsim::planner
