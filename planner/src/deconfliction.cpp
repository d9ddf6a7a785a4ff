#include "soarsim/planner/deconfliction.hpp"

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/arc.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/common/geometry.hpp"
#include "soarsim/common/tuning.hpp"
#include "soarsim/planner/dubins_glide.hpp"
#include "soarsim/planner/ground_glide.hpp"
#include "soarsim/thermals/updraft.hpp"
#include "ordered_neighbours.hpp"
#include "roundabout.hpp"
#include "rrt_star.hpp"
#include "space_time_check.hpp"

namespace soarsim::planner {

namespace ob = ompl::base;

double believed_vertical_wind(const std::vector<BelievedThermal>& thermals, const Vec2& p,
                              double t_s) {
  for (const BelievedThermal& t : thermals) {
    if (!t.alive_at(t_s)) continue;
    const double r = (t.centre_at(t_s) - p).norm();
    if (r < tuning::kBelievedLiftReach * t.radius_m) return thermals::paper_updraft(t.strength_mps, t.radius_m, r);
  }
  return 0.0;
}

namespace {


// OMPL's view of the problem: a compound space of (x, y, z) and heading per UAV,
// plus time (weight 0: distance is spatial).
ob::StateSpacePtr make_space(const DeconflictionProblem& p, std::size_t agents, double margin_m,
                             double t_end) {
  Vec2 lo(kInf, kInf), hi(-kInf, -kInf);
  for (const DeconflictionUav& u : p.uavs) {
    lo = lo.cwiseMin(horizontal(u.start.position_m)).cwiseMin(u.goal_m);
    hi = hi.cwiseMax(horizontal(u.start.position_m)).cwiseMax(u.goal_m);
  }
  auto space = std::make_shared<ob::CompoundStateSpace>();
  for (std::size_t k = 0; k < agents; ++k) {
    auto xyz = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds b(3);
    b.setLow(0, lo.x() - 4.0 * margin_m);
    b.setHigh(0, hi.x() + 4.0 * margin_m);
    b.setLow(1, lo.y() - 4.0 * margin_m);
    b.setHigh(1, hi.y() + 4.0 * margin_m);
    b.setLow(2, 0.0);
    b.setHigh(2, 20000.0);
    xyz->setBounds(b);
    space->addSubspace(xyz, 1.0);
    space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 0.0);
  }
  auto time = std::make_shared<ob::RealVectorStateSpace>(1);
  time->setBounds(p.uavs.front().start.t_s, t_end);
  space->addSubspace(time, 0.0);
  return space;
}

void write_state(ob::State* state, const std::vector<TimedState>& agents) {
  auto* c = state->as<ob::CompoundState>();
  for (std::size_t k = 0; k < agents.size(); ++k) {
    auto* xyz = c->as<ob::RealVectorStateSpace::StateType>(static_cast<unsigned>(2 * k));
    xyz->values[0] = agents[k].position_m.x();
    xyz->values[1] = agents[k].position_m.y();
    xyz->values[2] = agents[k].position_m.z();
    c->as<ob::SO2StateSpace::StateType>(static_cast<unsigned>(2 * k + 1))->value =
        agents[k].heading_rad;
  }
  c->as<ob::RealVectorStateSpace::StateType>(static_cast<unsigned>(2 * agents.size()))->values[0] =
      agents.empty() ? 0.0 : agents.front().t_s;
}

std::vector<TimedState> read_state(const ob::State* state, std::size_t agents) {
  const auto* c = state->as<ob::CompoundState>();
  const double t = c->as<ob::RealVectorStateSpace::StateType>(static_cast<unsigned>(2 * agents))->values[0];
  std::vector<TimedState> out(agents);
  for (std::size_t k = 0; k < agents; ++k) {
    const auto* xyz = c->as<ob::RealVectorStateSpace::StateType>(static_cast<unsigned>(2 * k));
    out[k].t_s = t;
    out[k].position_m = Vec3(xyz->values[0], xyz->values[1], xyz->values[2]);
    out[k].heading_rad = c->as<ob::SO2StateSpace::StateType>(static_cast<unsigned>(2 * k + 1))->value;
  }
  return out;
}

/// OMPL's state validity: the separation checker on a decoded state (every UAV
/// in the state active).
class SpaceTimeValidity : public ob::StateValidityChecker {
 public:
  SpaceTimeValidity(const ob::SpaceInformationPtr& si, const SpaceTimeCheck& separation,
                    std::vector<std::size_t> agents)
      : ob::StateValidityChecker(si), separation_(separation), agents_(std::move(agents)) {}
  bool isValid(const ob::State* state) const override {
    return separation_.valid(read_state(state, agents_.size()), std::vector<bool>(agents_.size(), false),
                             agents_);
  }

 private:
  const SpaceTimeCheck& separation_;
  std::vector<std::size_t> agents_;
};

/// Goal: every UAV within goal_radius_m of its goal (threshold above 0: OMPL's
/// test is strict).
class GoalsWithin : public ob::GoalRegion {
 public:
  GoalsWithin(const ob::SpaceInformationPtr& si, std::vector<Vec2> goals, double radius)
      : ob::GoalRegion(si), goals_(std::move(goals)), radius_(radius) {
    setThreshold(1e-6);
  }
  double distanceGoal(const ob::State* state) const override {
    const std::vector<TimedState> a = read_state(state, goals_.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < goals_.size(); ++k) {
      worst = std::max(worst, (horizontal(a[k].position_m) - goals_[k]).norm() - radius_);
    }
    return std::max(0.0, worst);
  }

