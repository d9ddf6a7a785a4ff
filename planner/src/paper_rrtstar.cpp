// The paper's planner (paper_rrtstar.hpp): OMPL's geometric RRTstar, unchanged,
// on a state space whose edges are Dubins-with-glide paths, with the extend
// procedure's altitude and time computed by the motion validator.

#include "soarsim/planner/paper_rrtstar.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string_view>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/common/tuning.hpp"
#include "soarsim/planner/dubins_glide.hpp"
#include "space_time_check.hpp"

namespace soarsim::planner {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// (x, y, heading) as SE2 with weight 1, altitude and time with weight 0; the
/// distance is the Dubins path's length, interpolation runs along it.
class GlideSpace : public ob::CompoundStateSpace {
 public:
  GlideSpace(const DeconflictionProblem& p, const Vec2& lo, const Vec2& hi)
      : steer_(p.glider.airspeed_mps, p.max_turn_rate_radps) {
    auto plane = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds b(2);
    b.setLow(0, lo.x());
    b.setHigh(0, hi.x());
    b.setLow(1, lo.y());
    b.setHigh(1, hi.y());
    plane->setBounds(b);
    addSubspace(plane, 1.0);
    for (int k = 0; k < 2; ++k) {  // altitude, then time: computed, never sampled into use
      auto v = std::make_shared<ob::RealVectorStateSpace>(1);
      v->setBounds(-1e9, 1e9);
      addSubspace(v, 0.0);
    }
    lock();
    setName("DubinsGlide");
  }

  static Pose2 pose(const ob::State* s) {
    const auto* se2 = s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
    return {Vec2(se2->getX(), se2->getY()), se2->getYaw()};
  }
  static TimedState timed(const ob::State* s) {
    const Pose2 p = pose(s);
    const auto* c = s->as<ob::CompoundState>();
    const double z = c->as<ob::RealVectorStateSpace::StateType>(1)->values[0];
    const double t = c->as<ob::RealVectorStateSpace::StateType>(2)->values[0];
    return {t, Vec3(p.position_m.x(), p.position_m.y(), z), p.heading_rad, ThermalId::none()};
  }
  static void set(ob::State* s, const TimedState& v) {
    auto* c = s->as<ob::CompoundState>();
    auto* se2 = c->as<ob::SE2StateSpace::StateType>(0);
    se2->setXY(v.position_m.x(), v.position_m.y());
    se2->setYaw(v.heading_rad);
    c->as<ob::RealVectorStateSpace::StateType>(1)->values[0] = v.position_m.z();
    c->as<ob::RealVectorStateSpace::StateType>(2)->values[0] = v.t_s;
  }

  GlideEdge edge(const ob::State* a, const ob::State* b) const {
    const Pose2 pa = pose(a), pb = pose(b);
    return steer_.steer(pa.position_m, pa.heading_rad, pb.position_m, pb.heading_rad);
  }

  bool isMetricSpace() const override { return false; }
  bool hasSymmetricDistance() const override { return false; }
  bool hasSymmetricInterpolate() const override { return false; }

  double distance(const ob::State* a, const ob::State* b) const override {
    const Pose2 pa = pose(a), pb = pose(b);
    return steer_.length_m(pa.position_m, pa.heading_rad, pb.position_m, pb.heading_rad);
  }

  /// Along the Dubins path; altitude and time are left to the validator.
  void interpolate(const ob::State* from, const ob::State* to, double f, ob::State* out) const override {
    const GlideEdge e = edge(from, to);
    const Pose2 p = steer_.pose_along(pose(from), e, f * e.length_m);
    TimedState v = timed(from);
    v.position_m.x() = p.position_m.x();
    v.position_m.y() = p.position_m.y();
    v.heading_rad = wrap_pi(p.heading_rad);
    set(out, v);
  }

  const DubinsGlide& steering() const { return steer_; }

