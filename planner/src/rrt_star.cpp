#include "rrt_star.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/common/geometry.hpp"
#include "soarsim/common/tuning.hpp"
#include "soarsim/planner/dubins_glide.hpp"
#include "ordered_neighbours.hpp"

namespace soarsim::planner {
namespace {

struct StarNode {
  TimedState state;  ///< the arrival, as flown from the parent
  double cost_m = 0.0;
  StarNode* parent = nullptr;
  std::vector<StarNode*> children;
  GlideEdge edge;  ///< from the parent
  bool goal = false;  ///< in the goal disc (a leaf, not in the neighbour structure)
  std::size_t id = 0;  ///< creation order: ties between equally near nodes go by it
};

double horizontal_distance(const StarNode* a, const StarNode* b) {
  return horizontal(a->state.position_m - b->state.position_m).norm();
}

std::size_t star_id(const StarNode* n) { return n->id; }

double bearing(const Vec2& from, const Vec2& to) {
  const Vec2 d = to - from;
  return std::atan2(d.y(), d.x());
}

/// Merges consecutive segments of the same turn rate.
void append_merged(std::vector<ManeuverSegment>& out, const std::vector<ManeuverSegment>& segments) {
  for (const ManeuverSegment& seg : segments) {
    if (!out.empty() && std::abs(out.back().turn_rate_radps - seg.turn_rate_radps) < 1e-12) {
      out.back().duration_s += seg.duration_s;
    } else {
      out.push_back(seg);
    }
  }
}

/// A path to polish: the poses it steers through after the start, then the goal.
using Waypoints = std::vector<Pose2>;

class StarTree {
 public:
  StarTree(const DeconflictionProblem& p, const DeconflictionParams& params, std::size_t uav,
           const SpaceTimeCheck& check, std::uint64_t seed)
      : p_(p), params_(params), uav_(p.uavs[uav]), check_(check), area_(check.area_applies(uav)),
        uav_index_(uav),
        steer_(p.glider.airspeed_mps, p.max_turn_rate_radps), rng_(seed, "planner.rrt_star") {}

  std::int64_t iterations() const { return iterations_; }
  std::int64_t rewires() const { return rewires_; }
  std::int64_t rewires_refused() const { return rewires_refused_; }

  bool solve(RrtStarPlan& out) {
    if (!check_.valid(uav_.start, uav_index_)) return false;
    reset();
    try_goal(root_);
    if (best_ != nullptr) return finish(out);  // the direct path is clear
    int budget = params_.restart_iterations, since_restart = 0;
    int& after_solution = after_solution_;  // iterations since the first solution
    while (iterations_ < params_.max_iterations) {
      ++iterations_;
      if (best_ != nullptr && ++after_solution > params_.rrt_star_improve_iterations) break;
      if (best_ == nullptr && ++since_restart > budget) {
        reset();
        since_restart = 0;
        budget = static_cast<int>(budget * tuning::kRestartBudgetGrowth);
      }
      grow_once();
      note_progress(after_solution);
      if (stalled()) break;
    }
    return best_ != nullptr && finish(out);
  }

 private:
  /// No shorter solution in the last rrt_star_stall_iterations (0: never stalls).
  bool stalled() const {
    const int stall = params_.rrt_star_stall_iterations;
    return stall > 0 && best_ != nullptr && after_solution_ - progress_.back().iterations > stall;
  }

  void reset() {
    nodes_.clear();
    goals_.clear();
    best_ = nullptr;
    nn_ = std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<StarNode*>>();
    nn_->setDistanceFunction(horizontal_distance);
    nodes_.push_back(std::make_unique<StarNode>());
    root_ = nodes_.back().get();
    root_->state = uav_.start;
    nn_->add(root_);
    best_heuristic_ = kInf;
  }

  bool at_goal(const TimedState& s) const {
    return (horizontal(s.position_m) - uav_.goal_m).norm() <= p_.goal_radius_m;
  }

  double cost_to_go(const Vec2& q) const {
    return std::max(0.0, (q - uav_.goal_m).norm() - p_.goal_radius_m);
  }

