// The conflict case reader (sim/conflict_case.cpp): the keys added for the
// benchmark's classes (class, area, traffic), each read strictly.

#include "soarsim/sim/conflict_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace soarsim::sim {
namespace {

const char* const kUavs =
    "uavs:\n"
    "  - {id: 0, x_m: 0, y_m: 0, z_m: 400, heading_rad: 0, goal_x_m: 2000, goal_y_m: 0}\n"
    "  - {id: 1, x_m: 1000, y_m: -1000, z_m: 400, heading_rad: 1.5708, goal_x_m: 1000, goal_y_m: 1000}\n";

ConflictCase parse(const std::string& more) { return parse_conflict_case("c.yaml", kUavs + more); }

/// The error parse gives: "LINE:COL KEY: message".
std::string case_error_of(const std::string& more) {
  try {
    parse(more);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "c.yaml");
    return std::to_string(e.mark().line) + ":" + std::to_string(e.mark().column) + " " + e.key() + ": " +
           e.message();
  }
  return "(no error)";
}

TEST(ConflictCase, TheClassIsReadAndUnclassifiedWithout) {
  EXPECT_EQ(parse("").case_class, "unclassified");
  EXPECT_EQ(parse("class: area-edge\n").case_class, "area-edge");
  EXPECT_NE(case_error_of("class: ''\n").find("4:1 class: is empty"), std::string::npos) << case_error_of("class: ''\n");
  EXPECT_NE(case_error_of("class: [a]\n").find("class"), std::string::npos);
}

TEST(ConflictCase, TheAreaIsReadIntoTheProblem) {
  EXPECT_FALSE(parse("").problem.area.has_value());
  const ConflictCase c = parse("area: {x_min_m: -100, y_min_m: -1200, x_max_m: 2100, y_max_m: 1200}\n");
  ASSERT_TRUE(c.problem.area.has_value());
  EXPECT_EQ(c.problem.area->min_m, Vec2(-100.0, -1200.0));
  EXPECT_EQ(c.problem.area->max_m, Vec2(2100.0, 1200.0));
}