 private:
  std::vector<Vec2> goals_;
  double radius_;
};

/// One joint step of the tree or of a steered connection: each UAV's segment.
using JointStep = std::vector<ManeuverSegment>;

struct Motion {
  ob::State* state = nullptr;
  Motion* parent = nullptr;
  std::vector<TimedState> agents;
  std::vector<bool> done;
  JointStep step;  ///< from the parent
  double cost_m = 0.0;
  std::size_t id = 0;  ///< creation order: ties between equally near motions go by it
};

/// The sum over the UAVs of their horizontal distances: the joint tree's metric.
double joint_distance(const Motion* a, const Motion* b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a->agents.size(); ++k) {
    d += horizontal(a->agents[k].position_m - b->agents[k].position_m).norm();
  }
  return d;
}

std::size_t motion_id(const Motion* m) { return m->id; }

/// Our RRT on OMPL's planner interface.
class FlyableRrt : public ob::Planner {
 public:
  FlyableRrt(const ob::SpaceInformationPtr& si, const DeconflictionProblem& problem,
             const DeconflictionParams& params, const SpaceTimeCheck& separation,
             std::vector<std::size_t> agents, std::uint64_t seed)
      : ob::Planner(si, "FlyableRrt"),
        problem_(problem),
        params_(params),
        separation_(separation),
        agents_(std::move(agents)),
        rng_(seed, "planner.rrt") {
    specs_.approximateSolutions = false;
    specs_.directed = true;
    for (const std::size_t a : agents_) goals_.push_back(problem_.uavs[a].goal_m);
  }

  ~FlyableRrt() override {
    clear();
    if (scratch_ != nullptr) si_->freeState(scratch_);
  }

  void clear() override {
    ob::Planner::clear();
    for (auto& m : motions_) si_->freeState(m->state);
    motions_.clear();
    if (nn_) nn_->clear();
  }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    const std::size_t n = agents_.size();
    std::vector<TimedState> start;
    for (const std::size_t a : agents_) start.push_back(problem_.uavs[a].start);
    const std::vector<bool> none(n, false);
    if (!separation_.valid(start, none, agents_)) return ob::PlannerStatus::INVALID_START;

    // The direct path first: steer every UAV straight for its goal.
    reset_tree(start);
    try_connect(root_);
    int budget = params_.restart_iterations;
    int since_restart = 0;
    while (!ptc() && iterations_ < params_.max_iterations) {
      ++iterations_;
      if (best_cost_ < kInf && ++after_solution_ > params_.improve_iterations) break;
      if (best_cost_ == kInf && ++since_restart > budget) {
        reset_tree(start);  // restart: drop the tree, keep the best (none yet)
        since_restart = 0;
        budget = static_cast<int>(budget * tuning::kRestartBudgetGrowth);
      }
      grow_once();
    }
    if (best_cost_ == kInf) return ob::PlannerStatus::TIMEOUT;
    shortcut();
    if (best_cost_ < progress_.back().length_m - 1e-9) {
      progress_.push_back(AnytimePoint{after_solution_, best_cost_});  // the shortcuts, at the end
    }
    publish();
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

  bool solved() const { return best_cost_ < kInf; }
  std::int64_t iterations() const { return iterations_; }

  /// (iterations after the first solution, length of all UAVs' paths) at each improvement.
  const std::vector<AnytimePoint>& progress() const { return progress_; }

  /// The solution's steps from the start, in order.
  std::vector<JointStep> solution_steps() const { return best_steps_; }

 private:
  void reset_tree(const std::vector<TimedState>& start) {
    for (auto& m : motions_) si_->freeState(m->state);
    motions_.clear();
    nn_ = std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<Motion*>>();
    nn_->setDistanceFunction(joint_distance);
    auto root = std::make_unique<Motion>();
    root->agents = start;
    root->done.assign(start.size(), false);
    root->state = si_->allocState();
    write_state(root->state, start);
    root_ = root.get();
    best_heuristic_ = kInf;
    nn_->add(root_);
    motions_.push_back(std::move(root));
  }

  double cost_to_go(const Motion& m) const {
    double d = 0.0;
    for (std::size_t k = 0; k < m.agents.size(); ++k) {
      if (!m.done[k]) d += std::max(0.0, (horizontal(m.agents[k].position_m) - goals_[k]).norm() -
                                              problem_.goal_radius_m);
    }
    return d;
  }

  bool at_goal(const TimedState& s, std::size_t k) const {
    return (horizontal(s.position_m) - goals_[k]).norm() <= problem_.goal_radius_m;
  }

  /// Propagates agents by one joint step, checking every check_step_s (through
  /// OMPL's validity checker); false if it becomes invalid.
  bool propagate(std::vector<TimedState>& agents, std::vector<bool>& done, const JointStep& step,
                 double duration) const {
    const double dt = params_.check_step_s;
    for (double t = 0.0; t < duration - 1e-9; t += dt) {
      const double h = std::min(dt, duration - t);
      for (std::size_t k = 0; k < agents.size(); ++k) {
        if (done[k]) {
          agents[k].t_s += h;  // frozen at its goal
          continue;
        }
        agents[k] = advance_glide(agents[k], step[k].turn_rate_radps, h, problem_);
        if (at_goal(agents[k], k)) done[k] = true;
      }
      if (!separation_.valid(agents, done, agents_)) return false;
      write_state(scratch(), agents);
      if (!si_->satisfiesBounds(scratch())) return false;
    }
    return true;
  }