  double best_cost() const { return best_ == nullptr ? kInf : best_->cost_m; }

  /// With the engine's step as quantum, every segment lasts a whole number of
  /// steps, so that the autopilot's tick-by-tick replay flies exactly the edge
  /// that was checked; the edge then ends near, not at, the pose it steered for.
  GlideEdge quantised(GlideEdge e) const {
    const double q = params_.time_quantum_s;
    if (q <= 0.0) return e;
    GlideEdge out;
    for (const ManeuverSegment& seg : e.segments) {
      const double d = std::round(seg.duration_s / q) * q;
      if (d > 1e-9) out.segments.push_back(ManeuverSegment{d, seg.turn_rate_radps});
      out.length_m += d * p_.glider.airspeed_mps;
    }
    return out;
  }

  GlideEdge steer(const TimedState& from, const Vec2& to, double to_heading) const {
    return steer_.steer(horizontal(from.position_m), from.heading_rad, to, to_heading);
  }

  /// Flies an edge from `from`, checking every step; stops at the goal disc if
  /// stop_at_goal (the edge is then cut there). False if a step is invalid.
  bool fly(const TimedState& from, GlideEdge& edge, TimedState& end, bool stop_at_goal = false) const {
    bool reached = false, completed = false;
    double flown_s = 0.0;
    end = fly_segments(from, edge.segments, params_.check_step_s, p_, [&](const TimedState& s) {
      if (!check_.valid(s, uav_index_)) return false;
      flown_s = s.t_s - from.t_s;
      reached = stop_at_goal && at_goal(s);
      return !reached;
    }, &completed);
    if (!reached) return completed;
    const double q = params_.time_quantum_s;
    if (q > 0.0) flown_s = std::min(edge.length_m / p_.glider.airspeed_mps, std::ceil(flown_s / q - 1e-9) * q);
    edge = DubinsGlide::truncated(edge, flown_s * p_.glider.airspeed_mps, p_.glider.airspeed_mps);
    if (q <= 0.0) return true;
    return fly(from, edge, end);  // the whole steps, checked as flown
  }

  StarNode* add_node(StarNode* parent, GlideEdge edge, const TimedState& end) {
    nodes_.push_back(std::make_unique<StarNode>());
    StarNode* n = nodes_.back().get();
    n->id = nodes_.size() - 1;
    n->state = end;
    n->parent = parent;
    n->cost_m = parent->cost_m + edge.length_m;
    n->edge = std::move(edge);
    parent->children.push_back(n);
    if (at_goal(end)) {
      n->goal = true;
      goals_.push_back(n);
      update_best();
    } else {
      nn_->add(n);
    }
    return n;
  }

  void update_best() {
    for (StarNode* g : goals_) {
      if (best_ == nullptr || g->cost_m < best_->cost_m) best_ = g;
    }
  }

  /// Steers from `from` for the goal (heading along the bearing), stopping in the disc.
  void try_goal(StarNode* from) {
    const Vec2 here = horizontal(from->state.position_m);
    GlideEdge edge = quantised(steer(from->state, uav_.goal_m, bearing(here, uav_.goal_m)));
    if (from->cost_m + edge.length_m >= best_cost()) return;
    TimedState end;
    if (fly(from->state, edge, end, true)) add_node(from, std::move(edge), end);
  }

  Vec2 sample() {
    const double r = rng_.uniform01();
    if (r < params_.goal_bias) return uav_.goal_m;
    if (r < params_.goal_bias + params_.thermal_bias) {
      if (const auto t = thermal_sample()) return *t;
    }
    Vec2 lo = horizontal(uav_.start.position_m).cwiseMin(uav_.goal_m) - Vec2::Constant(params_.sample_margin_m);
    Vec2 hi = horizontal(uav_.start.position_m).cwiseMax(uav_.goal_m) + Vec2::Constant(params_.sample_margin_m);
    if (area_) {
      lo = lo.cwiseMax(p_.area->min_m);
      hi = hi.cwiseMin(p_.area->max_m);
    }
    if (const double bound_m = ground_bound_m(); std::isfinite(bound_m)) {
      if (const auto q = informed_sample(lo, hi, bound_m)) return *q;
    }
    return Vec2(rng_.uniform(lo.x(), hi.x()), rng_.uniform(lo.y(), hi.y()));
  }

