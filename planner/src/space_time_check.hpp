#pragma once
// Validity of planned UAV states in space-time (private to planner/): each
// state above the minimum altitude; inside the area (a UAV that starts outside
// it no farther out than its start and one full-bank turn's radius: the most a
// turn back in can swing out), and, for a UAV that starts where it can still
// turn away from the edges, still so: one the autopilot's fence guard can turn
// away from them without leaving (planner/fence_guard.hpp, in the problem's
// wind), so that a maneuver never passes, or ends, where the UAV must leave the
// area whatever it flies next; and clear of the obstacles (traffic and UAVs
// planned before, as predicted paths) and of the other planned states at the
// same time, by the separation minima plus a margin for the distance flown
// between checks. A pair that starts closer than that (it can: the planner is
// called on a conflict, and lift nobody knew of moves a glider) must open its
// horizontal distance back up instead: no closer than at the start, and the
// minimum back in full after recovery_s; its vertical gap is not its to choose.

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/planner/fence_guard.hpp"
#include "soarsim/planner/path_index.hpp"

namespace soarsim::planner {

class SpaceTimeCheck {
 public:
  /// recovery_s: how long a pair that starts within the minima has to open its
  /// horizontal distance back up (0: such a start is invalid, the paper's rule).
  SpaceTimeCheck(const DeconflictionProblem& p, double margin_m, std::vector<PredictedPath> obstacles,
                 double recovery_s)
      : problem_(p),
        obstacles_(std::move(obstacles)),
        guard_(p.area ? std::optional<FenceGuard>(std::in_place, *p.area, p.glider.airspeed_mps, p.max_turn_rate_radps)
                      : std::nullopt),
        minima_{p.separation.horizontal_m + margin_m, p.separation.vertical_m + margin_m},
        index_(obstacles_, {minima_.horizontal_m, minima_.vertical_m + largest_spread_m(p)}),
        recovery_s_(recovery_s) {
    if (recovery_s_ > 0.0) note_starts_within_minima();
    for (std::size_t a = 0; a < p.uavs.size(); ++a) {
      allowed_out_m_.push_back(allowance_m(a));
      const TimedState& start = p.uavs[a].start;
      recover_.push_back(guard_ && allowed_out_m_.back() == 0.0 &&
                         guard_->recoverable(horizontal(start.position_m), start.heading_rad, p.wind_mps));
    }
  }

  /// Whether UAV a of the problem starts inside the area (its samples are drawn there).
  bool area_applies(std::size_t a) const {
    return problem_.area.has_value() && problem_.area->contains(horizontal(problem_.uavs[a].start.position_m));
  }

  /// How far out of the area UAV a's states may be: 0 if it starts inside; for
  /// a UAV already out, as far as it is plus a full-bank turn's radius (a turn
  /// back in swings out by at most that); infinite without an area.
  double allowed_out_m(std::size_t a) const { return allowed_out_m_[a]; }

  /// What a state breaks first, if anything.
  enum class Verdict { valid, below_minimum, outside_area, separation };

  /// A state of problem UAV a against the altitude, the area (at most
  /// allowed_out_m(a) out; inside and recoverable for a UAV that starts so: one
  /// whose start is inside but past recovery, the guard already escaping, is
  /// held inside only) and the obstacles.
  Verdict verdict(const TimedState& s, std::size_t a) const {
    if (s.position_m.z() < problem_.glider.min_altitude_m) return Verdict::below_minimum;
    if (problem_.area) {
      const Vec2 p = horizontal(s.position_m);
      const double allowed_out_m = allowed_out_m_[a];
      const bool out =
          allowed_out_m == 0.0
              ? !problem_.area->contains(p) || (recover_[a] && !guard_->recoverable(p, s.heading_rad, problem_.wind_mps))
              : problem_.area->distance_outside_m(p) > allowed_out_m;
      if (out) return Verdict::outside_area;
    }
    // Only the obstacles near it then (PathIndex), each at its position at s's time.
    const double own_spread_m = spread_m(a, s.t_s);
    const bool lost = index_.any(s.position_m, s.t_s, [&](std::size_t k) {
      const Place o = place_at(obstacles_[k].samples, s.t_s);
      SeparationMinima m = minima_at(start_gap_m(a, problem_.uavs.size() + k), s.t_s);
      m.vertical_m += own_spread_m + o.vertical_spread_m;
      return separation_lost(s.position_m, o.position_m, m);
    });
    return lost ? Verdict::separation : Verdict::valid;
  }

  bool valid(const TimedState& s, std::size_t a) const { return verdict(s, a) == Verdict::valid; }

  /// The states of several UAVs (agents[i] is problem UAV uav_index[i]) at one
  /// time; a UAV done (at its goal) is no longer checked.
  bool valid(const std::vector<TimedState>& agents, const std::vector<bool>& done,
             const std::vector<std::size_t>& uav_index) const {
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (done[i]) continue;
      if (!valid(agents[i], uav_index[i])) return false;
      for (std::size_t j = i + 1; j < agents.size(); ++j) {
        if (done[j]) continue;
        SeparationMinima m = minima_at(start_gap_m(uav_index[i], uav_index[j]), agents[i].t_s);
        m.vertical_m += spread_m(uav_index[i], agents[i].t_s) + spread_m(uav_index[j], agents[j].t_s);
        if (separation_lost(agents[i].position_m, agents[j].position_m, m)) return false;
      }
    }
    return true;
  }

