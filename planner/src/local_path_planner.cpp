#include "soarsim/planner/local_path_planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/geometry.hpp"
#include "soarsim/common/tuning.hpp"
#include "soarsim/planner/ground_glide.hpp"
#include "soarsim/planner/guidance.hpp"
#include "soarsim/planner/wind_cost_to_go.hpp"
#include "soarsim/thermals/updraft.hpp"

namespace soarsim::planner {
namespace {

/// When a believed thermal's centre, inside the area at from_s, drifts out of it
/// (infinity if it never does).
double leaves_area_s(const BelievedThermal& t, double from_s, const PlanarBounds& area) {
  const Vec2 p = t.centre_at(from_s);
  double leaves = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) {
    const double v = t.drift_mps[k];
    if (v > 0.0) leaves = std::min(leaves, from_s + (area.max_m[k] - p[k]) / v);
    if (v < 0.0) leaves = std::min(leaves, from_s + (area.min_m[k] - p[k]) / v);
  }
  return leaves;
}


constexpr double kNotYet = std::numeric_limits<double>::quiet_NaN();  ///< a lazy value not yet worked out

/// A PoI, or the open thermal points of one believed thermal in flying order.
/// Thermal points move with their thermal's believed drift: entry and last are
/// where they are at the plan's time, drift_mps how they move.
struct Task {
  std::array<std::size_t, 3> points{};  ///< indices into the view's points
  int count = 0;
  Vec2 entry = Vec2::Zero();
  double line_m = 0.0;       ///< air distance flown from the entry to the last point
  PointId key;               ///< its first point: what the assigner holds
  mutable double limit_eta_s = -1.0;  ///< beat this ETA to take it from its holder; < 0: not yet known
  Vec2 last = Vec2::Zero();  ///< its last point
  mutable double onward_m = -1.0;  ///< air distance to the nearest usable thermal from last; < 0: not yet known
  mutable double to_go_s = kNotYet;  ///< what the wind adds to the tour left after it; NaN: not yet known
  bool thermal_points = false;     ///< a thermal's points, not a PoI
  Vec2 drift_mps = Vec2::Zero();   ///< zero for a PoI
  double now_s = 0.0;              ///< the time entry and last are given at

  Vec2 entry_at(double t_s) const { return entry + drift_mps * (t_s - now_s); }
  Vec2 last_at(double t_s) const { return last + drift_mps * (t_s - now_s); }
  /// The air distance from `from` at t_s to its entry (met on the way if it moves).
  double air_to_entry_m(const GroundGlide& ground, const Vec2& from, double t_s) const {
    return thermal_points ? ground.intercept_air_m(entry_at(t_s) - from, drift_mps)
                          : ground.air_m(from, entry);
  }
};

/// Thermal points carried out of the area are not flown: the UAV stays in it.
bool thermal_points_in_area(const Task& task, double entry_s, const PlannerView& view,
                            const GlidePerformance& glider) {
  if (!task.thermal_points || !view.area) return true;
  return view.area->contains(task.entry_at(entry_s)) &&
         view.area->contains(task.last_at(entry_s + task.line_m / glider.airspeed_mps));
}

/// A believed thermal the UAV could climb in.
struct Usable {
  const BelievedThermal* thermal = nullptr;
  double climb_rate_mps = 0.0;
  double exit_m = 0.0;
};

struct State {
  Vec2 position = Vec2::Zero();
  double z_m = 0.0;
  double t_s = 0.0;
};

struct Climb {
  int thermal = -1;  ///< index into the usable thermals
  double arrival_s = 0.0, arrival_z_m = 0.0;
  ClimbSlot slot;
};

struct Candidate {
  std::vector<Climb> climbs;  ///< in order
  int task = -1;              ///< the task it ends at, or -1 (a climb-only plan)
  double eta_s = kInf;        ///< at the task's entry
  double arrival_z_m = 0.0;
  double cost = kInf;         ///< ETA, less the value of altitude when it is scarce, plus the wind's cost to go
};

/// What the wind adds to the tour left after each task (0 in still air, or off).
WindCostToGo wind_cost_to_go(const std::vector<Task>& tasks, const PlannerView& view,
                             const LocalPlannerParams& params, const GlidePerformance& glider) {
  const Vec2 wind_mps = params.wind_cost_to_go ? view.wind_mps : Vec2::Zero();
  WindCostToGo to_go(wind_mps, glider.airspeed_mps);
  if (wind_mps.isZero()) return to_go;  // still air: nothing to add
  for (const Task& t : tasks) {
    to_go.include(t.entry);
    if (t.thermal_points) to_go.include(t.last);  // a PoI's is its entry
  }
  return to_go;
}

class Search {
 public:
  Search(const LocalPlannerParams& params, const GlidePerformance& glider, const PlannerView& view,
         std::vector<Task> tasks, std::vector<Usable> usable, double altitude_value_s_per_m,
         double thermal_point_bonus_s)
      : params_(params), glider_(glider), view_(view), ground_(glider.airspeed_mps, view.wind_mps),
        climbs_in_(view.area ? std::optional(view.area->inset(glider.climb_margin_m(view.wind_mps.norm()))) : std::nullopt),
        tasks_(std::move(tasks)), to_go_(wind_cost_to_go(tasks_, view, params, glider)),
        least_to_go_s_(to_go_.least_s()), usable_(std::move(usable)), altitude_value_(altitude_value_s_per_m),
        thermal_point_bonus_s_(thermal_point_bonus_s) {
    // Each thermal's nearest task now, for bounds (drift allowed for where used).
    for (const Usable& u : usable_) {
      nearest_task_from_.push_back(nearest_task_m(u.thermal->centre_at(view_.now_s), view_.now_s));
      queues_.push_back(place_in_queue(u.thermal->id));
    }
  }