 private:
  DubinsGlide steer_;
};

/// Exact nearest neighbours under the Dubins distance, found fast: the straight
/// line is a lower bound on a Dubins path, so candidates are taken in order of
/// their straight-line distance and the Dubins distance is computed only until
/// the bound exceeds the k-th best. OMPL's default for a space that is not a
/// metric (NearestNeighborsLinear) computes the distance inside its sort's
/// comparisons, n log n Dubins paths per query, which made 1,000 iterations
/// take seconds. The neighbours found are the same (checked against
/// NearestNeighborsLinear, query by query, on the first twelve benchmark cases).
template <typename T>
class DubinsNearest : public ompl::NearestNeighborsLinear<T> {
  using Base = ompl::NearestNeighborsLinear<T>;

 public:
  T nearest(const T& q) const override {
    std::vector<T> one;
    nearestK(q, 1, one);
    if (one.empty()) throw ompl::Exception("DubinsNearest: no elements");
    return one.front();
  }

  void nearestK(const T& q, std::size_t k, std::vector<T>& out) const override {
    out.clear();
    const std::vector<std::pair<double, T>> by_line = by_line_distance(q);
    std::vector<std::pair<double, T>> best;  // (Dubins distance, element), sorted, at most k
    for (const auto& [line_m, e] : by_line) {
      if (best.size() == k && line_m >= best.back().first) break;
      const double d = this->distFun_(e, q);
      if (best.size() == k && d >= best.back().first) continue;
      best.insert(std::upper_bound(best.begin(), best.end(), d,
                                   [](double v, const std::pair<double, T>& x) { return v < x.first; }),
                  {d, e});
      if (best.size() > k) best.pop_back();
    }
    for (const auto& b : best) out.push_back(b.second);
  }

  void nearestR(const T& q, double radius, std::vector<T>& out) const override {
    std::vector<std::pair<double, T>> within;
    for (const auto& [line_m, e] : by_line_distance(q)) {
      if (line_m > radius) break;
      const double d = this->distFun_(e, q);
      if (d <= radius) within.emplace_back(d, e);
    }
    std::stable_sort(within.begin(), within.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    out.clear();
    for (const auto& w : within) out.push_back(w.second);
  }

 private:
  std::vector<std::pair<double, T>> by_line_distance(const T& q) const {
    const Vec2 at = GlideSpace::pose(q->state).position_m;
    std::vector<std::pair<double, T>> v;
    v.reserve(this->data_.size());
    for (const T& e : this->data_) v.emplace_back((GlideSpace::pose(e->state).position_m - at).norm(), e);
    std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    return v;
  }
};

/// The extend procedure's glide: flies the Dubins path from s1 at s1's time and
/// altitude, every check step against the minima, the altitude and the area,
/// and writes the arrival's altitude and time into s2. OMPL calls this on every
/// edge before it adds it (s2 is then the planner's own, writable state).
class GlideValidator : public ob::MotionValidator {
 public:
  GlideValidator(const ob::SpaceInformationPtr& si, const GlideSpace& space, const DeconflictionProblem& p,
                 const SpaceTimeCheck& check, std::size_t uav, double check_step_s)
      : ob::MotionValidator(si), space_(space), p_(p), check_(check), uav_(uav),
        step_s_(check_step_s) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const GlideEdge e = space_.edge(s1, s2);
    bool ok = true, completed = false;
    SpaceTimeCheck::Verdict v = SpaceTimeCheck::Verdict::valid;
    const TimedState end = fly_segments(GlideSpace::timed(s1), e.segments, step_s_, p_, [&](const TimedState& s) {
      v = check_.verdict(s, uav_);
      ok = v == SpaceTimeCheck::Verdict::valid;
      return ok;
    }, &completed);
    if (!ok || !completed) {
      ++invalid_;
      ++rejected_[static_cast<std::size_t>(v)];
      return false;
    }
    ++valid_;
    TimedState arrival = GlideSpace::timed(s2);
    arrival.position_m.z() = end.position_m.z();
    arrival.t_s = end.t_s;
    GlideSpace::set(const_cast<ob::State*>(s2), arrival);
    return true;
  }