  /// The most ground a path that can still help may cover (infinite: no bound):
  /// shorter than the best solution, and, where no lift is believed, not longer
  /// than the glide from the start's height above the minimum. Over the ground
  /// a path of air length L covers at most L (V + |wind|) / V.
  double ground_bound_m() const {
    double air_m = best_cost();
    if (p_.thermals.empty()) air_m = std::min(air_m, glide_air_m(uav_.start.position_m.z()));
    return air_m * ground_per_air();
  }

  /// The air path a glide from altitude z_m flies before the minimum altitude (no lift).
  double glide_air_m(double z_m) const {
    return (z_m - p_.glider.min_altitude_m) / std::max(p_.glider.glide_slope(), 1e-9);
  }

  double ground_per_air() const { return 1.0 + p_.wind_mps.norm() / p_.glider.airspeed_mps; }

  /// Informed sampling (Gammell et al. 2014): only points q with |start - q| +
  /// |q - goal| below the ground bound plus the goal disc's radius can lie on a
  /// path that helps (a Dubins path is at least the straight line), so samples
  /// are drawn uniformly in that ellipse, within the box (a few tries; none when
  /// the ellipse hardly meets the box).
  std::optional<Vec2> informed_sample(const Vec2& lo, const Vec2& hi, double bound_m) {
    const Vec2 a = horizontal(uav_.start.position_m);
    const Vec2 ab = uav_.goal_m - a;
    const double focal_m = ab.norm();
    const double major_m = 0.5 * (bound_m + p_.goal_radius_m);
    if (!(major_m > 0.5 * focal_m)) return std::nullopt;
    const double minor_m = std::sqrt(major_m * major_m - 0.25 * focal_m * focal_m);
    const Vec2 u = focal_m > 1e-9 ? Vec2(ab / focal_m) : Vec2(1.0, 0.0);
    const Vec2 v(-u.y(), u.x());
    const Vec2 centre = a + 0.5 * ab;
    for (int attempt = 0; attempt < tuning::kInformedSampleAttempts; ++attempt) {
      const double r = std::sqrt(rng_.uniform01());
      const double angle = rng_.uniform(-kPi, kPi);
      const Vec2 q = centre + r * (major_m * std::cos(angle) * u + minor_m * std::sin(angle) * v);
      if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all()) return q;
    }
    return std::nullopt;
  }

  /// The paper's local bias: near a believed thermal close to the start-goal segment.
  std::optional<Vec2> thermal_sample() {
    const Vec2 a = horizontal(uav_.start.position_m), ab = uav_.goal_m - a;
    std::vector<const BelievedThermal*> near;
    for (const BelievedThermal& t : p_.thermals) {
      const Vec2 c = t.centre_at(uav_.start.t_s);
      const double f = std::clamp((c - a).dot(ab) / std::max(ab.squaredNorm(), 1.0), 0.0, 1.0);
      if ((a + f * ab - c).norm() < tuning::kThermalBiasCorridor_m) near.push_back(&t);
    }
    if (near.empty()) return std::nullopt;
    const BelievedThermal& t = *near[rng_.uniform_index(near.size())];
    const double angle = rng_.uniform(-kPi, kPi);
    const double radius = rng_.uniform(0.0, tuning::kThermalBiasSpread * t.radius_m);
    return t.centre_at(uav_.start.t_s) + radius * Vec2(std::cos(angle), std::sin(angle));
  }

  std::vector<StarNode*> neighbours(const Vec2& q) const {
    StarNode probe;
    probe.state.position_m = Vec3(q.x(), q.y(), 0.0);
    const double n = static_cast<double>(nn_->size());
    const auto k = static_cast<std::size_t>(std::ceil(tuning::kRrtStarKFactor * std::log(n + 1.0)));
    std::vector<StarNode*> near;
    ordered_nearest_k(*nn_, &probe, std::max<std::size_t>(k, 1), horizontal_distance, star_id, near);
    return near;
  }