  /// Depth-first from s with depth_left actions; last = the thermal just climbed in.
  void run(const State& s, int depth_left, int last) {
    ++nodes_;
    go_to_a_task(s);
    if (depth_left < 2) return;  // a climb needs a task after it
    // Climb in a thermal first.
    for (std::size_t j = 0; j < usable_.size(); ++j) {
      if (static_cast<int>(j) == last) continue;
      // A bound before any work: glide there and climb, no waiting, then the nearest task.
      const Usable& cand = usable_[j];
      const double to_centre = ground_.air_m(s.position, cand.thermal->centre_at(s.t_s));
      const double earliest_top_s = s.t_s + to_centre / glider_.airspeed_mps +
                                    std::max(0.0, cand.exit_m - s.z_m) / cand.climb_rate_mps;
      const double nearest_after =
          std::max(0.0, nearest_task_from_[j] - 2.0 * cand.thermal->drift_mps.norm() *
                                                    (earliest_top_s - view_.now_s));
      if (earliest_top_s + ground_.least_air_m(nearest_after) / glider_.airspeed_mps -
                  altitude_value_ * cand.exit_m + least_to_go_s_ >=
              best_.cost &&
          !climb_only_wanted()) {
        continue;
      }
      const std::optional<Climb> climb = try_climb(s, static_cast<int>(j));
      if (!climb) continue;
      if (chain_.empty()) note_climb_only(*climb);
      const Usable& u = usable_[j];
      const State top{u.thermal->centre_at(climb->slot.exit_s()), climb->slot.top_m,
                      climb->slot.exit_s()};
      // Bound: nothing after this climb arrives sooner (or higher) than this.
      const double bound = top.t_s + ground_.least_air_m(nearest_task_m(top.position, top.t_s)) / glider_.airspeed_mps -
                           altitude_value_ * top.z_m + least_to_go_s_;
      if (bound >= best_.cost) continue;
      chain_.push_back(*climb);
      run(top, depth_left - 1, static_cast<int>(j));
      chain_.pop_back();
    }
  }

  const Candidate& best() const { return best_; }
  const Candidate& climb_only() const { return climb_only_; }
  const std::vector<Task>& tasks() const { return tasks_; }
  const std::vector<Usable>& usable() const { return usable_; }
  std::int64_t nodes() const { return nodes_; }

  std::optional<Climb> try_climb(const State& s, int j) const {
    const Usable& u = usable_[static_cast<std::size_t>(j)];
    const double v = glider_.airspeed_mps;
    // Where its centre will be when the UAV gets there (one fixed-point step); d is
    // the air distance to its circle.
    double arrival = s.t_s + ground_.air_m(s.position, u.thermal->centre_at(s.t_s)) / v;
    if (!std::isfinite(arrival)) return std::nullopt;  // straight into a wind it cannot beat
    const Vec2 to_centre = u.thermal->centre_at(arrival) - s.position;
    const double d = ground_.air_m(to_centre, std::max(0.0, to_centre.norm() - glider_.orbit_radius_m));
    arrival = s.t_s + d / v;
    const double slope = glider_.glide_slope();
    if (s.z_m - params_.safety_coefficient * slope * d < glider_.min_altitude_m) return std::nullopt;
    const double z = s.z_m - slope * d;
    if (z > u.exit_m - std::max(params_.exit_tolerance_m, params_.min_climb_gain_m)) {
      return std::nullopt;  // too little to gain
    }
    ClimbRequest request;
    request.uav = view_.self.id;
    request.thermal = u.thermal->id;
    request.arrival_s = arrival;
    request.arrival_z_m = z;
    request.sink_mps = glider_.sink_rate_mps;
    request.climb_rate_mps = u.climb_rate_mps;
    request.top_m = u.exit_m;
    request.lowest_entry_z_m = glider_.min_altitude_m + params_.exit_tolerance_m;
    request.margin_m = view_.slot_margin_m;
    const QueuePlace& queue = queues_[static_cast<std::size_t>(j)];
    request.queued_s = queue.queued_s;
    request.keeps_place = queue.keeps_place;
    std::optional<ClimbSlot> slot = earliest_safe_slot(request, queue.ahead, view_.d_safety_m);
    if (!slot || !u.thermal->alive_at(slot->exit_s())) return std::nullopt;
    if (climbs_in_) {
      // A climb stays in the area, its circle and the turn away from it included:
      // in a wind it ends where the thermal's centre drifts within that of an edge.
      if (!climbs_in_->contains(u.thermal->centre_at(slot->entry_s))) return std::nullopt;
      const double leaves_s = leaves_area_s(*u.thermal, slot->entry_s, *climbs_in_);
      if (slot->exit_s() > leaves_s) {
        request.top_m = slot->entry_z_m + (leaves_s - slot->entry_s) * u.climb_rate_mps;
        if (request.top_m - z < std::max(params_.exit_tolerance_m, params_.min_climb_gain_m)) {
          return std::nullopt;
        }
        slot = earliest_safe_slot(request, queue.ahead, view_.d_safety_m);
        if (!slot || slot->exit_s() > leaves_s + 1e-6) return std::nullopt;
      }
    }
    return Climb{j, arrival, z, *slot};
  }