  /// Edges refused, by what they broke first (SpaceTimeCheck::Verdict order).
  const std::array<std::int64_t, 4>& rejected() const { return rejected_; }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    if (checkMotion(s1, s2)) return true;
    si_->copyState(last.first, s1);
    last.second = 0.0;
    return false;
  }

 private:
  const GlideSpace& space_;
  const DeconflictionProblem& p_;
  const SpaceTimeCheck& check_;
  std::size_t uav_;  ///< in the problem
  double step_s_;
  mutable std::array<std::int64_t, 4> rejected_{};
};

/// A start state is valid by the same check; sampled states are never used
/// before the validator has flown to them.
class GlideStateValidity : public ob::StateValidityChecker {
 public:
  GlideStateValidity(const ob::SpaceInformationPtr& si, const SpaceTimeCheck& check, std::size_t uav)
      : ob::StateValidityChecker(si), check_(check), uav_(uav) {}
  bool isValid(const ob::State* s) const override { return check_.valid(GlideSpace::timed(s), uav_); }

 private:
  const SpaceTimeCheck& check_;
  std::size_t uav_;
};

/// The goal disc, sampled at its centre with headings within 45 degrees of the
/// start-goal bearing (a Dubins path onto an arbitrary heading loops).
class GoalDisc : public ob::GoalSampleableRegion {
 public:
  GoalDisc(const ob::SpaceInformationPtr& si, const DeconflictionUav& u, double radius_m, std::uint32_t seed)
      : ob::GoalSampleableRegion(si), goal_(u.goal_m), radius_m_(radius_m),
        bearing_(std::atan2(u.goal_m.y() - u.start.position_m.y(), u.goal_m.x() - u.start.position_m.x())) {
    setThreshold(1e-6);  // OMPL's test is strict: inside the disc
    rng_.setLocalSeed(seed);
  }
  double distanceGoal(const ob::State* s) const override {
    return std::max(0.0, (GlideSpace::pose(s).position_m - goal_).norm() - radius_m_);
  }
  void sampleGoal(ob::State* s) const override {
    GlideSpace::set(s, TimedState{0.0, Vec3(goal_.x(), goal_.y(), 0.0),
                                  wrap_pi(bearing_ + rng_.uniformReal(-kPi / 4, kPi / 4)), ThermalId::none()});
  }
  unsigned int maxSampleCount() const override { return 100; }

 private:
  Vec2 goal_;
  double radius_m_;
  double bearing_;
  mutable ompl::RNG rng_;
};

/// Uniform in the plane box (position and heading, as OMPL's SE2 sampler), or
/// (thermal_bias) near a believed thermal close to the start-goal segment: the
/// paper's local bias. Altitude and time are zero: the validator computes them.
class GlideSampler : public ob::StateSampler {
 public:
  GlideSampler(const ob::StateSpace* space, const DeconflictionProblem& p, const DeconflictionUav& u,
               double thermal_bias, std::uint32_t seed)
      : ob::StateSampler(space),
        bounds_(space->as<ob::CompoundStateSpace>()->getSubspace(0)->as<ob::SE2StateSpace>()->getBounds()),
        bias_(thermal_bias) {
    rng_.setLocalSeed(seed);
    const Vec2 a = horizontal(u.start.position_m), ab = u.goal_m - a;
    for (const BelievedThermal& t : p.thermals) {
      const Vec2 c = t.centre_at(u.start.t_s);
      const double f = std::clamp((c - a).dot(ab) / std::max(ab.squaredNorm(), 1.0), 0.0, 1.0);
      if ((a + f * ab - c).norm() < tuning::kThermalBiasCorridor_m) near_.push_back({c, t.radius_m});
    }
  }