  void grow_once() {
    StarNode probe;
    const Vec2 q = sample();
    probe.state.position_m = Vec3(q.x(), q.y(), 0.0);
    StarNode* nearest = ordered_nearest(*nn_, &probe, horizontal_distance, star_id);
    const Vec2 from = horizontal(nearest->state.position_m);
    if ((q - from).norm() < 1e-6) return;
    // Extend: the Dubins path toward the sample, heading along the bearing, cut at the range.
    GlideEdge edge = quantised(DubinsGlide::truncated(steer(nearest->state, q, bearing(from, q)), params_.extend_m,
                                                      p_.glider.airspeed_mps));
    const Pose2 reached = end_pose(nearest->state, edge);
    const Vec2& target = reached.position_m;
    const double heading = reached.heading_rad;
    const std::vector<StarNode*> near = neighbours(target);
    TimedState end;
    StarNode* parent = choose_parent(target, heading, near, edge, end);
    if (parent == nullptr) return;
    // Node rejection: it cannot beat the best solution, or (no lift believed) it
    // is too low to glide on to the goal above the minimum.
    if (params_.node_rejection && parent->cost_m + edge.length_m + cost_to_go(target) >= best_cost()) return;
    if (p_.thermals.empty() && cost_to_go(target) > glide_air_m(end.position_m.z()) * ground_per_air()) return;
    StarNode* fresh = add_node(parent, std::move(edge), end);
    if (at_goal(fresh->state)) return;
    rewire(fresh, near);
    const double h = cost_to_go(target);
    if (h < best_heuristic_ || rng_.bernoulli(tuning::kConnectProbability)) {
      best_heuristic_ = std::min(best_heuristic_, h);
      try_goal(fresh);
    }
  }

  /// Where an edge ends over the ground, in closed form: its arcs in the air mass,
  /// carried by the wind for the edge's duration (what flying it step by step
  /// gives, to rounding, at a fraction of the cost).
  Pose2 end_pose(const TimedState& from, const GlideEdge& edge) const {
    Pose2 pose = steer_.pose_along(Pose2{horizontal(from.position_m), from.heading_rad}, edge, edge.length_m);
    pose.position_m += p_.wind_mps * (edge.length_m / p_.glider.airspeed_mps);
    return pose;
  }

  /// The neighbour giving the lowest cost to (target, heading) with a valid edge.
  /// Candidates are taken cheapest first by a lazy queue: keyed first by the
  /// straight line (a lower bound on the Dubins path), and given their Dubins
  /// length only when they come to the front; so only the few that can win are
  /// steered, and the order is that of the Dubins costs (ties by node id).
  StarNode* choose_parent(const Vec2& target, double heading, const std::vector<StarNode*>& near,
                          GlideEdge& edge, TimedState& end) {
    struct Option {
      double cost_m;
      std::size_t id;
      StarNode* node;
      bool exact;  ///< cost_m is the Dubins cost, not the line's bound
      bool operator>(const Option& o) const { return cost_m != o.cost_m ? cost_m > o.cost_m : id > o.id; }
    };
    thread_local std::vector<Option> queue;
    queue.clear();
    const double reach_m = params_.extend_m * tuning::kRrtStarNeighbourReach;
    for (StarNode* n : near) {
      const double line_m = (horizontal(n->state.position_m) - target).norm();
      if (line_m <= reach_m && n->cost_m + line_m < best_cost()) queue.push_back({n->cost_m + line_m, n->id, n, false});
    }
    std::make_heap(queue.begin(), queue.end(), std::greater<>());
    while (!queue.empty()) {
      std::pop_heap(queue.begin(), queue.end(), std::greater<>());
      Option o = queue.back();
      queue.pop_back();
      if (o.cost_m >= best_cost()) return nullptr;
      if (!o.exact) {
        const double l = steer_.length_m(horizontal(o.node->state.position_m), o.node->state.heading_rad, target, heading);
        if (l > reach_m) continue;
        queue.push_back({o.node->cost_m + l, o.id, o.node, true});
        std::push_heap(queue.begin(), queue.end(), std::greater<>());
        continue;
      }
      GlideEdge e = quantised(steer(o.node->state, target, heading));
      TimedState arrival;
      if (!fly(o.node->state, e, arrival)) continue;
      edge = std::move(e);
      end = arrival;
      return o.node;
    }
    return nullptr;
  }