 private:
  /// The UAV's place in a thermal's queue, the same for every climb it tries there.
  struct QueuePlace {
    double queued_s = 0.0;     ///< when its plans first held a slot there; now if they did not
    bool keeps_place = false;  ///< its plans held one
    std::vector<ClimbSlot> ahead;  ///< the other UAVs' slots there it keeps clear of
  };

  QueuePlace place_in_queue(ThermalId thermal) const {
    QueuePlace q;
    q.queued_s = view_.now_s;
    if (view_.access == nullptr) return q;
    const std::span<const ClimbSlot> all = view_.access->all();
    for (const ClimbSlot& o : all) {
      if (o.thermal != thermal || o.uav != view_.self.id) continue;
      q.keeps_place = true;
      q.queued_s = std::min(q.queued_s, o.queued_s);
    }
    ClimbSlot mine;
    mine.uav = view_.self.id;
    mine.queued_s = q.queued_s;
    for (const ClimbSlot& o : all) {
      if (o.thermal == thermal && o.uav != view_.self.id && keeps_clear_of(mine, o, view_.now_s)) q.ahead.push_back(o);
    }
    return q;
  }

  /// Go to a task from s: the best feasible, by cost, becomes the best plan.
  void go_to_a_task(const State& s) {
    const double slope = glider_.glide_slope();
    const double k = params_.safety_coefficient;
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
      const Task& task = tasks_[i];
      const double d = task.air_to_entry_m(ground_, s.position, s.t_s);  // through the air mass
      const double eta = s.t_s + d / glider_.airspeed_mps;
      // The cost to go last: its least first bounds it, and it is worked out for
      // a task once.
      const double before_to_go = eta - altitude_value_ * (s.z_m - slope * d) -
                                  (task.thermal_points ? thermal_point_bonus_s_ : 0.0);
      if (before_to_go + least_to_go_s_ >= best_.cost || eta >= limit_eta_s(task)) continue;
      const double cost = before_to_go + to_go_s(task);
      if (cost >= best_.cost) continue;
      if (!thermal_points_in_area(task, eta, view_, glider_)) continue;
      // Arrive at the next thermal (if any is believed) with the reserve to find its
      // lift; after the last task the mission is over, and nothing is onward.
      const bool last_task = tasks_.size() == 1;
      const double onward = last_task ? 0.0 : onward_m(task);
      const double reserve = usable_.empty() || last_task ? 0.0 : params_.thermal_reserve_m;
      if (s.z_m - k * slope * (d + task.line_m + onward) < glider_.min_altitude_m + reserve) {
        continue;
      }
      best_.climbs = chain_;
      best_.task = static_cast<int>(i);
      best_.eta_s = eta;
      best_.arrival_z_m = s.z_m - slope * d;
      best_.cost = cost;
    }
  }

  void note_climb_only(const Climb& c) {
    // The paper's 3-waypoint plan: the highest exit, then the earliest.
    const double exit_s = c.slot.exit_s();
    const double top_m = c.slot.top_m;
    const bool better =
        climb_only_.climbs.empty() ||
        top_m > climb_only_.arrival_z_m + 1e-9 ||
        (std::abs(top_m - climb_only_.arrival_z_m) <= 1e-9 &&
         exit_s < climb_only_.climbs.front().slot.exit_s());
    if (!better) return;
    climb_only_.climbs = {c};
    climb_only_.task = -1;
    climb_only_.arrival_z_m = top_m;
  }

  double to_go_s(const Task& task) const {
    if (std::isnan(task.to_go_s)) task.to_go_s = to_go_.at_s(task.last);
    return task.to_go_s;
  }

  double limit_eta_s(const Task& task) const {
    if (task.limit_eta_s < 0.0) {
      task.limit_eta_s = kInf;
      if (view_.assigner != nullptr) {
        const std::optional<Assignment> a = view_.assigner->holder(task.key);
        if (a && a->uav != view_.self.id) task.limit_eta_s = a->eta_s - view_.assigner->t_visit_s();
      }
    }
    return task.limit_eta_s;
  }

  /// No plan reaches a task yet: every reachable climb is a candidate 3-waypoint plan.
  bool climb_only_wanted() const { return best_.task < 0; }

  double onward_m(const Task& task) const {
    if (task.onward_m < 0.0) {
      double best = usable_.empty() ? 0.0 : kInf;
      for (const Usable& u : usable_) {
        best = std::min(best, ground_.air_m(task.last, u.thermal->centre_at(view_.now_s)));
      }
      task.onward_m = best;
    }
    return task.onward_m;
  }

  double nearest_task_m(const Vec2& p, double t_s) const {
    double best = kInf;
    for (const Task& t : tasks_) best = std::min(best, (t.entry_at(t_s) - p).norm());
    return best;
  }

