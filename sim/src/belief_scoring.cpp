#include "soarsim/sim/belief_scoring.hpp"

#include <algorithm>
#include <limits>

namespace soarsim::sim {
namespace {

void note_once(std::vector<std::int64_t>& seen, std::int64_t id) {
  if (std::find(seen.begin(), seen.end(), id) == seen.end()) seen.push_back(id);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

const thermals::truth::Thermal* BeliefScorer::truth_near(const Vec2& centre_m, double t_s) const {
  const thermals::truth::Thermal* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const thermals::truth::Thermal& th : field_->living()) {
    if (!th.alive_at(t_s)) continue;
    const double d = (th.centre_at(t_s) - centre_m).norm();
    if (d <= kTruthMatchRadii * th.radius_m + kTruthMatchMargin_m && d < best_d) {
      best_d = d;
      best = &th;
    }
  }
  return best;
}

BeliefScorer::Scored BeliefScorer::score(const planner::ThermalUpdate& u) {
  const thermals::PassEstimate& pass = u.pass;
  const thermals::truth::Thermal* truth = truth_near(pass.centre_m, pass.t_s);
  ++detections_;
  if (truth == nullptr) {
    ++false_detections_;
  } else {
    note_once(detected_, truth->id.value());
  }
  Scored out;
  ThermalDetectedEvent& d = out.detected;
  d = ThermalDetectedEvent{u.t_s, u.uav, u.thermal.id, u.kind, pass.centre_m.x(), pass.centre_m.y(),
                           pass.strength_mps, pass.radius_m, pass.heading_rad,
                           truth != nullptr ? truth->id : ThermalId::none(), kNaN, kNaN, kNaN};
  if (truth != nullptr) {
    d.centre_error_m = (truth->centre_at(pass.t_s) - pass.centre_m).norm();
    d.strength_error_mps = pass.strength_mps - field_->peak_at(*truth, pass.t_s);
    d.radius_error_m = pass.radius_m - truth->radius_m;
  }
  if (u.kind != planner::ThermalUpdate::Kind::first_detection) out.identified = identification(u);
  return out;
}

// The belief after an identification or refinement, against the true thermal near it.
ThermalIdentifiedEvent BeliefScorer::identification(const planner::ThermalUpdate& u) {
  const double t = u.t_s;
  const planner::BelievedThermal& b = u.thermal;
  const Vec2 centre = b.centre_at(t);
  const thermals::truth::Thermal* matched = truth_near(centre, t);
  ThermalIdentifiedEvent e{t, u.uav, b.id, static_cast<std::int64_t>(b.passes), centre.x(), centre.y(),
                           b.strength_mps, b.radius_m, b.drift_mps.x(), b.drift_mps.y(),
                           ThermalId::none(), kNaN, kNaN, kNaN, kNaN};
  if (matched == nullptr) return e;
  note_once(identified_, matched->id.value());
  e.truth_id = matched->id;
  e.centre_error_m = (matched->centre_at(t) - centre).norm();
  e.strength_error_mps = b.strength_mps - field_->peak_at(*matched, t);
  e.radius_error_m = b.radius_m - matched->radius_m;
  e.drift_error_mps = (b.drift_mps - matched->drift_mps).norm();
  return e;
}

}  // namespace soarsim::sim