  ob::State* scratch() const {
    if (scratch_ == nullptr) scratch_ = si_->allocState();
    return scratch_;
  }

  Vec2 sample_point(std::size_t k) {
    const DeconflictionUav& u = problem_.uavs[agents_[k]];
    const double r = rng_.uniform01();
    if (r < params_.goal_bias) return goals_[k];
    if (r < params_.goal_bias + params_.thermal_bias) {
      // Thermal local bias: near a believed thermal close to the start-goal segment.
      const Vec2 a = horizontal(u.start.position_m), b = u.goal_m;
      std::vector<const BelievedThermal*> near;
      for (const BelievedThermal& t : problem_.thermals) {
        const Vec2 c = t.centre_at(u.start.t_s);
        const Vec2 ab = b - a;
        const double f = std::clamp((c - a).dot(ab) / std::max(ab.squaredNorm(), 1.0), 0.0, 1.0);
        if ((a + f * ab - c).norm() < tuning::kThermalBiasCorridor_m) near.push_back(&t);
      }
      if (!near.empty()) {
        const BelievedThermal& t = *near[rng_.uniform_index(near.size())];
        const double angle = rng_.uniform(-kPi, kPi), radius = rng_.uniform(0.0, tuning::kThermalBiasSpread * t.radius_m);
        return t.centre_at(u.start.t_s) + radius * Vec2(std::cos(angle), std::sin(angle));
      }
    }
    const Vec2 lo = horizontal(u.start.position_m).cwiseMin(u.goal_m) -
                    Vec2::Constant(params_.sample_margin_m);
    const Vec2 hi = horizontal(u.start.position_m).cwiseMax(u.goal_m) +
                    Vec2::Constant(params_.sample_margin_m);
    return Vec2(rng_.uniform(lo.x(), hi.x()), rng_.uniform(lo.y(), hi.y()));
  }

  void grow_once() {
    const std::size_t n = agents_.size();
    // The steering sampler: a point for each UAV; the nearest node by their sum.
    Motion probe;
    probe.agents.resize(n);
    std::vector<Vec2> targets(n);
    for (std::size_t k = 0; k < n; ++k) {
      targets[k] = sample_point(k);
      probe.agents[k].position_m = Vec3(targets[k].x(), targets[k].y(), 0.0);
    }
    Motion* from = ordered_nearest(*nn_, &probe, joint_distance, motion_id);
    double duration = rng_.uniform(params_.min_control_s, params_.max_control_s);
    if (params_.time_quantum_s > 0.0) {
      duration = std::max(1.0, std::round(duration / params_.time_quantum_s)) * params_.time_quantum_s;
    }
    JointStep step(n);
    for (std::size_t k = 0; k < n; ++k) {
      const TimedState& s = from->agents[k];
      const Vec2 to = targets[k] - horizontal(s.position_m);
      const double error = wrap_pi(std::atan2(to.y(), to.x()) - s.heading_rad);
      const double rate = std::clamp(2.0 * error / duration, -problem_.max_turn_rate_radps,
                                     problem_.max_turn_rate_radps);
      step[k] = ManeuverSegment{from->done[k] ? 0.0 : duration, rate};
    }
    std::vector<TimedState> agents = from->agents;
    std::vector<bool> done = from->done;
    if (!propagate(agents, done, step, duration)) return;
    auto m = std::make_unique<Motion>();
    m->parent = from;
    m->agents = std::move(agents);
    m->done = std::move(done);
    m->step = step;
    double flown = 0.0;
    for (std::size_t k = 0; k < n; ++k) flown += from->done[k] ? 0.0 : problem_.glider.airspeed_mps * duration;
    m->cost_m = from->cost_m + flown;
    // Node rejection: it cannot beat the best solution.
    if (params_.node_rejection && m->cost_m + cost_to_go(*m) >= best_cost_) return;
    m->state = si_->allocState();
    write_state(m->state, m->agents);
    Motion* added = m.get();
    added->id = motions_.size();
    nn_->add(added);
    motions_.push_back(std::move(m));
    if (std::all_of(added->done.begin(), added->done.end(), [](bool d) { return d; })) {
      offer_solution(added, {}, 0.0);
      return;
    }
    // Try to steer on to the goal from promising nodes.
    const double h = cost_to_go(*added);
    if (h < best_heuristic_ || rng_.bernoulli(tuning::kConnectProbability)) {
      best_heuristic_ = std::min(best_heuristic_, h);
      try_connect(added);
    }
  }

  /// Steers every UAV of m for its goal in short steps; offers a solution if valid.
  bool try_connect(Motion* m) {
    const std::size_t n = agents_.size();
    std::vector<TimedState> agents = m->agents;
    std::vector<bool> done = m->done;
    std::vector<JointStep> steps;
    double length = 0.0;
    const double dt = tuning::kSteeringStep_s;
    for (double t = 0.0; t < params_.connect_horizon_s; t += dt) {
      if (std::all_of(done.begin(), done.end(), [](bool d) { return d; })) {
        offer_solution(m, steps, length);
        return true;
      }
      if (m->cost_m + length >= best_cost_) return false;
      JointStep step(n);
      for (std::size_t k = 0; k < n; ++k) {
        if (done[k]) continue;
        const Vec2 to = goals_[k] - horizontal(agents[k].position_m);
        const double error = wrap_pi(std::atan2(to.y(), to.x()) - agents[k].heading_rad);
        const double rate = std::clamp(error / dt, -problem_.max_turn_rate_radps,
                                       problem_.max_turn_rate_radps);
        step[k] = ManeuverSegment{dt, rate};
        length += problem_.glider.airspeed_mps * dt;
      }
      if (!propagate(agents, done, step, dt)) return false;
      steps.push_back(step);
    }
    return false;
  }