  const LocalPlannerParams& params_;
  const GlidePerformance& glider_;
  const PlannerView& view_;
  GroundGlide ground_;  ///< legs' air distances in the believed wind
  /// Where a climb's centre stays: the area less a circle and the tightest turn
  /// away from it (none without an area).
  std::optional<PlanarBounds> climbs_in_;
  std::vector<Task> tasks_;
  WindCostToGo to_go_;          ///< what the wind adds to the tour left after a task
  double least_to_go_s_ = 0.0;  ///< ... and its least, for bounds
  std::vector<Usable> usable_;
  std::vector<Climb> chain_;
  std::vector<QueuePlace> queues_;         ///< per usable thermal
  std::vector<double> nearest_task_from_;  ///< per usable thermal, at now
  Candidate best_;
  Candidate climb_only_;
  double altitude_value_ = 0.0;
  double thermal_point_bonus_s_ = 0.0;
  std::int64_t nodes_ = 0;
};

Waypoint make_waypoint(WaypointKind kind, const Vec2& p, double z, double eta) {
  Waypoint w;
  w.kind = kind;
  w.position_m = Vec3(p.x(), p.y(), z);
  w.eta_s = eta;
  w.reference_time_s = eta;
  return w;
}

/// A PoI as a task of one point.
Task poi_task(const MissionPoint& p, std::size_t index) {
  Task t;
  t.points[0] = index;
  t.count = 1;
  t.entry = p.position_m;
  t.key = p.id;
  t.last = p.position_m;
  return t;
}

/// A thermal's open points as one line, in sequence; a group not started may be
/// flown from either end: the nearer.
Task thermal_points_task(const PlannerView& view, std::vector<std::size_t> group, const Vec2& here,
                         const GroundGlide& ground) {
  std::sort(group.begin(), group.end(), [&](std::size_t a, std::size_t b) {
    return view.points[a].sequence < view.points[b].sequence;
  });
  const double now = view.now_s;
  const auto at = [&](std::size_t i) { return view.points[i].position_at(now); };
  const bool started = group.size() < 3;
  if (!started && (at(group.back()) - here).squaredNorm() < (at(group.front()) - here).squaredNorm()) {
    std::reverse(group.begin(), group.end());
  }
  Task t;
  t.count = static_cast<int>(group.size());
  for (int k = 0; k < t.count; ++k) t.points[static_cast<std::size_t>(k)] = group[static_cast<std::size_t>(k)];
  t.drift_mps = view.points[group.front()].drift_mps;
  t.now_s = now;
  t.entry = at(group.front());
  // The points move together, so the air distance between two is the same
  // whenever it is flown.
  for (std::size_t k = 1; k < group.size(); ++k) {
    t.line_m += ground.intercept_air_m(at(group[k]) - at(group[k - 1]), t.drift_mps);
  }
  t.key = view.points[group.front()].id;
  t.last = at(group.back());
  t.thermal_points = true;
  return t;
}

/// Tasks: every open PoI; every believed thermal's open thermal points as one line.
std::vector<Task> open_tasks(const PlannerView& view, std::span<const PointId> excluded,
                             const Vec2& here, const GroundGlide& ground) {
  const auto is_excluded = [&](PointId id) {
    return std::find(excluded.begin(), excluded.end(), id) != excluded.end();
  };
  std::vector<Task> tasks;
  std::vector<std::pair<ThermalId, std::vector<std::size_t>>> groups;
  for (std::size_t i = 0; i < view.points.size(); ++i) {
    const MissionPoint& p = view.points[i];
    if (!p.open() || is_excluded(p.id)) continue;
    if (p.kind == PointKind::poi) {
      tasks.push_back(poi_task(p, i));
      continue;
    }
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const auto& entry) { return entry.first == p.thermal; });
    if (g == groups.end()) g = groups.insert(groups.end(), {p.thermal, {}});
    g->second.push_back(i);
  }
  for (auto& [thermal, group] : groups) tasks.push_back(thermal_points_task(view, std::move(group), here, ground));
  return tasks;
}

/// The glide the remaining PoIs need, shared among the team: the tour through
/// them as the UAV flies them, nearest first. Beardwood-Halton-Hammersley gives
/// an optimal tour of n points spread over A as about 0.7124 sqrt(n A), and
/// nearest-first tours run about 25 % longer (Johnson and McGeoch). In a wind its
/// legs, in every direction, are flown through the air at the mean air factor.
double team_share_of_tour_glide_m(const std::vector<Task>& tasks, const Vec2& here, int team_size,
                                  const LocalPlannerParams& params, const GlidePerformance& glider,
                                  const GroundGlide& ground) {
  int n = 0;
  double lines_m = 0.0;
  Vec2 lo = here, hi = here;
  for (const Task& t : tasks) {
    ++n;
    lines_m += t.line_m;
    lo = lo.cwiseMin(t.entry);
    hi = hi.cwiseMax(t.entry);
  }
  const Vec2 span = hi - lo;
  const double tour_m =
      (tuning::kNearestFirstTourFactor * tuning::kBhhTourConstant * std::sqrt(n * span.x() * span.y()) +
       lines_m) / std::max(1, team_size);
  return params.safety_coefficient * glider.glide_slope() * ground.mean_air_factor() * tour_m;
}