  void sampleUniform(ob::State* s) override {
    auto* c = s->as<ob::CompoundState>();
    auto* plane = c->as<ob::SE2StateSpace::StateType>(0);
    plane->setXY(rng_.uniformReal(bounds_.low[0], bounds_.high[0]), rng_.uniformReal(bounds_.low[1], bounds_.high[1]));
    plane->setYaw(rng_.uniformReal(-kPi, kPi));
    if (!near_.empty() && rng_.uniform01() < bias_) {
      const auto& [centre, radius_m] = near_[static_cast<std::size_t>(rng_.uniformInt(0, int(near_.size()) - 1))];
      const double angle = rng_.uniformReal(-kPi, kPi);
      const double r = rng_.uniformReal(0.0, tuning::kThermalBiasSpread * radius_m);
      plane->setXY(centre.x() + r * std::cos(angle), centre.y() + r * std::sin(angle));
    }
    c->as<ob::RealVectorStateSpace::StateType>(1)->values[0] = 0.0;
    c->as<ob::RealVectorStateSpace::StateType>(2)->values[0] = 0.0;
  }
  void sampleUniformNear(ob::State* s, const ob::State*, double) override { sampleUniform(s); }
  void sampleGaussian(ob::State* s, const ob::State*, double) override { sampleUniform(s); }

 private:
  ob::RealVectorBounds bounds_;
  double bias_;
  std::vector<std::pair<Vec2, double>> near_;
};

/// OMPL's RRTstar, unchanged, but for the seed of its own random stream (goal bias).
class SeededRrtStar : public og::RRTstar {
 public:
  SeededRrtStar(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTstar(si) { rng_.setLocalSeed(seed); }
};

/// One UAV's solution, re-timed from the start along its Dubins paths.
struct Retimed {
  Trajectory trajectory;
  double length_m = 0.0;
  int stale_edges = 0;
  double worst_error_s = 0.0;
};

Retimed retime(const og::PathGeometric& path, const GlideSpace& space, const DeconflictionProblem& p,
               const DeconflictionUav& u, double check_step_s) {
  Retimed r;
  TimedState s = u.start;
  r.trajectory = {s};
  for (unsigned i = 1; i < path.getStateCount(); ++i) {
    const GlideEdge e = space.edge(path.getState(i - 1), path.getState(i));
    s = fly_segments(s, e.segments, check_step_s, p, [&](const TimedState& x) {
      r.trajectory.push_back(x);
      return true;
    });
    r.length_m += e.length_m;
    const double error_s = std::abs(GlideSpace::timed(path.getState(i)).t_s - s.t_s);
    r.worst_error_s = std::max(r.worst_error_s, error_s);
    if (error_s > 1e-6) ++r.stale_edges;
  }
  return r;
}

/// The plane box samples are drawn in: the start-goal box grown by the margin,
/// within the area if it constrains this UAV.
std::pair<Vec2, Vec2> sample_box(const DeconflictionUav& u, double margin_m, const DeconflictionProblem& p,
                                 bool area) {
  Vec2 lo = horizontal(u.start.position_m).cwiseMin(u.goal_m) - Vec2::Constant(margin_m);
  Vec2 hi = horizontal(u.start.position_m).cwiseMax(u.goal_m) + Vec2::Constant(margin_m);
  if (area) {
    lo = lo.cwiseMax(p.area->min_m);
    hi = hi.cwiseMin(p.area->max_m);
  }
  return {lo, hi};
}

/// Vanilla RRTstar for problem UAV a against the obstacles, stopped after
/// params.iterations (and the time budget, if any).
struct SingleRun {
  bool solved = false;
  RejectedEdges rejected;
  Retimed retimed;
  std::int64_t iterations = 0;
};

ob::PlannerTerminationCondition budget(const PaperRrtStarParams& params, std::int64_t& count) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(params.time_budget_s);
  const bool timed = params.time_budget_s > 0.0;
  return ob::PlannerTerminationCondition([&count, until, timed, limit = params.iterations] {
    return ++count > limit || (timed && std::chrono::steady_clock::now() >= until);
  });
}