  void offer_solution(Motion* m, const std::vector<JointStep>& connection, double length) {
    const double cost = m->cost_m + length;
    if (cost >= best_cost_) return;
    best_cost_ = cost;
    progress_.push_back(AnytimePoint{std::max(0, after_solution_ - 1), cost});
    best_steps_.clear();
    std::vector<const Motion*> chain;
    for (const Motion* p = m; p->parent != nullptr; p = p->parent) chain.push_back(p);
    std::reverse(chain.begin(), chain.end());
    for (const Motion* p : chain) best_steps_.push_back(p->step);
    best_steps_.insert(best_steps_.end(), connection.begin(), connection.end());
    best_nodes_.assign(chain.begin(), chain.end());
  }

  /// Separation-preserving shortcuts: steer straight for the goal from the earliest
  /// node of the best solution that allows it.
  void shortcut() {
    std::vector<const Motion*> nodes = best_nodes_;
    for (const Motion* node : nodes) try_connect(const_cast<Motion*>(node));
  }

  void publish() {
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
    path->append(root_->state);
    for (const Motion* node : best_nodes_) path->append(node->state);
    pdef_->addSolutionPath(path, false, 0.0, getName());
  }

  const DeconflictionProblem& problem_;
  const DeconflictionParams& params_;
  const SpaceTimeCheck& separation_;
  std::vector<std::size_t> agents_;
  std::vector<Vec2> goals_;
  RandomStream rng_;
  std::vector<std::unique_ptr<Motion>> motions_;
  std::unique_ptr<ompl::NearestNeighborsGNATNoThreadSafety<Motion*>> nn_;
  Motion* root_ = nullptr;
  mutable ob::State* scratch_ = nullptr;
  double best_cost_ = kInf;
  double best_heuristic_ = kInf;
  std::vector<JointStep> best_steps_;
  std::vector<const Motion*> best_nodes_;
  std::vector<AnytimePoint> progress_;
  int after_solution_ = 0;
  std::int64_t iterations_ = 0;
};

/// An iteration-count termination condition (OMPL 1.5 has none of its own).
ob::PlannerTerminationCondition after_iterations(std::int64_t limit) {
  auto count = std::make_shared<std::int64_t>(0);
  return ob::PlannerTerminationCondition([count, limit] { return ++*count > limit; });
}

/// Re-propagates a solution into dense trajectories and per-UAV maneuvers.
void realise(const DeconflictionProblem& p, const DeconflictionParams& params,
             const std::vector<std::size_t>& agents, const std::vector<JointStep>& steps,
             DeconflictionResult& out) {
  for (std::size_t k = 0; k < agents.size(); ++k) {
    const std::size_t a = agents[k];
    TimedState s = p.uavs[a].start;
    Trajectory& tr = out.trajectories[a];
    std::vector<ManeuverSegment>& m = out.maneuvers[a];
    tr = {s};
    m.clear();
    double length = 0.0;
    for (const JointStep& step : steps) {
      const ManeuverSegment seg = step[k];
      if (seg.duration_s <= 0.0) break;  // reached its goal
      for (double t = 0.0; t < seg.duration_s - 1e-9; t += params.check_step_s) {
        const double h = std::min(params.check_step_s, seg.duration_s - t);
        s = advance_glide(s, seg.turn_rate_radps, h, p);
        tr.push_back(s);
      }
      length += p.glider.airspeed_mps * seg.duration_s;
      if (!m.empty() && std::abs(m.back().turn_rate_radps - seg.turn_rate_radps) < 1e-12) {
        m.back().duration_s += seg.duration_s;
      } else {
        m.push_back(seg);
      }
      if ((horizontal(s.position_m) - p.uavs[a].goal_m).norm() <= p.goal_radius_m) break;
    }
    out.path_length_m[a] = length;
  }
}

/// Plans the given UAVs of the problem together, against obstacles.
/// Our RRT* for one UAV (rrt_star.hpp).
bool plan_star(const DeconflictionProblem& p, const DeconflictionParams& params, std::size_t a,
               const std::vector<PredictedPath>& obstacles, std::uint64_t seed, DeconflictionResult& out,
               std::vector<AnytimePoint>& progress) {
  const SpaceTimeCheck check(p, params.margin_m, obstacles, params.recovery_s);
  RrtStarPlan plan;
  const bool solved = plan_rrt_star(p, params, a, check, mix64(seed ^ static_cast<std::uint64_t>(p.uavs[a].id.value())),
                                    plan);
  out.iterations += plan.iterations;
  out.rewires += plan.rewires;
  out.rewires_refused += plan.rewires_refused;
  if (!solved) return false;
  out.trajectories[a] = std::move(plan.trajectory);
  out.maneuvers[a] = std::move(plan.maneuver);
  out.path_length_m[a] = plan.length_m;
  progress = std::move(plan.progress);
  return true;
}