/// The task whose entry is nearest the UAV by air, and that air distance
/// (index -1 and infinity with none); with in_area_only, of those whose thermal
/// points are still inside the area when it gets there. Ties: the first.
struct NearestTask {
  int index = -1;
  double air_m = kInf;
};
NearestTask nearest_task(const std::vector<Task>& tasks, const PlannerView& view, const GlidePerformance& glider,
                         const GroundGlide& ground, bool in_area_only) {
  const Vec2 here = view.self.position_m.head<2>();
  NearestTask nearest;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const double d = tasks[i].air_to_entry_m(ground, here, view.now_s);
    if (d < nearest.air_m &&
        (!in_area_only || thermal_points_in_area(tasks[i], view.now_s + d / glider.airspeed_mps, view, glider))) {
      nearest = NearestTask{static_cast<int>(i), d};
    }
  }
  return nearest;
}

/// The air distance to the nearest task's entry, wherever its points are (0 with none).
double nearest_task_air_m(const std::vector<Task>& tasks, const PlannerView& view, const GlidePerformance& glider,
                          const GroundGlide& ground) {
  return tasks.empty() ? 0.0 : nearest_task(tasks, view, glider, ground, false).air_m;
}

/// What a metre of height costs in time when climbed at rate_mps: the climb, and
/// in a wind flying back upwind the W / rate metres the thermal carried the UAV,
/// whose glide also takes back part of the metre. 1 / rate in still air; when the
/// way back loses all the climb gives, just 1 / rate (climbing cannot pay then).
double seconds_per_net_metre(double rate_mps, const GroundGlide& ground, const GlidePerformance& glider) {
  if (ground.still()) return 1.0 / rate_mps;
  const Vec2& w = ground.wind_mps();
  const double back_air_m = ground.air_m(-w, w.norm() / rate_mps);  // per metre climbed
  const double net_m = 1.0 - glider.glide_slope() * back_air_m;
  if (!(net_m > 0.0)) return 1.0 / rate_mps;
  return (1.0 / rate_mps + back_air_m / glider.airspeed_mps) / net_m;
}

/// What a metre gained is worth when altitude is scarce.
double scarce_altitude_weight_s_per_m(const LocalPlannerParams& params, const GlidePerformance& glider,
                                      const GroundGlide& ground) {
  return params.scarce_altitude_weight * seconds_per_net_metre(glider.climb_rate_mps, ground, glider);
}

/// A thermal it could fly to now: alive, identified (unless unidentified ones are
/// allowed, always or while altitude is scarce) and not so old a belief that it
/// may be anywhere by its arrival. The thermal of a climb in progress always is:
/// the climb carries on.
bool reachable_belief(const BelievedThermal& t, const PlannerView& view, const Vec2& here, bool scarce,
                      const LocalPlannerParams& params, const GlidePerformance& glider,
                      const GroundGlide& ground) {
  if (t.id == view.climbing_in) return true;
  const double now = view.now_s;
  const bool seen_enough = t.identified || params.climb_in_unidentified == UnidentifiedClimbs::always ||
                           (scarce && params.climb_in_unidentified == UnidentifiedClimbs::when_scarce);
  if (!t.usable_at(now) || !seen_enough) return false;
  const double arrival = now + ground.air_m(here, t.centre_at(now)) / glider.airspeed_mps;
  if (params.drift_sigma_mps * (arrival - t.last_observed_s) > params.max_centre_uncertainty_m) {
    return false;  // it may be anywhere by now
  }
  return true;
}

/// The thermals it may climb in, and how: nearest first, so that good climbs are
/// found early and bound the rest.
std::vector<Usable> usable_thermals(const PlannerView& view, const Vec2& here, double need_m, bool scarce,
                                    const LocalPlannerParams& params, const GlidePerformance& glider,
                                    const GroundGlide& ground) {
  const double now = view.now_s;
  std::vector<Usable> usable;
  for (const BelievedThermal& t : view.thermals) {
    if (!reachable_belief(t, view, here, scarce, params, glider, ground)) continue;
    const double rate =
        glider.physical_climb
            ? thermals::paper_updraft(t.strength_mps, t.radius_m, glider.orbit_radius_m) -
                  glider.sink_rate_mps
            : glider.climb_rate_mps;
    if (rate < params.min_climb_rate_mps) continue;
    // Climb to what the rest of the mission needs (with the reserve), at most to
    // the ceiling or below the believed top.
    const double needed = params.climb_need_factor > 0.0
                              ? glider.min_altitude_m + params.thermal_reserve_m +
                                    params.climb_need_factor * need_m + params.exit_tolerance_m
                              : kInf;
    const double exit =
        std::min({params.climb_ceiling_m, t.believed_top_m - params.top_margin_m, needed});
    usable.push_back({&t, rate, exit});
  }
  std::sort(usable.begin(), usable.end(), [&](const Usable& a, const Usable& b) {
    const double da = (a.thermal->centre_at(now) - here).squaredNorm();
    const double db = (b.thermal->centre_at(now) - here).squaredNorm();
    return da != db ? da < db : a.thermal->id < b.thermal->id;
  });
  return usable;
}

