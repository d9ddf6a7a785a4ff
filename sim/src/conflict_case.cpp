#include "soarsim/sim/conflict_case.hpp"

#include <cmath>
#include <set>

#include "soarsim/common/angles.hpp"
#include "soarsim/sim/glider.hpp"
#include "yaml_reader.hpp"

namespace soarsim::sim {
namespace {

using yaml::Bounds;
using yaml::Map;

}  // namespace

ConflictCase parse_conflict_case(const std::string& file, const std::string& text) {
  ConflictCase c;
  c.file = file;
  yaml::Document doc = yaml::parse(file, text);
  if (!doc.root.IsDefined() || doc.root.IsNull()) {
    throw ScenarioError(file, SourceMark{}, "(document)", "the case is empty: expected uavs");
  }
  Map root(doc, doc.root, "", SourceMark{});
  planner::DeconflictionProblem& p = c.problem;

  // glider: Table I defaults, max bank 30 degrees.
  GliderParams g;
  Map glider = root.map("glider");
  glider.read("airspeed_mps", g.airspeed_mps, Bounds::open_closed(0.0, 100.0));
  glider.read("descent_angle_rad", g.descent_angle_rad, Bounds::open_closed(0.0, 0.5));
  glider.read("min_altitude_m", g.min_altitude_m, Bounds::closed(0.0, 20000.0));
  glider.read("max_bank_rad", g.max_bank_rad, Bounds::open_closed(0.0, deg_to_rad(80.0)));
  glider.finish();
  p.glider.airspeed_mps = g.airspeed_mps;
  p.glider.sink_rate_mps = g.sink_rate_mps();
  p.glider.min_altitude_m = g.min_altitude_m;
  p.max_turn_rate_radps = g.max_turn_rate_radps();

  Map separation = root.map("separation");
  separation.read("horizontal_m", p.separation.horizontal_m, Bounds::closed(0.0, 1e5));
  separation.read("vertical_m", p.separation.vertical_m, Bounds::closed(0.0, 1e5));
  separation.read("goal_radius_m", p.goal_radius_m, Bounds::open_closed(0.0, 1e4));
  separation.finish();

  std::set<std::int64_t> ids;
  const bool has_uavs = root.sequence("uavs", [&](const YAML::Node& node, const std::string& path,
                                                  SourceMark where) {
    Map u(doc, node, path, where);
    planner::DeconflictionUav d;
    int id = 0;
    u.require("id", id, Bounds::closed(0, 1000000));
    if (!ids.insert(id).second) u.fail("id", "is used by another UAV");
    d.id = UavId{id};
    u.require("x_m", d.start.position_m.x());
    u.require("y_m", d.start.position_m.y());
    u.require("z_m", d.start.position_m.z(), Bounds::open_closed(g.min_altitude_m, 20000.0));
    u.require("heading_rad", d.start.heading_rad);
    d.start.heading_rad = wrap_pi(d.start.heading_rad);
    u.require("goal_x_m", d.goal_m.x());
    u.require("goal_y_m", d.goal_m.y());
    u.read("t_s", d.start.t_s, Bounds::closed(0.0, 1e7));
    u.finish();
    p.uavs.push_back(d);
  });
  if (!has_uavs) root.fail_here("missing required value uavs");
  if (p.uavs.empty()) root.fail("uavs", "the list is empty: give at least one UAV");
  for (const auto& u : p.uavs) {
    if (u.start.t_s != p.uavs.front().start.t_s) root.fail("uavs", "every UAV must start at the same t_s");
  }

  root.sequence("thermals", [&](const YAML::Node& node, const std::string& path, SourceMark where) {
    Map t(doc, node, path, where);
    planner::BelievedThermal b;
    b.id = ThermalId{static_cast<std::int64_t>(p.thermals.size())};
    b.identified = true;
    b.expires_s = 1e9;
    t.require("x_m", b.reference_centre_m.x());
    t.require("y_m", b.reference_centre_m.y());
    t.require("peak_mps", b.strength_mps, Bounds::closed(0.0, 50.0));
    t.require("radius_m", b.radius_m, Bounds::open_closed(0.0, 1e4));
    t.read("drift_x_mps", b.drift_mps.x(), Bounds::closed(-50.0, 50.0));
    t.read("drift_y_mps", b.drift_mps.y(), Bounds::closed(-50.0, 50.0));
    b.reference_time_s = p.uavs.front().start.t_s;
    t.finish();
    p.thermals.push_back(b);
  });

  Map planner = root.map("planner");
  planner::DeconflictionParams& d = c.params;
  planner.read_enum("strategy", d.strategy,
                    {{"sequential", planner::DeconflictionStrategy::sequential},
                     {"joint", planner::DeconflictionStrategy::joint}});
  planner.read("seed", c.seed);
  planner.read("max_iterations", d.max_iterations, Bounds::closed(1, 10000000));
  planner.read("restart_iterations", d.restart_iterations, Bounds::closed(1, 10000000));
  planner.read("improve_iterations", d.improve_iterations, Bounds::closed(0, 10000000));
  planner.read("check_step_s", d.check_step_s, Bounds::open_closed(0.0, 5.0));
  planner.read("margin_m", d.margin_m, Bounds::closed(0.0, 1000.0));
  planner.read("goal_bias", d.goal_bias, Bounds::closed(0.0, 1.0));
  planner.read("thermal_bias", d.thermal_bias, Bounds::closed(0.0, 1.0));
  planner.read("node_rejection", d.node_rejection);
  planner.finish();
  if (d.goal_bias + d.thermal_bias > 1.0) planner.fail("thermal_bias", "goal_bias + thermal_bias must be <= 1");
  root.finish();
  return c;
}

ConflictCase load_conflict_case(const std::string& path) {
  std::string text;
  yaml::load(path, &text);
  return parse_conflict_case(path, text);
}

}  // namespace soarsim::sim
