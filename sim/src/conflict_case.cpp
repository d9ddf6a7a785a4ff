#include "soarsim/sim/conflict_case.hpp"

#include <cmath>
#include <set>

#include "soarsim/common/angles.hpp"
#include "soarsim/planner/conflict.hpp"
#include "soarsim/planner/guidance.hpp"
#include "soarsim/sim/glider.hpp"
#include "param_checks.hpp"
#include "yaml_reader.hpp"

namespace soarsim::sim {
namespace {

using yaml::Bounds;
using yaml::Map;

/// glider: the scenario's GliderParams table (Table I defaults, max bank 30 degrees).
GliderParams read_glider(Map m, planner::DeconflictionProblem& p) {
  GliderParams g;
  yaml::read_params(m, g);
  m.finish();
  p.glider.airspeed_mps = g.airspeed_mps;
  p.glider.sink_rate_mps = g.sink_rate_mps();
  p.glider.climb_rate_mps = g.climb_rate_mps;
  p.glider.physical_climb = g.climb_model == ClimbModel::physical;
  p.glider.min_altitude_m = g.min_altitude_m;
  p.max_turn_rate_radps = g.max_turn_rate_radps();
  return g;
}

void read_separation(Map m, planner::DeconflictionProblem& p) {
  yaml::read_params(m, p.separation);
  m.read("goal_radius_m", p.goal_radius_m, Bounds::open_closed(0.0, 1e4));
  m.finish();
}

/// Every horizontal coordinate of a case: a conflict is local, and 1,000 km keeps
/// every distance and time far from overflow.
const Bounds kCoordinate = Bounds::closed(-1e6, 1e6);

planner::DeconflictionUav read_uav(const Map& root, const YAML::Node& node, const std::string& path,
                                   SourceMark where, const GliderParams& g,
                                   std::set<std::int64_t>& ids) {
  Map u(root.document(), node, path, where);
  planner::DeconflictionUav d;
  int id = 0;
  u.require("id", id, Bounds::closed(0, 1000000));
  if (!ids.insert(id).second) u.fail("id", "is used by another UAV");
  d.id = UavId{id};
  u.require("x_m", d.start.position_m.x(), kCoordinate);
  u.require("y_m", d.start.position_m.y(), kCoordinate);
  u.require("z_m", d.start.position_m.z(), Bounds::open_closed(g.min_altitude_m, 20000.0));
  u.require("heading_rad", d.start.heading_rad);
  d.start.heading_rad = wrap_pi(d.start.heading_rad);
  u.require("goal_x_m", d.goal_m.x(), kCoordinate);
  u.require("goal_y_m", d.goal_m.y(), kCoordinate);
  u.read("t_s", d.start.t_s, Bounds::closed(0.0, 1e7));
  u.finish();
  return d;
}

void read_uavs(Map& root, const GliderParams& g, planner::DeconflictionProblem& p,
               std::set<std::int64_t>& ids) {
  const bool has_uavs = root.sequence("uavs", [&](const YAML::Node& node, const std::string& path,
                                                  SourceMark where) {
    p.uavs.push_back(read_uav(root, node, path, where, g, ids));
  });
  if (!has_uavs) root.fail_here("missing required value uavs");
  if (p.uavs.empty()) root.fail("uavs", "the list is empty: give at least one UAV");
  for (const auto& u : p.uavs) {
    if (u.start.t_s != p.uavs.front().start.t_s) root.fail("uavs", "every UAV must start at the same t_s");
  }
}

void read_thermals(Map& root, planner::DeconflictionProblem& p) {
  root.sequence("thermals", [&](const YAML::Node& node, const std::string& path, SourceMark where) {
    Map t(root.document(), node, path, where);
    planner::BelievedThermal b;
    b.id = ThermalId{static_cast<std::int64_t>(p.thermals.size())};
    b.identified = true;
    b.expires_s = 1e9;
    t.require("x_m", b.reference_centre_m.x(), kCoordinate);
    t.require("y_m", b.reference_centre_m.y(), kCoordinate);
    t.require("peak_mps", b.strength_mps, Bounds::closed(0.0, 50.0));
    t.require("radius_m", b.radius_m, Bounds::open_closed(0.0, 1e4));
    t.read("drift_x_mps", b.drift_mps.x(), Bounds::closed(-50.0, 50.0));
    t.read("drift_y_mps", b.drift_mps.y(), Bounds::closed(-50.0, 50.0));
    b.reference_time_s = p.uavs.front().start.t_s;
    t.finish();
    p.thermals.push_back(b);
  });
}

/// planner: the seed and every deconfliction parameter a scenario takes (one table).
void read_planner(Map m, ConflictCase& c) {
  m.read("seed", c.seed);
  yaml::read_params(m, c.params);
  check_deconfliction(m, c.params);
  m.finish();
}

/// area: the mission area the plans must stay in; every goal inside it.
void read_area(Map& root, planner::DeconflictionProblem& p) {
  if (!root.has("area")) return;
  Map m = root.map("area");
  planner::PlanarBounds b;
  m.require("x_min_m", b.min_m.x(), kCoordinate);
  m.require("y_min_m", b.min_m.y(), kCoordinate);
  m.require("x_max_m", b.max_m.x(), Bounds::open_closed(b.min_m.x(), *kCoordinate.max));
  m.require("y_max_m", b.max_m.y(), Bounds::open_closed(b.min_m.y(), *kCoordinate.max));
  m.finish();
  for (const planner::DeconflictionUav& u : p.uavs) {
    if (!b.contains(u.goal_m)) {
      root.fail("area", "the goal of UAV " + std::to_string(u.id.value()) + " lies outside the area");
    }
  }
  p.area = b;
}

/// wind: the horizontal wind the UAVs believe (and fly in): maneuvers are flown in
/// the air mass it carries, traffic flies its courses with their wind correction.
void read_wind(Map& root, planner::DeconflictionProblem& p) {
  if (!root.has("wind")) return;
  Map m = root.map("wind");
  m.read("x_mps", p.wind_mps.x(), Bounds::closed(-50.0, 50.0));
  m.read("y_mps", p.wind_mps.y(), Bounds::closed(-50.0, 50.0));
  m.finish();
  if (p.wind_mps.norm() >= p.glider.airspeed_mps) {
    root.fail("wind", "is as fast as the airspeed or faster: no UAV could fly against it");
  }
}

/// traffic: UAVs already committed to flying straight for their goals, predicted
/// as the direct paths are, into problem.others; ids distinct from the uavs'.
void read_traffic(Map& root, const GliderParams& g, ConflictCase& c, std::set<std::int64_t>& ids) {
  std::vector<planner::DeconflictionUav> traffic;
  const bool has = root.sequence("traffic", [&](const YAML::Node& node, const std::string& path,
                                                SourceMark where) {
    traffic.push_back(read_uav(root, node, path, where, g, ids));
  });
  if (!has) return;
  if (traffic.empty()) root.fail("traffic", "the list is empty: give at least one UAV, or leave the key out");
  for (const planner::DeconflictionUav& t : traffic) {
    if (t.start.t_s != c.problem.uavs.front().start.t_s) {
      root.fail("traffic", "every UAV must start at the t_s of the uavs");
    }
    c.problem.others.push_back(predict_direct_path(t, c.problem, c.params));
  }
}

}  // namespace

planner::PredictedPath predict_direct_path(const planner::DeconflictionUav& uav,
                                           const planner::DeconflictionProblem& problem,
                                           const planner::DeconflictionParams& params) {
  planner::FlightPlan plan;
  plan.waypoints = {planner::Waypoint{}, planner::Waypoint{}};
  plan.waypoints[0].kind = planner::WaypointKind::start;
  plan.waypoints[1].kind = planner::WaypointKind::poi;
  plan.waypoints[1].position_m = Vec3(uav.goal_m.x(), uav.goal_m.y(), 0.0);
  const planner::UavReport report{uav.id, uav.start.t_s, uav.start.position_m, uav.start.heading_rad, true};
  return planner::predict_path(report, plan, problem.glider, planner::GuidanceParams{}, kDirectHorizon_s,
                               params.check_step_s, 1, std::nullopt, problem.wind_mps);
}

ConflictCase parse_conflict_case(const std::string& file, const std::string& text) {
  ConflictCase c;
  c.file = file;
  yaml::Document doc = yaml::parse(file, text);
  if (!doc.root.IsDefined() || doc.root.IsNull()) {
    throw ScenarioError(file, SourceMark{}, "(document)", "the case is empty: expected uavs");
  }
  Map root(doc, doc.root, "", SourceMark{});
  const GliderParams glider = read_glider(root.map("glider"), c.problem);
  read_separation(root.map("separation"), c.problem);
  std::set<std::int64_t> ids;
  read_uavs(root, glider, c.problem, ids);
  read_thermals(root, c.problem);
  read_planner(root.map("planner"), c);
  read_area(root, c.problem);
  read_wind(root, c.problem);
  read_traffic(root, glider, c, ids);
  root.read("class", c.case_class);
  if (c.case_class.empty()) root.fail("class", "is empty: name the case's class, or leave the key out");
  root.finish();
  return c;
}

ConflictCase load_conflict_case(const std::string& path) {
  std::string text;
  yaml::load(path, &text);
  return parse_conflict_case(path, text);
}

}  // namespace soarsim::sim
