#include "soarsim/planner/path_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace soarsim::planner {
namespace {

/// A cell about as wide as a piece with its reach on both sides.
constexpr double kMinCell_m = 50.0;

}  // namespace

PathIndex::PathIndex(std::span<const PredictedPath> paths, const SeparationMinima& reach) : reach_(reach) {
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const Trajectory& t = paths[k].samples;
    for (std::size_t first = 0; first < t.size(); first += kSamplesPerPiece) {
      const std::size_t last = std::min(first + kSamplesPerPiece, t.size() - 1);
      Piece piece;
      piece.path = static_cast<std::uint32_t>(k);
      piece.t0_s = t[first].t_s;
      piece.t1_s = t[last].t_s;
      piece.lo = piece.hi = t[first].position_m;
      for (std::size_t i = first; i <= last; ++i) {
        // An altitude that may be off (vertical_spread_m) reaches that much further.
        const Vec3 spread(0.0, 0.0, t[i].vertical_spread_m);
        piece.lo = piece.lo.cwiseMin(t[i].position_m - spread);
        piece.hi = piece.hi.cwiseMax(t[i].position_m + spread);
      }
      if (piece.lo.allFinite() && piece.hi.allFinite()) pieces_.push_back(piece);
      if (last + 1 >= t.size()) break;
    }
  }
  if (pieces_.empty()) return;
  // The grid covers every piece with its reach.
  const double h = reach_.horizontal_m;
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  x0_m_ = y0_m_ = std::numeric_limits<double>::infinity();
  for (const Piece& p : pieces_) {
    x0_m_ = std::min(x0_m_, p.lo.x() - h);
    y0_m_ = std::min(y0_m_, p.lo.y() - h);
    x1 = std::max(x1, p.hi.x() + h);
    y1 = std::max(y1, p.hi.y() + h);
  }
  const double extent = std::max(x1 - x0_m_, y1 - y0_m_);
  cell_m_ = std::max({kMinCell_m, 2.0 * h, extent / static_cast<double>(kMaxCellsPerAxis - 1)});
  nx_ = static_cast<std::int64_t>((x1 - x0_m_) / cell_m_) + 1;
  ny_ = static_cast<std::int64_t>((y1 - y0_m_) / cell_m_) + 1;
  // Every cell a piece's reach overlaps (closed, so a point on its edge is in).
  const auto cells = [&](const Piece& p, auto&& each) {
    const auto ix = [&](double x) { return std::clamp<std::int64_t>(static_cast<std::int64_t>((x - x0_m_) / cell_m_), 0, nx_ - 1); };
    const auto iy = [&](double y) { return std::clamp<std::int64_t>(static_cast<std::int64_t>((y - y0_m_) / cell_m_), 0, ny_ - 1); };
    for (std::int64_t y = iy(p.lo.y() - h); y <= iy(p.hi.y() + h); ++y) {
      for (std::int64_t x = ix(p.lo.x() - h); x <= ix(p.hi.x() + h); ++x) each(y * nx_ + x);
    }
  };
  offsets_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
  for (const Piece& p : pieces_) cells(p, [&](std::int64_t c) { ++offsets_[static_cast<std::size_t>(c) + 1]; });
  for (std::size_t c = 1; c < offsets_.size(); ++c) offsets_[c] += offsets_[c - 1];
  entries_.resize(offsets_.back());
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::uint32_t k = 0; k < pieces_.size(); ++k) {
    cells(pieces_[k], [&](std::int64_t c) { entries_[fill[static_cast<std::size_t>(c)]++] = k; });
  }
}

}  // namespace soarsim::planner
