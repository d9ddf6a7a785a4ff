#include "soarsim/planner/thermal_access.hpp"

#include <algorithm>
#include <cmath>

namespace soarsim::planner {

double ClimbSlot::z_at(double t_s) const {
  return std::min(top_m, entry_z_m + climb_rate_mps * std::max(0.0, t_s - entry_s));
}

bool slots_compatible(const ClimbSlot& a, const ClimbSlot& b, double d_safety_m) {
  if (a.thermal != b.thermal || a.uav == b.uav) return true;
  const double start = std::max(a.entry_s, b.entry_s);
  const double end = std::min(a.exit_s(), b.exit_s());
  if (start > end) return true;  // never in the thermal together
  // Both altitudes are linear (then flat at the top) over [start, end]: the gap is
  // piecewise linear, so its sign and size at the ends and at the kinks decide.
  std::vector<double> times = {start, end};
  for (const double t : {a.exit_s(), b.exit_s()}) {
    if (t > start && t < end) times.push_back(t);
  }
  double sign = 0.0;
  for (const double t : times) {
    const double gap = a.z_at(t) - b.z_at(t);
    if (std::abs(gap) < d_safety_m) return false;
    const double s = gap > 0.0 ? 1.0 : -1.0;
    if (sign != 0.0 && s != sign) return false;  // they cross
    sign = s;
  }
  return true;
}

bool keeps_clear_of(const ClimbSlot& mine, const ClimbSlot& other, double now_s) {
  if (other.entry_s <= now_s) return true;  // a climb begun cannot make way
  return other.queued_s != mine.queued_s ? other.queued_s < mine.queued_s : other.uav < mine.uav;
}

std::optional<ClimbSlot> earliest_safe_slot(const ClimbRequest& r,
                                            std::span<const ClimbSlot> others, double d_safety_m) {
  const auto slot_at = [&](double entry_s) {
    ClimbSlot s;
    s.uav = r.uav;
    s.thermal = r.thermal;
    s.entry_s = entry_s;
    s.entry_z_m = r.arrival_z_m - r.sink_mps * (entry_s - r.arrival_s);
    s.climb_rate_mps = r.climb_rate_mps;
    s.top_m = r.top_m;
    s.queued_s = r.queued_s;
    return s;
  };
  if (std::none_of(others.begin(), others.end(),
                   [&](const ClimbSlot& o) { return o.thermal == r.thermal; })) {
    // Nobody else in this thermal: enter on arrival.
    const ClimbSlot s = slot_at(r.arrival_s);
    if (s.entry_z_m < r.lowest_entry_z_m || s.entry_z_m >= s.top_m) return std::nullopt;
    return s;
  }
  const double checked_m = r.keeps_place ? d_safety_m : d_safety_m + r.margin_m;
  const auto safe = [&](const ClimbSlot& s) {
    return std::all_of(others.begin(), others.end(),
                       [&](const ClimbSlot& o) { return slots_compatible(s, o, checked_m); });
  };
  // Candidate entry times: now, when each other climber has risen d_safety (and
  // the margin) above where this one would be, and when each leaves.
  const double behind_m = d_safety_m + r.margin_m;
  std::vector<double> candidates = {r.arrival_s};
  for (const ClimbSlot& o : others) {
    if (o.thermal != r.thermal) continue;
    candidates.push_back(o.exit_s() + 1e-6);
    // o.z_at(t) = arrival_z - sink (t - arrival) + d  =>  linear in t while o climbs.
    const double rate = o.climb_rate_mps + r.sink_mps;
    const double t = (r.arrival_z_m + r.sink_mps * r.arrival_s + behind_m - o.entry_z_m +
                      o.climb_rate_mps * o.entry_s) / rate;
    if (t > r.arrival_s) candidates.push_back(t + 1e-6);
  }
  std::sort(candidates.begin(), candidates.end());
  for (const double t : candidates) {
    if (t < r.arrival_s) continue;
    const ClimbSlot s = slot_at(t);
    if (s.entry_z_m < r.lowest_entry_z_m) return std::nullopt;
    if (s.entry_z_m >= s.top_m) return std::nullopt;
    if (safe(s)) return s;
  }
  return std::nullopt;
}

void ThermalAccess::set(UavId uav, std::vector<ClimbSlot> slots) {
  std::erase_if(slots_, [&](const ClimbSlot& s) { return s.uav == uav; });
  slots_.insert(slots_.end(), slots.begin(), slots.end());
  std::sort(slots_.begin(), slots_.end(), [](const ClimbSlot& a, const ClimbSlot& b) {
    return a.uav != b.uav ? a.uav < b.uav : a.entry_s < b.entry_s;
  });
}

void ThermalAccess::rename(ThermalId from, ThermalId to) {
  for (ClimbSlot& s : slots_) {
    if (s.thermal == from) s.thermal = to;
  }
}

std::vector<ClimbSlot> ThermalAccess::others_in(ThermalId thermal, UavId uav) const {
  std::vector<ClimbSlot> out;
  for (const ClimbSlot& s : slots_) {
    if (s.thermal == thermal && s.uav != uav) out.push_back(s);
  }
  return out;
}

namespace {

/// upper holds lower's climb level under rule.
bool holds_below(const StackedUav& lower, std::size_t lower_index, const StackedUav& upper,
                 std::size_t upper_index, const ClimbStackRule& rule) {
  const double above_m = upper.position_m.z() - lower.position_m.z();
  if (above_m < 0.0 || (above_m == 0.0 && upper_index < lower_index) || above_m >= rule.vertical_gap_m) {
    return false;
  }
  // Two circling in one thermal come close every orbit: no horizontal test. Nor
  // for two on orbits that come within reach of each other, once a turn.
  const bool same_thermal = lower.circling_in.valid() && lower.circling_in == upper.circling_in;
  const bool orbits_meet =
      lower.orbit_radius_m > 0.0 && upper.orbit_radius_m > 0.0 &&
      (upper.orbit_centre_m - lower.orbit_centre_m).norm() - lower.orbit_radius_m - upper.orbit_radius_m <
          rule.horizontal_reach_m;
  const bool entering_over = upper.entering.valid() && upper.entering == lower.circling_in &&
                             lower.orbit_radius_m > 0.0 &&
                             (horizontal(upper.position_m) - lower.orbit_centre_m).norm() - lower.orbit_radius_m <
                                 rule.horizontal_reach_m;
  const double dx = upper.position_m.x() - lower.position_m.x();
  const double dy = upper.position_m.y() - lower.position_m.y();
  if (!same_thermal && !orbits_meet && !entering_over && std::hypot(dx, dy) >= rule.horizontal_reach_m) return false;
  return above_m < rule.minimum_gap_m ||
         upper.climb_rate_mps < rule.nominal_climb_rate_mps - rule.keep_ahead_margin_mps;
}

}  // namespace

std::vector<std::optional<HeldClimb>> held_climbs(std::span<const StackedUav> uavs,
                                                  const ClimbStackRule& rule) {
  std::vector<std::optional<HeldClimb>> held(uavs.size());
  for (std::size_t lower = 0; lower < uavs.size(); ++lower) {
    if (!uavs[lower].active || !uavs[lower].climbing) continue;
    for (std::size_t upper = 0; upper < uavs.size(); ++upper) {
      if (upper == lower || !uavs[upper].active) continue;
      if (holds_below(uavs[lower], lower, uavs[upper], upper, rule)) {
        held[lower] = HeldClimb{uavs[upper].uav, uavs[upper].position_m.z() - uavs[lower].position_m.z()};
        break;
      }
    }
  }
  return held;
}

std::vector<bool> climbs_making_way(std::span<const StackedUav> uavs,
                                    std::span<const std::optional<HeldClimb>> held, const ClimbStackRule& rule) {
  std::vector<bool> out(uavs.size(), false);
  for (std::size_t upper = 0; upper < uavs.size(); ++upper) {
    const StackedUav& u = uavs[upper];
    if (!u.active || !u.circling_in.valid() || u.climb_age_s < rule.make_way_after_s || !(u.climb_rate_mps < 0.0)) {
      continue;
    }
    out[upper] = std::any_of(held.begin(), held.end(),
                             [&](const std::optional<HeldClimb>& h) { return h && h->above == u.uav; });
  }
  return out;
}

}  // namespace soarsim::planner