/// Plans the given UAVs of the problem together, against obstacles: our RRT* for
/// one UAV if asked, else the RRT with shortcuts. progress: the plan's anytime curve.
bool plan_group(const DeconflictionProblem& p, const DeconflictionParams& params,
                const std::vector<std::size_t>& agents, const std::vector<PredictedPath>& obstacles,
                std::uint64_t seed, DeconflictionResult& out, std::vector<AnytimePoint>& progress) {
  if (params.algorithm == DeconflictionAlgorithm::rrt_star && agents.size() == 1 &&
      plan_star(p, params, agents.front(), obstacles, seed, out, progress)) {
    return true;
  }
  // The RRT with shortcuts: asked for, jointly, or when RRT* found nothing.
  const SpaceTimeCheck separation(p, params.margin_m, obstacles, params.recovery_s);
  double horizon = 0.0;
  for (const std::size_t a : agents) {
    horizon = std::max(horizon, 3.0 * (horizontal(p.uavs[a].start.position_m) - p.uavs[a].goal_m).norm() /
                                    p.glider.airspeed_mps);
  }
  auto si = std::make_shared<ob::SpaceInformation>(
      make_space(p, agents.size(), params.sample_margin_m, p.uavs.front().start.t_s + horizon + 600.0));
  si->setStateValidityChecker(std::make_shared<SpaceTimeValidity>(si, separation, agents));
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  std::vector<TimedState> start;
  std::vector<Vec2> goals;
  for (const std::size_t a : agents) {
    start.push_back(p.uavs[a].start);
    goals.push_back(p.uavs[a].goal_m);
  }
  ob::ScopedState<> s(si);
  write_state(s.get(), start);
  pdef->addStartState(s);
  pdef->setGoal(std::make_shared<GoalsWithin>(si, goals, p.goal_radius_m));
  std::uint64_t key = seed;
  for (const std::size_t a : agents) key = mix64(key ^ static_cast<std::uint64_t>(p.uavs[a].id.value()));
  auto planner = std::make_shared<FlyableRrt>(si, p, params, separation, agents, key);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(after_iterations(params.max_iterations + 1));
  out.iterations += planner->iterations();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return false;
  realise(p, params, agents, planner->solution_steps(), out);
  progress = planner->progress();
  return true;
}

/// The anytime curves of plans made one after another, as one: at each
/// iteration count, the sum of every plan's length after that many.
std::vector<AnytimePoint> merge_progress(const std::vector<std::vector<AnytimePoint>>& curves) {
  std::vector<std::int64_t> at;
  for (const auto& c : curves) {
    for (const AnytimePoint& q : c) at.push_back(q.iterations);
  }
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());
  std::vector<AnytimePoint> out;
  for (const std::int64_t k : at) {
    double total = 0.0;
    for (const auto& c : curves) {
      const auto after = std::upper_bound(c.begin(), c.end(), k,
                                          [](std::int64_t v, const AnytimePoint& q) { return v < q.iterations; });
      total += (after == c.begin() ? c.front() : *(after - 1)).length_m;
    }
    out.push_back(AnytimePoint{k, total});
  }
  return out;
}

/// A UAV planned before, as the next one's obstacle: its altitudes as doubtful as its start's.
PredictedPath as_obstacle(const DeconflictionUav& uav, const Trajectory& t) {
  PredictedPath path{uav.id, t};  // planned from its start, so spread from there
  spread_vertically(path, uav.vertical_doubt_mps, uav.vertical_doubt_s);
  return path;
}

/// One step of dt steered straight for goal: the heading error taken out in
/// half a second, within the turn-rate limit.
TimedState steer_for(const TimedState& s, const Vec2& goal, double dt, const DeconflictionProblem& p) {
  const Vec2 to = goal - horizontal(s.position_m);
  const double error = wrap_pi(heading_for_course(std::atan2(to.y(), to.x()), p.wind_mps, p.glider.airspeed_mps) - s.heading_rad);
  return advance_glide(s, std::clamp(error / tuning::kSteeringTimeConstant_s, -p.max_turn_rate_radps, p.max_turn_rate_radps), dt, p);
}

double direct_length(const DeconflictionProblem& p, std::size_t a) {
  // The steered direct path, ignoring everyone else.
  TimedState s = p.uavs[a].start;
  double length = 0.0;
  for (int i = 0; i < tuning::kDirectPathMaxSteps; ++i) {
    if ((p.uavs[a].goal_m - horizontal(s.position_m)).norm() <= p.goal_radius_m) break;
    s = steer_for(s, p.uavs[a].goal_m, tuning::kSteeringStep_s, p);
    length += p.glider.airspeed_mps * tuning::kSteeringStep_s;
  }
  return length;
}

/// A result with room for every UAV of the problem and their direct lengths.
DeconflictionResult empty_result(const DeconflictionProblem& p) {
  DeconflictionResult out;
  const std::size_t n = p.uavs.size();
  out.trajectories.resize(n);
  out.maneuvers.resize(n);
  out.path_length_m.assign(n, 0.0);
  out.direct_length_m.resize(n);
  for (std::size_t a = 0; a < n; ++a) out.direct_length_m[a] = direct_length(p, a);
  return out;
}

/// The UAVs in `order`, each planned alone against the others and those before it.
bool plan_one_after_another(const DeconflictionProblem& p, const DeconflictionParams& params,
                            const std::vector<std::size_t>& order, std::uint64_t seed,
                            DeconflictionResult& out) {
  std::vector<PredictedPath> obstacles = p.others;
  std::vector<std::vector<AnytimePoint>> curves;
  for (const std::size_t a : order) {
    curves.emplace_back();
    if (!plan_group(p, params, {a}, obstacles, seed, out, curves.back())) return false;
    obstacles.push_back(as_obstacle(p.uavs[a], out.trajectories[a]));
  }
  out.progress = merge_progress(curves);
  return true;
}