TEST(ConflictCase, ABadAreaNamesItsKey) {
  EXPECT_NE(case_error_of("area: {x_min_m: 0, y_min_m: -1200, x_max_m: 0, y_max_m: 1200}\n").find("area.x_max_m:"),
            std::string::npos);
  EXPECT_NE(case_error_of("area: {x_min_m: 0, y_min_m: 10, x_max_m: 3000, y_max_m: -5}\n").find("area.y_max_m:"),
            std::string::npos);
  EXPECT_NE(case_error_of("area: {x_min_m: 0, y_min_m: -1, x_max_m: 3000}\n").find("missing required value area.y_max_m"),
            std::string::npos);
  const std::string unknown = case_error_of("area: {x_min_m: 0, y_min_m: -1, x_max_m: 3, y_max_m: 3, z_max_m: 9}\n");
  EXPECT_NE(unknown.find("4:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("area.z_max_m"), std::string::npos) << unknown;
  // UAV 0's goal (2000, 0) is outside.
  const std::string goal = case_error_of("area: {x_min_m: -100, y_min_m: -1200, x_max_m: 1900, y_max_m: 1200}\n");
  EXPECT_NE(goal.find("area: the goal of UAV 0 lies outside the area"), std::string::npos) << goal;
  EXPECT_NE(case_error_of("area: [0, 1]\n").find("area"), std::string::npos);
}

TEST(ConflictCase, TheWindIsReadIntoTheProblemAndTheTraffic) {
  EXPECT_EQ(parse("").problem.wind_mps, Vec2::Zero());
  const ConflictCase c = parse(
      "wind: {x_mps: 3, y_mps: -4}\n"
      "traffic:\n"
      "  - {id: 7, x_m: 0, y_m: 500, z_m: 405, heading_rad: 0, goal_x_m: 2000, goal_y_m: 500}\n");
  EXPECT_EQ(c.problem.wind_mps, Vec2(3.0, -4.0));
  // The traffic crabs into the 4 m/s from the north along its course, at 3 m/s
  // tailwind plus what of the airspeed the crosswind leaves.
  const planner::Trajectory& t = c.problem.others.at(0).samples;
  const planner::TimedState s = planner::state_at(t, 60.0);
  EXPECT_NEAR(s.position_m.y(), 500.0, 1.0);
  EXPECT_NEAR(s.position_m.x(), 60.0 * (3.0 + std::sqrt(13.89 * 13.89 - 16.0)), 30.0);
  EXPECT_NE(case_error_of("wind: {x_mps: 60}\n").find("wind.x_mps"), std::string::npos);
  EXPECT_NE(case_error_of("wind: {x_mps: 10, y_mps: 10}\n").find("wind: is as fast as the airspeed"),
            std::string::npos);
  EXPECT_NE(case_error_of("wind: {z_mps: 1}\n").find("wind.z_mps"), std::string::npos);
}

const char* const kTraffic =
    "traffic:\n"
    "  - {id: 7, x_m: 0, y_m: 500, z_m: 405, heading_rad: -0.4636, goal_x_m: 2000, goal_y_m: -500}\n";

TEST(ConflictCase, TrafficIsPredictedIntoTheOthersAsTheDirectPathsAre) {
  EXPECT_TRUE(parse("").problem.others.empty());
  const ConflictCase c = parse(kTraffic);
  ASSERT_EQ(c.problem.others.size(), 1u);
  EXPECT_EQ(c.problem.others[0].uav, UavId{7});
  EXPECT_EQ(c.problem.uavs.size(), 2u) << "traffic is not planned";
  planner::DeconflictionUav t;
  t.id = UavId{7};
  t.start.position_m = Vec3(0.0, 500.0, 405.0);
  t.start.heading_rad = -0.4636;
  t.goal_m = Vec2(2000.0, -500.0);
  const planner::PredictedPath expected = predict_direct_path(t, c.problem, c.params);
  ASSERT_EQ(c.problem.others[0].samples.size(), expected.samples.size());
  EXPECT_EQ(c.problem.others[0].samples.back().position_m, expected.samples.back().position_m);
  EXPECT_NEAR(c.problem.others[0].samples[1].t_s - c.problem.others[0].samples[0].t_s, c.params.check_step_s, 1e-12);
}

TEST(ConflictCase, BadTrafficNamesItsKey) {
  EXPECT_NE(case_error_of("traffic: []\n").find("traffic: the list is empty"), std::string::npos);
  const std::string clash = case_error_of(
      "traffic:\n  - {id: 1, x_m: 0, y_m: 500, z_m: 405, heading_rad: 0, goal_x_m: 20, goal_y_m: 0}\n");
  EXPECT_NE(clash.find("5:"), std::string::npos) << clash;
  EXPECT_NE(clash.find("traffic[0].id: is used by another UAV"), std::string::npos) << clash;
  EXPECT_NE(case_error_of("traffic:\n  - {id: 5, x_m: 0, y_m: 500, z_m: 405, heading_rad: 0, goal_x_m: 20}\n")
                .find("missing required value traffic[0].goal_y_m"),
            std::string::npos);
  EXPECT_NE(case_error_of("traffic:\n  - {id: 5, x_m: 0, y_m: 5, z_m: 400, heading_rad: 0, goal_x_m: 20, goal_y_m: 0, v: 1}\n")
                .find("traffic[0].v"),
            std::string::npos);
  EXPECT_NE(case_error_of("traffic:\n  - {id: 5, x_m: 0, y_m: 5, z_m: 400, heading_rad: 0, goal_x_m: 2, goal_y_m: 0, t_s: 3}\n")
                .find("traffic: every UAV must start at the t_s of the uavs"),
            std::string::npos);
  EXPECT_NE(case_error_of("traffic: {id: 5}\n").find("traffic: expected a list"), std::string::npos);
}

TEST(ConflictCase, AnUnknownTopLevelKeyIsStillAnError) {
  EXPECT_NE(case_error_of("traffics: []\n").find("traffics"), std::string::npos);
}

}  // namespace
}  // namespace soarsim::sim