  const DeconflictionProblem& problem() const { return problem_; }

 private:
  /// How far problem UAV a's altitude at t_s may be off (DeconflictionUav::vertical_doubt_mps).
  double spread_m(std::size_t a, double t_s) const {
    const DeconflictionUav& u = problem_.uavs[a];
    return vertical_spread_m(u.vertical_doubt_mps, u.vertical_doubt_s, t_s - u.start.t_s);
  }

  /// The most any problem UAV's altitude may ever be off: the obstacles' index
  /// reaches that much further vertically (theirs are in their samples).
  static double largest_spread_m(const DeconflictionProblem& p) {
    double most = 0.0;
    for (const DeconflictionUav& u : p.uavs) most = std::max(most, std::abs(u.vertical_doubt_mps) * u.vertical_doubt_s);
    return most;
  }

  double allowance_m(std::size_t a) const {
    if (!problem_.area) return std::numeric_limits<double>::infinity();
    const double out_m = problem_.area->distance_outside_m(horizontal(problem_.uavs[a].start.position_m));
    if (out_m <= 0.0) return 0.0;
    return out_m + problem_.glider.airspeed_mps / problem_.max_turn_rate_radps;
  }

  /// Problem UAV a and party b (a problem UAV, or problem().uavs.size() + an
  /// obstacle's index): their horizontal distance at the start if they start
  /// within the checked minima, else negative.
  double start_gap_m(std::size_t a, std::size_t b) const {
    if (start_gaps_.empty()) return -1.0;
    const auto it = std::find_if(start_gaps_.begin(), start_gaps_.end(), [&](const StartGap& g) {
      return (g.a == a && g.b == b) || (g.a == b && g.b == a);
    });
    return it == start_gaps_.end() ? -1.0 : it->horizontal_m;
  }

  /// The minima at t_s for a pair that started gap_m apart (negative: apart).
  SeparationMinima minima_at(double gap_m, double t_s) const {
    if (gap_m < 0.0) return minima_;
    const double f = std::clamp((t_s - start_s_) / recovery_s_, 0.0, 1.0);
    return {gap_m + f * (minima_.horizontal_m - gap_m), minima_.vertical_m};
  }

  void note_starts_within_minima() {
    const std::size_t n = problem_.uavs.size();
    start_s_ = problem_.uavs.front().start.t_s;
    for (std::size_t a = 0; a < n; ++a) {
      const Vec3& here = problem_.uavs[a].start.position_m;
      const auto note = [&](std::size_t b, const Vec3& there) {
        if (separation_lost(here, there, minima_)) start_gaps_.push_back({a, b, horizontal(here - there).norm()});
      };
      for (std::size_t b = a + 1; b < n; ++b) note(b, problem_.uavs[b].start.position_m);
      for (std::size_t k = 0; k < obstacles_.size(); ++k) {
        const Trajectory& t = obstacles_[k].samples;
        if (!t.empty() && t.front().t_s <= start_s_ && start_s_ <= t.back().t_s) note(n + k, place_at(t, start_s_).position_m);
      }
    }
  }

  /// Where a path is at a time, and how far its altitude may be off there.
  struct Place {
    Vec3 position_m;
    double vertical_spread_m;
  };
  /// The place on t at t_s, linear between samples (t_s within t's span).
  static Place place_at(const Trajectory& t, double t_s) {
    const auto it = std::upper_bound(t.begin(), t.end(), t_s, [](double v, const TimedState& x) { return v < x.t_s; });
    if (it == t.end()) return {t.back().position_m, t.back().vertical_spread_m};
    if (it == t.begin()) return {t.front().position_m, t.front().vertical_spread_m};
    const TimedState& a = *(it - 1);
    const double f = (t_s - a.t_s) / (it->t_s - a.t_s);
    return {a.position_m + f * (it->position_m - a.position_m),
            a.vertical_spread_m + f * (it->vertical_spread_m - a.vertical_spread_m)};
  }

  const DeconflictionProblem& problem_;
  std::vector<PredictedPath> obstacles_;
  std::optional<FenceGuard> guard_;  ///< with an area
  SeparationMinima minima_;
  PathIndex index_;
  double recovery_s_ = 0.0;  ///< 0: a pair that starts within the minima is invalid
  double start_s_ = 0.0;
  struct StartGap {
    std::size_t a, b;  ///< as start_gap_m's
    double horizontal_m;
  };
  std::vector<StartGap> start_gaps_;  ///< the pairs that start within the minima
  std::vector<double> allowed_out_m_;  ///< per problem UAV: allowed_out_m
  std::vector<bool> recover_;          ///< per problem UAV: its states must be recoverable
};

}  // namespace soarsim::planner