  /// Rewires each neighbour through fresh when that is shorter and every retimed
  /// descendant stays valid.
  void rewire(StarNode* fresh, const std::vector<StarNode*>& near) {
    const Vec2 from = horizontal(fresh->state.position_m);
    for (StarNode* n : near) {
      if (n == fresh->parent || n == root_ || n == fresh) continue;
      const Vec2 to = horizontal(n->state.position_m);
      if (fresh->cost_m + (to - from).norm() >= n->cost_m - 1e-6) continue;  // a lower bound already fails
      const double l = steer_.length_m(from, fresh->state.heading_rad, to, n->state.heading_rad);
      if (fresh->cost_m + l >= n->cost_m - 1e-6) continue;
      if (is_ancestor(n, fresh)) continue;
      GlideEdge e = quantised(steer(fresh->state, to, n->state.heading_rad));
      TimedState arrival;
      if (!fly(fresh->state, e, arrival) || !arrives_at(arrival, n->state)) continue;
      if (retime(n, fresh, std::move(e), arrival)) {
        ++rewires_;
        update_best();
      } else {
        ++rewires_refused_;
      }
    }
  }

  /// Whether a quantised edge's arrival stands in for the node it steered to
  /// (exact without a quantum); the node's subtree is then re-flown from it.
  bool arrives_at(const TimedState& arrival, const TimedState& node) const {
    if (params_.time_quantum_s <= 0.0) return true;
    return horizontal(arrival.position_m - node.position_m).norm() <= tuning::kRrtStarQuantumReach_m &&
           std::abs(wrap_pi(arrival.heading_rad - node.heading_rad)) <= tuning::kRrtStarQuantumReach_rad;
  }

  static bool is_ancestor(const StarNode* a, const StarNode* n) {
    for (const StarNode* p = n; p != nullptr; p = p->parent) {
      if (p == a) return true;
    }
    return false;
  }

  /// Moves n under new_parent if its whole subtree, re-flown from the new
  /// arrival, stays valid (the times of all of it change); otherwise nothing changes.
  bool retime(StarNode* n, StarNode* new_parent, GlideEdge edge, const TimedState& arrival) {
    std::vector<std::pair<StarNode*, TimedState>> staged{{n, arrival}};
    std::int64_t steps = 0;
    for (std::size_t i = 0; i < staged.size(); ++i) {
      for (StarNode* c : staged[i].first->children) {
        GlideEdge e = c->edge;
        TimedState end;
        steps += static_cast<std::int64_t>(e.length_m / (p_.glider.airspeed_mps * params_.check_step_s)) + 1;
        if (steps > tuning::kRrtStarRetimeCheckLimit || !fly(staged[i].second, e, end)) return false;
        if (c->goal && !at_goal(end)) return false;  // a quantised shift moved it out of the disc
        staged.emplace_back(c, end);
      }
    }
    auto& siblings = n->parent->children;
    siblings.erase(std::find(siblings.begin(), siblings.end(), n));
    n->parent = new_parent;
    n->edge = std::move(edge);
    new_parent->children.push_back(n);
    for (auto& [node, state] : staged) {
      // A quantised rewire shifts the subtree a little: the neighbour structure
      // must see the new positions.
      const bool moved = horizontal(state.position_m - node->state.position_m).norm() > 1e-6;
      if (moved && !node->goal) nn_->remove(node);
      node->state = state;
      node->cost_m = node->parent->cost_m + node->edge.length_m;
      if (moved && !node->goal) nn_->add(node);
    }
    return true;
  }

  void note_progress(int after_solution) {
    if (best_ == nullptr) return;
    if (progress_.empty() || best_->cost_m < progress_.back().length_m - 1e-9) {
      progress_.push_back(AnytimePoint{std::max(0, after_solution - 1), best_->cost_m});
    }
  }