/// The climb in progress, as a slot through where the UAV is now, if its thermal
/// is usable; root moves to the top of that climb.
std::optional<Climb> climb_in_progress(const PlannerView& view, const std::vector<Usable>& usable,
                                       State& root) {
  if (!view.climbing_in.valid()) return std::nullopt;
  for (std::size_t j = 0; j < usable.size(); ++j) {
    if (usable[j].thermal->id != view.climbing_in) continue;
    ClimbSlot slot;
    slot.uav = view.self.id;
    slot.thermal = view.climbing_in;
    slot.entry_s = view.now_s;
    slot.entry_z_m = root.z_m;
    slot.climb_rate_mps = usable[j].climb_rate_mps;
    slot.top_m = std::max(view.climbing_exit_m, root.z_m);
    slot.queued_s = view.now_s;  // begun: every other slot keeps clear of it
    const double exit_s = slot.exit_s();
    const Climb climb{static_cast<int>(j), view.now_s, root.z_m, slot};
    root = State{usable[j].thermal->centre_at(exit_s), slot.top_m, exit_s};
    return climb;
  }
  return std::nullopt;
}

/// Nothing reachable within the margins: the nearest task anyway.
void head_for_nearest_task(const std::vector<Task>& tasks, const PlannerView& view,
                           const GlidePerformance& glider, const GroundGlide& ground, Candidate& chosen) {
  const NearestTask nearest = nearest_task(tasks, view, glider, ground, true);
  if (nearest.index < 0) return;
  chosen.task = nearest.index;
  chosen.eta_s = view.now_s + nearest.air_m / glider.airspeed_mps;
  chosen.arrival_z_m = view.self.position_m.z() - glider.glide_slope() * nearest.air_m;
}

/// Whether a hold on the circle at offset (from the thermal's centre, radius
/// radius_m) from slot's arrival to its entry keeps clear of every other UAV's
/// hold at that thermal that overlaps it in time and altitude.
bool hold_clear(const ClimbSlot& slot, const Vec2& offset, double radius_m, const PlannerView& view) {
  if (view.access == nullptr) return true;
  for (const ClimbSlot& o : view.access->others_in(slot.thermal, view.self.id)) {
    if (!o.holds() || o.entry_s <= slot.hold_from_s || slot.entry_s <= o.hold_from_s) continue;
    // Each descends from its arrival to its entry while it holds.
    if (o.entry_z_m - slot.hold_z_m >= view.d_safety_m || slot.entry_z_m - o.hold_z_m >= view.d_safety_m) continue;
    if ((offset - o.hold_offset_m).norm() < 2.0 * radius_m + view.horizontal_separation_m) return false;
  }
  return true;
}

/// The closest two centres come over [from_s, to_s], each moving at its own
/// velocity from where it is at from_s.
double closest_approach_m(const Vec2& a_m, const Vec2& a_mps, const Vec2& b_m, const Vec2& b_mps, double from_s,
                          double to_s) {
  const Vec2 gap = b_m - a_m;
  const Vec2 closing = b_mps - a_mps;
  const double speed2 = closing.squaredNorm();
  const double at_s = speed2 > 0.0 ? std::clamp(-gap.dot(closing) / speed2, 0.0, to_s - from_s) : 0.0;
  return (gap + closing * at_s).norm();
}

/// Where the climber of slot `o` reports circling in its thermal, if it has begun.
const ClimbCircle* reported_circle(const ClimbSlot& o, const PlannerView& view) {
  const auto c = std::lower_bound(view.climb_circles.begin(), view.climb_circles.end(), o.uav,
                                  [](const ClimbCircle& x, UavId u) { return x.uav < u; });
  return c != view.climb_circles.end() && c->uav == o.uav && c->thermal == o.thermal ? &*c : nullptr;
}

/// Whether a hold on the circle at offset (from t's centre; a UAV on it flies
/// within reach_m of that centre) keeps view.hold_clearance_m from the circle of every other UAV's climb that
/// it could meet in altitude (within d_safety) while it waits: a climb in t,
/// where its climber reports circling or, not begun, on an orbit round the
/// believed centre; and a climb in another belief where its climber circles
/// (two beliefs of one thermal, before they merge).
bool hold_clear_of_climbs(const ClimbSlot& slot, const BelievedThermal& t, const Vec2& offset, double reach_m,
                          const PlannerView& view, double orbit_radius_m) {
  if (view.access == nullptr) return true;
  for (const ClimbSlot& o : view.access->all()) {
    const bool here = o.thermal == t.id;
    if (o.uav == view.self.id || (!here && o.entry_s > view.now_s)) continue;
    const double from_s = std::max(slot.hold_from_s, o.entry_s);
    const double to_s = std::min(slot.entry_s, o.exit_s());
    // It rises to o.z_at(to_s) from o.z_at(from_s), or from where it is if it
    // has fallen behind its slot; the waiting UAV descends from hold_z_m to its entry.
    if (from_s >= to_s || o.z_at(to_s) <= slot.entry_z_m - view.d_safety_m) continue;
    const ClimbCircle* reported = reported_circle(o, view);
    if (!here && reported == nullptr) continue;
    const double low_m = reported != nullptr ? std::min(o.z_at(from_s), reported->z_m) : o.z_at(from_s);
    if (low_m >= slot.hold_z_m + view.d_safety_m) continue;
    const ClimbCircle c = reported != nullptr
                              ? *reported
                              : ClimbCircle{o.uav, o.thermal, view.now_s, t.centre_at(view.now_s), t.drift_mps,
                                            orbit_radius_m, o.z_at(view.now_s)};
    const double apart_m = closest_approach_m(t.centre_at(from_s) + offset, t.drift_mps, c.centre_at(from_s),
                                              c.drift_mps, from_s, to_s);
    if (apart_m < reach_m + c.radius_m + view.hold_clearance_m) return false;
  }
  return true;
}