double total_m(const std::vector<double>& lengths_m) {
  double sum = 0.0;
  for (const double l : lengths_m) sum += l;
  return sum;
}

/// rrt_star, planned one after another: whoever is planned first flies its
/// direct path and the others give way, so when that costs more than
/// tuning::kRrtStarReverseOverhead over the direct paths, the reverse order is
/// planned too and the shorter plan kept (out's counts include both).
void keep_shorter_reversed(const DeconflictionProblem& p, const DeconflictionParams& params,
                           const std::vector<std::size_t>& reversed, std::uint64_t seed, DeconflictionResult& out) {
  if (total_m(out.path_length_m) <= (1.0 + tuning::kRrtStarReverseOverhead) * total_m(out.direct_length_m)) return;
  DeconflictionResult other = out;
  const bool planned = plan_one_after_another(p, params, reversed, seed, other);
  if (planned && total_m(other.path_length_m) < total_m(out.path_length_m)) {
    other.method = DeconflictionMethod::sequential_reversed;
    out = std::move(other);
    return;
  }
  out.iterations = other.iterations;
  out.rewires = other.rewires;
  out.rewires_refused = other.rewires_refused;
}

/// The roundabout's plan (roundabout.hpp) in out, whose counts (iterations,
/// rewires) stay those of the attempts made before it.
void adopt_roundabout(DeconflictionResult& out, DeconflictionResult&& round) {
  out.trajectories = std::move(round.trajectories);
  out.maneuvers = std::move(round.maneuvers);
  out.path_length_m = std::move(round.path_length_m);
  out.progress = {AnytimePoint{0, total_m(out.path_length_m)}};
  out.method = DeconflictionMethod::roundabout;
}

/// rrt_star, one after another, for two or more UAVs: whoever is planned first
/// flies its direct path and the others give way, so the roundabout, which
/// shares the detour, is tried first (if params.roundabout) and kept if it is within
/// tuning::kRoundaboutAcceptOverhead of the direct paths; else the UAVs are
/// planned in turn (and reversed, keep_shorter_reversed), and the roundabout
/// kept if shorter, or if they cannot be.
bool plan_star_in_turn(const DeconflictionProblem& p, const DeconflictionParams& params,
                       const std::vector<std::size_t>& order, const std::vector<std::size_t>& reversed,
                       std::uint64_t seed, DeconflictionResult& out) {
  DeconflictionResult round = out;
  const bool circled = params.roundabout && plan_roundabout(p, params, round);
  const double round_m = circled ? total_m(round.path_length_m) : kInf;
  if (round_m <= (1.0 + tuning::kRoundaboutAcceptOverhead) * total_m(out.direct_length_m)) {
    adopt_roundabout(out, std::move(round));
    return true;
  }
  if (plan_one_after_another(p, params, order, seed, out)) {
    out.method = DeconflictionMethod::sequential;
    keep_shorter_reversed(p, params, reversed, seed, out);
    if (round_m < total_m(out.path_length_m)) adopt_roundabout(out, std::move(round));
    return true;
  }
  if (circled) adopt_roundabout(out, std::move(round));
  return circled;
}

/// The strategy's attempts in turn (sequential: in order, reversed, then jointly;
/// joint: jointly, then in order); the first that plans sets out.method.
bool plan_by_strategy(const DeconflictionProblem& p, const DeconflictionParams& params,
                      std::uint64_t seed, DeconflictionResult& out) {
  const std::size_t n = p.uavs.size();
  std::vector<std::size_t> order(n);
  for (std::size_t a = 0; a < n; ++a) order[a] = a;
  const std::vector<std::size_t> reversed(order.rbegin(), order.rend());
  const auto attempt = [&](bool planned, DeconflictionMethod method) {
    if (planned) out.method = method;
    return planned;
  };
  if (params.strategy == DeconflictionStrategy::sequential) {
    const bool star = params.algorithm == DeconflictionAlgorithm::rrt_star && n > 1;
    if (star ? plan_star_in_turn(p, params, order, reversed, seed, out)
             : attempt(plan_one_after_another(p, params, order, seed, out), DeconflictionMethod::sequential)) {
      return true;
    }
    return (n > 1 && attempt(plan_one_after_another(p, params, reversed, seed, out),
                             DeconflictionMethod::sequential_reversed)) ||
           (n > 1 && attempt(plan_group(p, params, order, p.others, seed, out, out.progress),
                             DeconflictionMethod::joint));
  }
  return attempt(plan_group(p, params, order, p.others, seed, out, out.progress), DeconflictionMethod::joint) ||
         attempt(plan_one_after_another(p, params, order, seed, out), DeconflictionMethod::sequential);
}

/// The safe fallback (deconfliction.hpp): one UAV holds (a circle either way, or
/// straight on) or escapes (turns onto another heading at full bank, then flies
/// straight) while the others steer for their goals, if that is checked to keep
/// separation. Candidates in a fixed order; the first that is valid is taken.
class Fallback {
 public:
  Fallback(const DeconflictionProblem& p, const DeconflictionParams& params)
      : p_(p), params_(params), check_(p, params.margin_m, p.others, params.recovery_s), all_(p.uavs.size()),
        hold_s_(hold_duration_s()), candidates_(make_candidates()) {
    for (std::size_t a = 0; a < all_.size(); ++a) all_[a] = a;
  }