  /// The best solution's poses between the start and the goal disc.
  Waypoints best_waypoints() const {
    Waypoints w;
    for (const StarNode* n = best_->parent; n != root_; n = n->parent) {
      w.push_back(Pose2{horizontal(n->state.position_m), n->state.heading_rad});
    }
    std::reverse(w.begin(), w.end());
    return w;
  }

  /// A path through waypoints as flown: each edge steered from where the one
  /// before really ended (with a time quantum, near its pose) to the next pose,
  /// then for the goal; every step checked.
  struct Flight {
    std::vector<TimedState> arrivals;  ///< at each waypoint, then in the goal disc
    std::vector<GlideEdge> edges;
    double length_m = 0.0;
  };

  /// Flies w from waypoint `first` on, after f's arrivals before it (f holds at
  /// least those); false, f unspecified, if a step is invalid or the goal is not reached.
  bool fly_waypoints(const Waypoints& w, std::size_t first, Flight& f) const {
    f.arrivals.resize(first);
    f.edges.resize(first);
    f.length_m = 0.0;
    for (const GlideEdge& e : f.edges) f.length_m += e.length_m;
    for (std::size_t k = first; k <= w.size(); ++k) {
      const TimedState& from = k == 0 ? uav_.start : f.arrivals[k - 1];
      const bool last = k == w.size();
      const Vec2 here = horizontal(from.position_m);
      GlideEdge e = quantised(last ? steer(from, uav_.goal_m, bearing(here, uav_.goal_m))
                                   : steer(from, w[k].position_m, w[k].heading_rad));
      TimedState end;
      if (!fly(from, e, end, last)) return false;
      f.length_m += e.length_m;
      f.arrivals.push_back(end);
      f.edges.push_back(std::move(e));
    }
    return at_goal(f.arrivals.back());
  }

  /// Keeps `candidate` if it flies validly and shorter than `best` (flown), which
  /// agrees with it before waypoint `first`.
  bool improves(const Waypoints& candidate, std::size_t first, Waypoints& w, Flight& best) const {
    Flight f = best;
    if (!fly_waypoints(candidate, first, f) || f.length_m >= best.length_m - 1e-6) return false;
    w = candidate;
    best = std::move(f);
    return true;
  }

  /// Shortcuts (as a path simplifier's, but in space-time: every later edge is
  /// re-flown at its new times): from each waypoint, straight for the goal, else
  /// to the farthest later waypoint that stays valid.
  void shortcut(Waypoints& w, Flight& flown) const {
    for (std::size_t i = 0; i <= w.size(); ++i) {  // from the start (i = 0) or waypoint i - 1
      for (std::size_t j = w.size(); j > i; --j) {  // on to waypoint j (j = w.size(): the goal)
        Waypoints c(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(i));
        c.insert(c.end(), w.begin() + static_cast<std::ptrdiff_t>(j), w.end());
        if (improves(c, i, w, flown)) break;
      }
    }
  }