/// The offset of the hold outside the thermal that the UAV's plans already wait on, if any.
std::optional<Vec2> hold_kept(ThermalId thermal, const PlannerView& view) {
  if (view.access == nullptr) return std::nullopt;
  for (const ClimbSlot& o : view.access->all()) {
    if (o.uav == view.self.id && o.thermal == thermal && o.holds()) return o.hold_offset_m;
  }
  return std::nullopt;
}

/// Where to hold outside a thermal: where the UAV's plans already hold there,
/// while that circle is still outside, clear and inside the area (placed afresh
/// from where the UAV is now on it, the circle would chase the UAV round at every
/// replanning, away from the path its conflicts were predicted on); else on the
/// side the UAV comes from, else turned a sixth of a turn either way, else as far
/// again out (a circle's width and the separation minimum), on its way in: the
/// first circle clear of the others waiting there and of the climbers' circles
/// (hold_clear_of_climbs), and inside the area (none: the side it comes from).
Vec2 hold_offset(const ClimbSlot& slot, const BelievedThermal& t, const Vec2& from, const PlannerView& view,
                 const LocalPlannerParams& params, const GlidePerformance& glider) {
  const Vec2 centre = t.centre_at(slot.hold_from_s);
  const double radius_m = hold_radius_m(glider.orbit_radius_m, glider.airspeed_mps, view.wind_mps.norm(),
                                        glider.max_turn_rate_radps * glider.airspeed_mps);
  const double turn_m = glider.tightest_turn_radius_m();
  // A UAV joins its hold from wherever it is: it flies within a turn of the circle.
  const double reach_m = radius_m + turn_m;
  // Outside the believed radius, and clear of a climber's orbit round the believed centre.
  const double distance_m =
      std::max(t.radius_m + params.hold_offset_m, glider.orbit_radius_m + reach_m + view.hold_clearance_m);
  // Where the autopilot can fly the circle unmoved (Autopilot::inside_fence).
  const std::optional<PlanarBounds> room =
      view.area ? std::optional(view.area->inset(radius_m + turn_m)) : std::nullopt;
  const PlanarBounds* inside = room ? &*room : nullptr;
  // A circle at offset fits: inside the area and clear of the others waiting there.
  const auto fits = [&](const Vec2& offset) {
    return (inside == nullptr || inside->contains(centre + offset)) && hold_clear(slot, offset, radius_m, view) &&
           hold_clear_of_climbs(slot, t, offset, reach_m, view, glider.orbit_radius_m);
  };
  if (const std::optional<Vec2> kept = hold_kept(t.id, view); kept && kept->norm() >= distance_m - 1e-9 && fits(*kept)) {
    return *kept;
  }
  Vec2 away = from - centre;
  away = away.norm() > 1.0 ? Vec2(away.normalized()) : Vec2(1.0, 0.0);
  const double spacing_m = 2.0 * radius_m + view.horizontal_separation_m;
  for (int ring = 0; ring < 3; ++ring) {
    for (const int k : {0, 1, -1}) {
      const Vec2 offset = (distance_m + ring * spacing_m) * (Eigen::Rotation2Dd(k * kPi / 3.0) * away);
      if (fits(offset)) return offset;
    }
  }
  return distance_m * away;
}

/// A climb's waypoints: a hold outside the thermal if its slot opens later than
/// the arrival, then the entry and the exit.
void append_climb(const Climb& c, const BelievedThermal& t, const PlannerView& view,
                  const LocalPlannerParams& params, const GlidePerformance& glider, LocalPlan& out) {
  ClimbSlot slot = c.slot;  // no hold unless it waits
  if (c.slot.entry_s > c.arrival_s + 1.0) {
    slot.hold_from_s = c.arrival_s;
    slot.hold_z_m = c.arrival_z_m;
    slot.hold_offset_m = hold_offset(slot, t, out.plan.waypoints.back().position_m.head<2>(), view, params, glider);
    Waypoint hold = make_waypoint(WaypointKind::hold, t.centre_at(c.arrival_s) + slot.hold_offset_m,
                                  c.arrival_z_m, c.arrival_s);
    hold.drift_mps = t.drift_mps;
    hold.hold_until_s = c.slot.entry_s;
    out.plan.waypoints.push_back(hold);
  }
  Waypoint entry = make_waypoint(WaypointKind::thermal_entry, t.centre_at(c.slot.entry_s),
                                 c.slot.entry_z_m, c.slot.entry_s);
  entry.thermal = t.id;
  entry.drift_mps = t.drift_mps;
  Waypoint exit = entry;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m.z() = c.slot.top_m;
  exit.eta_s = c.slot.exit_s();
  out.plan.waypoints.push_back(entry);
  out.plan.waypoints.push_back(exit);
  out.slots.push_back(slot);
}