  /// Tries every holder (the last UAV first) with every candidate; fills out with
  /// the first that keeps separation.
  bool resolve(DeconflictionResult& out) const {
    for (std::size_t h = p_.uavs.size(); h-- > 0;) {
      for (const Candidate& c : candidates_) {
        std::vector<Trajectory> tr;
        if (!fly(h, c, tr)) continue;
        take(h, c, std::move(tr), out);
        return true;
      }
    }
    return false;
  }

 private:
  struct Candidate {
    std::vector<ManeuverSegment> segments;
    bool escape = false;
  };

  /// As long as the lowest UAV can glide above the minimum altitude (at least 10 s):
  /// a low UAV's fallback is checked for what it can fly, and replanned after.
  double hold_duration_s() const {
    double lowest_z_m = kInf;
    for (const DeconflictionUav& u : p_.uavs) lowest_z_m = std::min(lowest_z_m, u.start.position_m.z());
    const double glide_s =
        std::floor((lowest_z_m - p_.glider.min_altitude_m) / std::max(p_.glider.sink_rate_mps, 1e-3)) - 1.0;
    return std::min(params_.fallback_hold_s, std::max(10.0, glide_s));
  }

  /// Holds (left, right, straight), then escapes: the reverse course first.
  std::vector<Candidate> make_candidates() const {
    std::vector<Candidate> candidates;
    const double max_rate = p_.max_turn_rate_radps;
    for (const double hold_rate : {max_rate, -max_rate, 0.0}) {
      candidates.push_back({{ManeuverSegment{hold_s_, hold_rate}}, false});
    }
    for (const int eighths : {4, 3, -3, 2, -2, 1, -1}) {
      const double turn_rad = eighths * kPi / 4.0;
      const double rate = std::copysign(max_rate, turn_rad);
      double turn_s = std::abs(turn_rad) / max_rate;
      if (params_.time_quantum_s > 0.0) {
        turn_s = std::max(1.0, std::round(turn_s / params_.time_quantum_s)) * params_.time_quantum_s;
      }
      candidates.push_back({{ManeuverSegment{turn_s, rate},
                             ManeuverSegment{std::max(0.0, hold_s_ - turn_s), 0.0}},
                            true});
    }
    return candidates;
  }

  /// Flies segments from t for dt, splitting the step where a segment ends, so the
  /// path checked is the one the autopilot will fly.
  TimedState fly_segments(TimedState s, const std::vector<ManeuverSegment>& segments, double t,
                          double dt) const {
    while (dt > 1e-12) {
      double start = 0.0;
      std::size_t k = 0;
      while (k < segments.size() && t >= start + segments[k].duration_s - 1e-9) start += segments[k++].duration_s;
      const double rate = k < segments.size() ? segments[k].turn_rate_radps : segments.back().turn_rate_radps;
      const double h = k < segments.size() ? std::min(dt, start + segments[k].duration_s - t) : dt;
      s = advance_glide(s, rate, h, p_);
      t += h;
      dt -= h;
    }
    return s;
  }

  /// UAV h flies candidate c, the others steer for their goals, for the hold;
  /// false as soon as separation is lost. tr: every UAV's path, every check step.
  bool fly(std::size_t h, const Candidate& c, std::vector<Trajectory>& tr) const {
    const std::size_t n = p_.uavs.size();
    const double dt = params_.check_step_s;
    std::vector<TimedState> agents;
    std::vector<bool> done(n, false);
    for (const DeconflictionUav& u : p_.uavs) agents.push_back(u.start);
    tr.assign(n, {});
    for (std::size_t a = 0; a < n; ++a) tr[a] = {agents[a]};
    bool ok = true;
    for (double t = 0.0; t < hold_s_ && ok; t += dt) {
      for (std::size_t a = 0; a < n; ++a) {
        if (done[a]) {
          agents[a].t_s += dt;
          continue;
        }
        agents[a] = a == h ? fly_segments(agents[a], c.segments, t, dt)
                           : steer_for(agents[a], p_.uavs[a].goal_m, dt, p_);
        tr[a].push_back(agents[a]);
        if (a != h && (horizontal(agents[a].position_m) - p_.uavs[a].goal_m).norm() <= p_.goal_radius_m) {
          done[a] = true;
        }
      }
      ok = check_.valid(agents, done, all_);
    }
    return ok;
  }

  /// The others fly their plans on: only the holder has a maneuver.
  void take(std::size_t h, const Candidate& c, std::vector<Trajectory> tr,
            DeconflictionResult& out) const {
    out.status = DeconflictionStatus::fallback_hold;
    out.method = c.escape ? DeconflictionMethod::escape : DeconflictionMethod::hold;
    out.holding = p_.uavs[h].id;
    out.trajectories = std::move(tr);
    for (std::size_t a = 0; a < p_.uavs.size(); ++a) {
      out.maneuvers[a] = {};
      out.path_length_m[a] = p_.glider.airspeed_mps *
                             (static_cast<double>(out.trajectories[a].size()) - 1.0) * params_.check_step_s;
    }
    out.maneuvers[h] = c.segments;
    out.min_separation_m = min_separation(out.trajectories, p_.others, p_.separation);
  }

  const DeconflictionProblem& p_;
  const DeconflictionParams& params_;
  const SpaceTimeCheck check_;
  std::vector<std::size_t> all_;
  double hold_s_;
  std::vector<Candidate> candidates_;
};

}  // namespace

namespace {

/// Positions along a trajectory at times that never decrease: state_at's
/// position (the same arithmetic, so the same doubles), found by walking
/// forward instead of a search per time.
class TrajectoryWalk {
 public:
  explicit TrajectoryWalk(const Trajectory& t) : t_(t) {}