  /// Waypoint relaxation: each waypoint in turn moved toward the chord between
  /// its neighbours (all the way, then a half, a quarter, an eighth), its heading along
  /// the chord, while that flies validly and shorter; rounds until none moves.
  void relax(Waypoints& w, Flight& flown) const {
    for (int round = 0; round < tuning::kRrtStarRelaxRounds; ++round) {
      bool moved = false;
      for (std::size_t m = 0; m < w.size(); ++m) {
        const Vec2 a = m == 0 ? Vec2(horizontal(uav_.start.position_m)) : w[m - 1].position_m;
        const Vec2 b = m + 1 == w.size() ? uav_.goal_m : w[m + 1].position_m;
        const Vec2 ab = b - a;
        if (ab.squaredNorm() < 1e-9) continue;
        const double f = std::clamp((w[m].position_m - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        const Vec2 toward = a + f * ab - w[m].position_m;
        for (const double step : {1.0, 0.5, 0.25, 0.125}) {
          Waypoints c = w;
          c[m] = Pose2{w[m].position_m + step * toward, std::atan2(ab.y(), ab.x())};
          if (improves(c, m, w, flown)) {
            moved = true;
            break;
          }
        }
      }
      if (!moved) break;
    }
  }

  /// The best solution, shortcut and relaxed, as a maneuver, re-flown from the
  /// start and checked again.
  bool finish(RrtStarPlan& out) {
    return polished(best_waypoints(), true, out) || tree_solution(out);  // else a time quantum's drift: the tree's own edges
  }

 public:
  /// The path from the start through the poses w to the goal, shortcut and
  /// relaxed if polish, as a maneuver, re-flown and checked; false if it is not valid.
  bool polished(Waypoints w, bool polish, RrtStarPlan& out) {
    Flight flown;
    if (!fly_waypoints(w, 0, flown)) return false;
    if (polish) {
      shortcut(w, flown);
      relax(w, flown);
    }
    out.maneuver.clear();
    for (const GlideEdge& e : flown.edges) append_merged(out.maneuver, e.segments);
    return checked(out);
  }

 private:

  /// The best solution's own edges, as the tree holds them.
  bool tree_solution(RrtStarPlan& out) {
    std::vector<const StarNode*> chain;
    for (const StarNode* n = best_; n != root_; n = n->parent) chain.push_back(n);
    std::reverse(chain.begin(), chain.end());
    out.maneuver.clear();
    for (const StarNode* n : chain) append_merged(out.maneuver, n->edge.segments);
    return checked(out);
  }

  /// out's maneuver flown from the start and checked again; its length and progress.
  bool checked(RrtStarPlan& out) {
    out.trajectory = {uav_.start};
    bool valid = true;
    fly_segments(uav_.start, out.maneuver, params_.check_step_s, p_, [&](const TimedState& s) {
      out.trajectory.push_back(s);
      valid = valid && check_.valid(s, uav_index_);
      return true;
    });
    out.length_m = 0.0;
    for (const ManeuverSegment& seg : out.maneuver) out.length_m += seg.duration_s * p_.glider.airspeed_mps;
    out.iterations = iterations_;
    out.progress = progress_.empty() ? std::vector<AnytimePoint>{{0, out.length_m}} : progress_;
    if (out.length_m < out.progress.back().length_m - 1e-9) {
      out.progress.push_back(AnytimePoint{after_solution_, out.length_m});  // the polish's gain, at the end
    }
    return valid;
  }

  const DeconflictionProblem& p_;
  const DeconflictionParams& params_;
  const DeconflictionUav& uav_;
  const SpaceTimeCheck& check_;
  bool area_;  ///< it starts in the area: samples are drawn there
  std::size_t uav_index_;  ///< in the problem (the check's area rule is per UAV)
  DubinsGlide steer_;
  RandomStream rng_;
  std::vector<std::unique_ptr<StarNode>> nodes_;
  std::vector<StarNode*> goals_;
  std::unique_ptr<ompl::NearestNeighborsGNATNoThreadSafety<StarNode*>> nn_;
  StarNode* root_ = nullptr;
  StarNode* best_ = nullptr;
  double best_heuristic_ = kInf;
  std::vector<AnytimePoint> progress_;
  std::int64_t iterations_ = 0;
  int after_solution_ = 0;  ///< iterations since the first solution
  std::int64_t rewires_ = 0;
  std::int64_t rewires_refused_ = 0;
};

}  // namespace

bool plan_rrt_star(const DeconflictionProblem& problem, const DeconflictionParams& params, std::size_t uav,
                   const SpaceTimeCheck& check, std::uint64_t seed, RrtStarPlan& out) {
  StarTree tree(problem, params, uav, check, seed);
  const bool solved = tree.solve(out);
  out.iterations = tree.iterations();
  out.rewires = tree.rewires();
  out.rewires_refused = tree.rewires_refused();
  return solved;
}

bool plan_through(const DeconflictionProblem& problem, const DeconflictionParams& params, std::size_t uav,
                  const SpaceTimeCheck& check, const std::vector<Pose2>& waypoints, bool polish, RrtStarPlan& out) {
  StarTree tree(problem, params, uav, check, 0);
  return check.valid(problem.uavs[uav].start, uav) && tree.polished(waypoints, polish, out);
}

}  // namespace soarsim::planner