SingleRun plan_one(const DeconflictionProblem& p, const PaperRrtStarParams& params, std::size_t a,
                   const SpaceTimeCheck& check) {
  const DeconflictionUav& u = p.uavs[a];
  const bool area = check.area_applies(a);
  const auto [lo, hi] = sample_box(u, params.sample_margin_m, p, area);
  // UAV a's own random streams (PaperRrtStarParams::seed); OMPL's RNG takes 32 bits.
  const auto seed = [&](std::string_view consumer) {
    return static_cast<std::uint32_t>(stream_key(params.seed, consumer, a).value);
  };
  auto space = std::make_shared<GlideSpace>(p, lo, hi);
  space->setStateSamplerAllocator([&p, &u, &params, s = seed("paper_rrtstar.sampler")](const ob::StateSpace* sp) {
    return std::make_shared<GlideSampler>(sp, p, u, params.thermal_bias, s);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<GlideStateValidity>(si, check, a));
  auto validator = std::make_shared<GlideValidator>(si, *space, p, check, a, params.check_step_s);
  si->setMotionValidator(validator);
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si);
  TimedState s0 = u.start;
  s0.heading_rad = wrap_pi(s0.heading_rad);  // OMPL's SO2 bounds are [-pi, pi)
  GlideSpace::set(start.get(), s0);
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<GoalDisc>(si, u, p.goal_radius_m, seed("paper_rrtstar.goal")));
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostToGoHeuristic(&ob::goalRegionCostToGo);  // node rejection's lower bound
  pdef->setOptimizationObjective(objective);
  auto planner = std::make_shared<SeededRrtStar>(si, seed("paper_rrtstar.planner"));
  planner->setNearestNeighbors<DubinsNearest>();
  planner->setRange(params.range_m);
  planner->setGoalBias(params.goal_bias);
  planner->setNewStateRejection(params.node_rejection);
  planner->setProblemDefinition(pdef);
  planner->setup();
  SingleRun run;
  const ob::PlannerStatus status = planner->solve(budget(params, run.iterations));
  run.iterations = std::min(run.iterations, params.iterations);
  run.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  const auto& r = validator->rejected();
  run.rejected = {r[1], r[2], r[3]};
  if (run.solved) {
    const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    run.retimed = retime(path, *space, p, u, params.check_step_s);
  }
  return run;
}

}  // namespace

PaperRrtStarResult paper_rrtstar(const DeconflictionProblem& p, const PaperRrtStarParams& params) {
  PaperRrtStarResult out;
  out.trajectories.resize(p.uavs.size());
  out.path_length_m.assign(p.uavs.size(), 0.0);
  out.solved = true;
  std::vector<PredictedPath> obstacles = p.others;
  for (std::size_t a = 0; a < p.uavs.size(); ++a) {
    // The paper's rule: a start within the minima has no valid state (no recovery).
    const SpaceTimeCheck check(p, params.margin_m, obstacles, /*recovery_s=*/0.0);
    SingleRun run = plan_one(p, params, a, check);
    out.iterations += run.iterations;
    out.rejected = run.rejected;
    if (!run.solved) {
      out.solved = false;
      out.unsolved_uav = a;
      return out;
    }
    out.stale_edges += run.retimed.stale_edges;
    out.worst_timing_error_s = std::max(out.worst_timing_error_s, run.retimed.worst_error_s);
    out.path_length_m[a] = run.retimed.length_m;
    out.trajectories[a] = std::move(run.retimed.trajectory);
    obstacles.push_back(PredictedPath{p.uavs[a].id, out.trajectories[a]});
  }
  return out;
}

}  // namespace soarsim::planner