  Vec3 position_at(double t_s) {
    if (t_s <= t_.front().t_s) return t_.front().position_m;
    if (t_s >= t_.back().t_s) return t_.back().position_m;
    while (!(t_s < t_[next_].t_s)) ++next_;  // the first sample after t_s (upper_bound)
    const TimedState& a = t_[next_ - 1];
    const TimedState& b = t_[next_];
    const double f = (t_s - a.t_s) / (b.t_s - a.t_s);
    return a.position_m + f * (b.position_m - a.position_m);
  }

 private:
  const Trajectory& t_;
  std::size_t next_ = 1;
};

}  // namespace

double min_separation(const std::vector<Trajectory>& trajectories,
                      const std::vector<PredictedPath>& others, const SeparationMinima& minima,
                      double step_s) {
  std::vector<const Trajectory*> all;
  for (const Trajectory& t : trajectories) all.push_back(&t);
  for (const PredictedPath& o : others) all.push_back(&o.samples);
  double t0 = kInf, t1 = -kInf;
  for (const Trajectory* t : all) {
    if (t->empty()) continue;
    t0 = std::min(t0, t->front().t_s);
    t1 = std::max(t1, t->back().t_s);
  }
  std::vector<TrajectoryWalk> walks;
  for (const Trajectory* t : all) walks.emplace_back(*t);
  std::vector<Vec3> at(all.size());
  double best = kInf;
  for (double t = t0; t <= t1 + 1e-9; t += step_s) {
    // Each trajectory's position at t, once, where some pair below needs it.
    for (std::size_t j = 0; j < all.size(); ++j) {
      if (!all[j]->empty() && t <= all[j]->back().t_s && (j < trajectories.size() || t >= all[j]->front().t_s)) {
        at[j] = walks[j].position_at(t);
      }
    }
    for (std::size_t i = 0; i < trajectories.size(); ++i) {
      const Trajectory& a = trajectories[i];
      if (a.empty() || t > a.back().t_s) continue;
      for (std::size_t j = i + 1; j < all.size(); ++j) {
        const Trajectory& b = *all[j];
        if (b.empty() || t > b.back().t_s || t < b.front().t_s) continue;
        if (std::abs(at[i].z() - at[j].z()) < minima.vertical_m) {
          best = std::min(best, horizontal(at[i] - at[j]).norm());
        }
      }
    }
  }
  return best;
}

DeconflictionResult deconflict(const DeconflictionProblem& p, const DeconflictionParams& params,
                               std::uint64_t seed) {
  DeconflictionResult out = empty_result(p);
  // Plan the UAVs as the strategy says.
  if (plan_by_strategy(p, params, seed, out)) {
    out.status = DeconflictionStatus::solved;
    out.min_separation_m = min_separation(out.trajectories, p.others, p.separation);
    return out;
  }
  // Nothing found within the budget: one UAV holds or escapes, if that is safe.
  if (Fallback(p, params).resolve(out)) return out;
  out.status = DeconflictionStatus::failed;
  out.method = DeconflictionMethod::none;
  return out;
}

Flyability check_flyable(const Trajectory& tr, const DeconflictionProblem& p, double resample_s) {
  Flyability f;
  f.flyable = tr.size() >= 2;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    if (!(tr[i].t_s > tr[i - 1].t_s)) f.flyable = false;  // time must run forward
  }
  if (!f.flyable) return f;
  const double v = p.glider.airspeed_mps;
  for (double t = tr.front().t_s; t + resample_s <= tr.back().t_s + 1e-9; t += resample_s) {
    const TimedState a = state_at(tr, t), b = state_at(tr, t + resample_s);
    // In the air mass: the ground displacement less the wind's.
    const Vec2 moved = horizontal(b.position_m - a.position_m) - p.wind_mps * resample_s;
    const double speed = moved.norm() / resample_s;
    const double rate = std::abs(wrap_pi(b.heading_rad - a.heading_rad)) / resample_s;
    const Vec2 mid = 0.5 * (horizontal(a.position_m) + horizontal(b.position_m));
    const double expected = believed_vertical_wind(p.thermals, mid, t) - p.glider.sink_rate_mps;
    const double climb = (b.position_m.z() - a.position_m.z()) / resample_s;
    f.worst_speed_error = std::max(f.worst_speed_error, std::abs(speed - v) / v);
    f.worst_turn_rate_radps = std::max(f.worst_turn_rate_radps, rate);
    f.worst_sink_error_mps = std::max(f.worst_sink_error_mps, std::abs(climb - expected));
    // The glider moves through the air where it points (no motion at all fails
    // the speed test).
    if (moved.norm() > 1e-9) {
      const double heading = state_at(tr, t + 0.5 * resample_s).heading_rad;
      const double track_error = std::abs(wrap_pi(std::atan2(moved.y(), moved.x()) - heading));
      f.worst_track_error_rad = std::max(f.worst_track_error_rad, track_error);
    }
  }
  f.flyable = f.worst_speed_error <= tuning::kFlyableSpeedTolerance &&
              f.worst_turn_rate_radps <= tuning::kFlyableTurnRateFactor * p.max_turn_rate_radps &&
              f.worst_sink_error_mps <= tuning::kFlyableSinkTolerance_mps &&
              f.worst_track_error_rad <= p.max_turn_rate_radps * resample_s;
  return f;
}

}  // namespace soarsim::planner