/// A task's points in flying order, each with its ETA and altitude along the
/// glide, and the proposals for the assigner.
void append_task(const Task& task, const Candidate& chosen, const PlannerView& view,
                 const GlidePerformance& glider, const GroundGlide& ground, LocalPlan& out) {
  double eta = chosen.eta_s;
  double z = chosen.arrival_z_m;
  const MissionPoint* previous = nullptr;
  for (int k = 0; k < task.count; ++k) {
    const MissionPoint& p = view.points[task.points[static_cast<std::size_t>(k)]];
    if (previous != nullptr) {  // the points of a line move together
      const double d = ground.intercept_air_m(p.position_at(eta) - previous->position_at(eta), p.drift_mps);
      eta += d / glider.airspeed_mps;
      z -= glider.glide_slope() * d;
    }
    previous = &p;
    Waypoint w = make_waypoint(p.kind == PointKind::poi ? WaypointKind::poi : WaypointKind::thermal_point,
                               p.position_at(eta), z, eta);
    w.drift_mps = p.drift_mps;  // the autopilot meets it where it has moved to
    w.point = p.id;
    w.thermal = p.thermal;
    out.plan.waypoints.push_back(w);
    out.proposals.push_back(Proposal{view.self.id, p.id, eta});
  }
}

PlanKind plan_kind(const Candidate& chosen) {
  const std::size_t climbs = chosen.climbs.size();
  const bool task = chosen.task >= 0;
  return climbs == 0             ? PlanKind::to_point
         : !task && climbs == 1  ? PlanKind::thermal
         : task && climbs == 1   ? PlanKind::thermal_to_point
                                 : PlanKind::multi;
}

}  // namespace

LocalPathPlanner::LocalPathPlanner(const LocalPlannerParams& params, const GlidePerformance& glider)
    : params_(params), glider_(glider) {}

LocalPlan LocalPathPlanner::plan(const PlannerView& view, std::span<const PointId> excluded) const {
  const Vec2 here = view.self.position_m.head<2>();
  const double now = view.now_s;
  const GroundGlide ground(glider_.airspeed_mps, view.wind_mps);
  std::vector<Task> tasks = open_tasks(view, excluded, here, ground);
  const double need_m = team_share_of_tour_glide_m(tasks, here, view.team_size, params_, glider_, ground);
  // Altitude is scarce when the rest of the mission, or the nearest task, needs
  // more than the UAV has: then height gained is worth time, and so is
  // identifying a thermal (a UAV that cannot reach its next task within the
  // margins climbs in lift seen once, whatever the team's share of the tour).
  const double nearest_m = params_.safety_coefficient * glider_.glide_slope() * nearest_task_air_m(tasks, view, glider_, ground);
  const bool scarce = view.self.position_m.z() - glider_.min_altitude_m < std::max(need_m, nearest_m);
  std::vector<Usable> usable = usable_thermals(view, here, need_m, scarce, params_, glider_, ground);
  const double altitude_value = scarce && !usable.empty() ? scarce_altitude_weight_s_per_m(params_, glider_, ground) : 0.0;
  const double thermal_point_bonus_s = scarce ? params_.scarce_thermal_point_bonus_s : 0.0;
  Search search(params_, glider_, view, std::move(tasks), std::move(usable), altitude_value,
                thermal_point_bonus_s);

  // A climb in progress carries on first; the search plans from its top.
  State root{here, view.self.position_m.z(), now};
  const std::optional<Climb> forced = climb_in_progress(view, search.usable(), root);
  search.run(root, params_.depth - (forced ? 1 : 0), forced ? forced->thermal : -1);

  LocalPlan out;
  out.nodes = search.nodes();
  out.plan.uav = view.self.id;
  out.plan.created_s = now;
  const Waypoint start = make_waypoint(WaypointKind::start, here, view.self.position_m.z(), now);
  out.plan.waypoints.push_back(start);

  // The best plan to a task; else the best climb alone; else the nearest task anyway.
  Candidate chosen = search.best();
  out.feasible = chosen.task >= 0;
  if (!out.feasible && !search.climb_only().climbs.empty()) {
    chosen = search.climb_only();
    out.feasible = true;
  }
  if (forced) chosen.climbs.insert(chosen.climbs.begin(), *forced);
  if (!out.feasible && chosen.climbs.empty()) head_for_nearest_task(search.tasks(), view, glider_, ground, chosen);

  // Waypoints: for each climb an optional hold, the entry and the exit; then the task.
  for (const Climb& c : chosen.climbs) {
    append_climb(c, *search.usable()[static_cast<std::size_t>(c.thermal)].thermal, view, params_, glider_, out);
  }
  if (chosen.task >= 0) {
    append_task(search.tasks()[static_cast<std::size_t>(chosen.task)], chosen, view, glider_, ground, out);
  }
  // Nothing to fly to: hold where it is.
  if (out.plan.waypoints.size() == 1) {
    Waypoint hold = start;
    hold.kind = WaypointKind::hold;
    hold.hold_until_s = kInf;
    out.plan.waypoints.push_back(hold);
    out.plan.kind = PlanKind::hold;
    out.feasible = out.feasible || search.tasks().empty();
    return out;
  }
  out.plan.kind = plan_kind(chosen);
  return out;
}

}  // namespace soarsim::planner
