// The paper's formulation (§V), as a baseline for soarsim bench-rrt: vanilla OMPL
// geometric RRTstar on the joint space of the UAVs in conflict, (x, y, z,
// heading) each plus time, with OMPL's straight-line interpolation.

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "soarsim/planner/deconfliction.hpp"

namespace soarsim::planner {
namespace {

namespace ob = ompl::base;

struct Layout {
  std::size_t n;
  double t_of(const ob::State* s) const {
    return s->as<ob::CompoundState>()
        ->as<ob::RealVectorStateSpace::StateType>(static_cast<unsigned>(2 * n))
        ->values[0];
  }
  Vec3 xyz(const ob::State* s, std::size_t k) const {
    const auto* v = s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(
        static_cast<unsigned>(2 * k));
    return {v->values[0], v->values[1], v->values[2]};
  }
  double heading(const ob::State* s, std::size_t k) const {
    return s->as<ob::CompoundState>()
        ->as<ob::SO2StateSpace::StateType>(static_cast<unsigned>(2 * k + 1))
        ->value;
  }
};

class BaselineValidity : public ob::StateValidityChecker {
 public:
  BaselineValidity(const ob::SpaceInformationPtr& si, const DeconflictionProblem& p)
      : ob::StateValidityChecker(si), p_(p), layout_{p.uavs.size()} {}
  bool isValid(const ob::State* s) const override {
    const double t = layout_.t_of(s);
    for (std::size_t k = 0; k < layout_.n; ++k) {
      const Vec3 a = layout_.xyz(s, k);
      if (a.z() < p_.glider.min_altitude_m) return false;
      for (std::size_t j = k + 1; j < layout_.n; ++j) {
        if (separation_lost(a, layout_.xyz(s, j), p_.separation)) return false;
      }
      for (const PredictedPath& o : p_.others) {
        if (!o.samples.empty() && separation_lost(a, state_at(o.samples, t).position_m, p_.separation)) {
          return false;
        }
      }
    }
    return true;
  }

 private:
  const DeconflictionProblem& p_;
  Layout layout_;
};

class BaselineGoal : public ob::GoalRegion {
 public:
  BaselineGoal(const ob::SpaceInformationPtr& si, const DeconflictionProblem& p)
      : ob::GoalRegion(si), p_(p), layout_{p.uavs.size()} {
    setThreshold(1e-6);
  }
  double distanceGoal(const ob::State* s) const override {
    double worst = 0.0;
    for (std::size_t k = 0; k < layout_.n; ++k) {
      worst = std::max(worst,
                       horizontal(layout_.xyz(s, k)).operator-(p_.uavs[k].goal_m).norm() - p_.goal_radius_m);
    }
    return std::max(0.0, worst);
  }

 private:
  const DeconflictionProblem& p_;
  Layout layout_;
};


/// The paper's joint space: (x, y, z) and heading per UAV, plus time, all of
/// weight 1; horizontal bounds the start-goal box grown by 300 m, altitude from
/// the minimum to 50 m above the highest start, time up to time_bound_factor
/// times the longest direct flight.
ob::StateSpacePtr baseline_space(const DeconflictionProblem& p, double time_bound_factor) {
  Vec2 lo = horizontal(p.uavs[0].start.position_m), hi = lo;
  double z_hi = -std::numeric_limits<double>::infinity(), direct_time = 0.0;
  for (const DeconflictionUav& u : p.uavs) {
    lo = lo.cwiseMin(horizontal(u.start.position_m)).cwiseMin(u.goal_m);
    hi = hi.cwiseMax(horizontal(u.start.position_m)).cwiseMax(u.goal_m);
    z_hi = std::max(z_hi, u.start.position_m.z());
    direct_time = std::max(direct_time,
                           (horizontal(u.start.position_m) - u.goal_m).norm() / p.glider.airspeed_mps);
  }
  auto space = std::make_shared<ob::CompoundStateSpace>();
  for (std::size_t k = 0; k < p.uavs.size(); ++k) {
    auto xyz = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds b(3);
    b.setLow(0, lo.x() - 300.0);
    b.setHigh(0, hi.x() + 300.0);
    b.setLow(1, lo.y() - 300.0);
    b.setHigh(1, hi.y() + 300.0);
    b.setLow(2, p.glider.min_altitude_m);
    b.setHigh(2, z_hi + 50.0);
    xyz->setBounds(b);
    space->addSubspace(xyz, 1.0);
    space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  }
  auto time = std::make_shared<ob::RealVectorStateSpace>(1);
  const double t0 = p.uavs[0].start.t_s;
  time->setBounds(t0, t0 + time_bound_factor * direct_time);
  space->addSubspace(time, 1.0);
  return space;
}

/// The UAVs' start states as one joint state.
void write_start(const DeconflictionProblem& p, ob::ScopedState<>& start) {
  const std::size_t n = p.uavs.size();
  auto* c = start->as<ob::CompoundState>();
  for (std::size_t k = 0; k < n; ++k) {
    auto* v = c->as<ob::RealVectorStateSpace::StateType>(static_cast<unsigned>(2 * k));
    v->values[0] = p.uavs[k].start.position_m.x();
    v->values[1] = p.uavs[k].start.position_m.y();
    v->values[2] = p.uavs[k].start.position_m.z();
    c->as<ob::SO2StateSpace::StateType>(static_cast<unsigned>(2 * k + 1))->value = p.uavs[k].start.heading_rad;
  }
  c->as<ob::RealVectorStateSpace::StateType>(static_cast<unsigned>(2 * n))->values[0] = p.uavs[0].start.t_s;
}

/// Each UAV's part of the solution path's states, in order.
std::vector<Trajectory> trajectories_of(ompl::geometric::PathGeometric& path, std::size_t n) {
  std::vector<Trajectory> out(n);
  const Layout layout{n};
  for (const ob::State* s : path.getStates()) {
    for (std::size_t k = 0; k < n; ++k) {
      out[k].push_back(TimedState{layout.t_of(s), layout.xyz(s, k), layout.heading(s, k), ThermalId::none()});
    }
  }
  return out;
}

}  // namespace

BaselineResult baseline_rrtstar(const DeconflictionProblem& p, int iterations,
                                double time_bound_factor) {
  const std::size_t n = p.uavs.size();
  auto si = std::make_shared<ob::SpaceInformation>(baseline_space(p, time_bound_factor));
  si->setStateValidityChecker(std::make_shared<BaselineValidity>(si, p));
  si->setStateValidityCheckingResolution(0.005);
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si);
  write_start(p, start);
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<BaselineGoal>(si, p));
  auto planner = std::make_shared<ompl::geometric::RRTstar>(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  // Stopped by iteration count, never by wall time.
  auto count = std::make_shared<std::int64_t>(0);
  const ob::PlannerStatus status =
      planner->solve(ob::PlannerTerminationCondition([count, iterations] { return ++*count > iterations; }));
  BaselineResult out;
  out.iterations = *count;
  out.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  out.trajectories.resize(n);
  if (!out.solved) return out;
  out.trajectories =
      trajectories_of(*std::static_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath()), n);
  return out;
}

}  // namespace soarsim::planner
