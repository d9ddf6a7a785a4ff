#include "soarsim/sim/experiments/conflict_cases.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/planner/conflict.hpp"
#include "soarsim/sim/glider.hpp"
#include "soarsim/sim/run_output.hpp"
#include "soarsim/thermals/truth/thermal.hpp"

namespace soarsim::sim::experiments {
namespace {

namespace fs = std::filesystem;

/// One UAV of a generated case: where it starts, how, and its goal.
struct CaseUav {
  Vec2 start_m;
  double heading_rad = 0.0;
  double z_m = 0.0;
  Vec2 goal_m;
};

/// A case's draws: its UAVs, the believed thermals' centres, the traffic
/// committed to its paths and the mission area.
struct CaseGeometry {
  std::vector<CaseUav> uavs;
  std::vector<Vec2> thermals_m;
  std::vector<CaseUav> traffic;
  std::optional<planner::PlanarBounds> area;
};

/// Traffic ids start here, clear of the uavs' 0..7.
constexpr int kFirstTrafficId = 100;

/// The draws every kind starts with: the first UAV's heading and the altitude.
struct CommonDraws {
  const ConflictCaseDesign& design;
  double heading_rad = 0.0;
  double z_m = 0.0;
};

Vec2 unit(double heading_rad) { return Vec2(std::cos(heading_rad), std::sin(heading_rad)); }

/// A UAV flying through `through` on heading, `before` metres before it and
/// `after` past it.
CaseUav leg(Vec2 through, double heading_rad, double z_m, double before_m, double after_m) {
  const Vec2 u = unit(heading_rad);
  return {through - before_m * u, heading_rad, z_m, through + after_m * u};
}

CaseUav leg(const CommonDraws& d, double heading_rad, double z_m) {
  return leg(d.design.conflict_point_m, heading_rad, z_m, d.design.leg_m, d.design.leg_m);
}

// The classic kinds, each drawing in the order the checked-in cases were made with.

CaseGeometry head_on(const CommonDraws& d, RandomStream& rng) {
  const double offset_m = rng.uniform(-15.0, 15.0);
  const double z2 = d.z_m + rng.uniform(-5.0, 5.0);
  const Vec2 n(-std::sin(d.heading_rad), std::cos(d.heading_rad));
  const CaseUav opposite = leg(d.design.conflict_point_m + offset_m * n, d.heading_rad + kPi, z2,
                               d.design.leg_m, d.design.leg_m);
  return {{leg(d, d.heading_rad, d.z_m), opposite}, {}, {}, {}};
}

/// A crossing angle of 15 to 165 degrees, in steps of 15.
double crossing_angle_rad(RandomStream& rng) {
  return deg_to_rad(15.0 * (1 + static_cast<int>(rng.uniform_index(11))));
}

CaseGeometry crossing(const CommonDraws& d, RandomStream& rng) {
  const double angle = crossing_angle_rad(rng);
  const double z2 = d.z_m + rng.uniform(-10.0, 10.0);
  return {{leg(d, d.heading_rad, d.z_m), leg(d, d.heading_rad + angle, z2)}, {}, {}, {}};
}

CaseGeometry near_miss(const CommonDraws& d, RandomStream& rng) {
  const double angle = rng.uniform(0.3, 2.8);
  const double delay_m = rng.uniform(20.0, 45.0);  // passes the crossing this much later
  const CaseUav late = leg(d.design.conflict_point_m, d.heading_rad + angle, d.z_m,
                           d.design.leg_m + delay_m, d.design.leg_m - delay_m);
  return {{leg(d, d.heading_rad, d.z_m), late}, {}, {}, {}};
}

CaseGeometry altitude_offset(const CommonDraws& d, RandomStream& rng) {
  const double angle = rng.uniform(1.0, 2.6);
  const double z2 = d.z_m + rng.uniform(8.0, 22.0);
  return {{leg(d, d.heading_rad, d.z_m), leg(d, d.heading_rad + angle, z2)}, {}, {}, {}};
}

/// n UAVs on a circle of 800 to 1000 m around the conflict point, each flying
/// through it to the opposite side, 10 m above or below the case's altitude.
CaseGeometry ring(const CommonDraws& d, RandomStream& rng, int n) {
  const double radius_m = rng.uniform(800.0, 1000.0);
  const Vec2 c = d.design.conflict_point_m;
  CaseGeometry g;
  for (int k = 0; k < n; ++k) {
    const double a = d.heading_rad + kTwoPi * k / n;
    const double z = d.z_m + rng.uniform(-10.0, 10.0);
    g.uavs.push_back({c + radius_m * unit(a), a + kPi, z, c - radius_m * unit(a)});
  }
  return g;
}

CaseGeometry converging(const CommonDraws& d, RandomStream& rng) {
  return ring(d, rng, 3 + static_cast<int>(rng.uniform_index(3)));  // 3 to 5
}

CaseGeometry near_thermal(const CommonDraws& d, RandomStream& rng) {
  const double angle = rng.uniform(1.0, 2.6);
  CaseGeometry g{{leg(d, d.heading_rad, d.z_m), leg(d, d.heading_rad + angle, d.z_m)}, {}, {}, {}};
  const double side = rng.uniform(-kPi, kPi);
  const double distance_m = rng.uniform(100.0, 250.0);
  g.thermals_m.push_back(d.design.conflict_point_m + distance_m * unit(side));
  return g;
}

// The harder kinds.

CaseGeometry converging_many(const CommonDraws& d, RandomStream& rng) {
  return ring(d, rng, 5 + static_cast<int>(rng.uniform_index(4)));  // 5 to 8
}

/// A ring of 3 to 5 whose goals are 50 to 100 m past a thermal at the centre,
/// each within 0.15 rad of straight on, so the goals stay apart.
CaseGeometry shared_thermal(const CommonDraws& d, RandomStream& rng) {
  CaseGeometry g = ring(d, rng, 3 + static_cast<int>(rng.uniform_index(3)));
  const Vec2 c = d.design.conflict_point_m;
  for (CaseUav& u : g.uavs) {
    const double bearing = u.heading_rad + rng.uniform(-0.15, 0.15);
    u.goal_m = c + rng.uniform(50.0, 100.0) * unit(bearing);
  }
  g.thermals_m.push_back(c);
  return g;
}

/// Meets the other 10 to 40 m above the minimum altitude after a 400 m leg at
/// the glide slope; the goal is as far past as half that margin glides.
CaseUav low_leg(Vec2 through, double heading_rad, double margin_m) {
  const GliderParams glider;
  const double slope = glider.sink_rate_mps() / glider.airspeed_mps;
  const double before_m = 400.0;
  const double z_m = glider.min_altitude_m + margin_m + before_m * slope;
  return leg(through, heading_rad, z_m, before_m, 0.5 * margin_m / slope);
}

CaseGeometry low_altitude(const CommonDraws& d, RandomStream& rng) {
  const bool head_on_kind = rng.uniform_index(2) == 0;
  const double margin1_m = rng.uniform(10.0, 40.0);
  const double margin2_m = std::clamp(margin1_m + rng.uniform(-5.0, 5.0), 10.0, 40.0);
  const Vec2 c = d.design.conflict_point_m;
  const Vec2 n(-std::sin(d.heading_rad), std::cos(d.heading_rad));
  const Vec2 through2 = head_on_kind ? c + rng.uniform(-15.0, 15.0) * n : c;
  const double heading2 = d.heading_rad + (head_on_kind ? kPi : crossing_angle_rad(rng));
  return {{low_leg(c, d.heading_rad, margin1_m), low_leg(through2, heading2, margin2_m)}, {}, {}, {}};
}

/// The area: 1500 m around the point, but for the drawn side, `inside_m` away.
planner::PlanarBounds area_with_edge(Vec2 c, int side, double inside_m) {
  planner::PlanarBounds b{c - Vec2(1500.0, 1500.0), c + Vec2(1500.0, 1500.0)};
  if (side == 0) b.max_m.x() = c.x() + inside_m;
  if (side == 1) b.max_m.y() = c.y() + inside_m;
  if (side == 2) b.min_m.x() = c.x() - inside_m;
  if (side == 3) b.min_m.y() = c.y() - inside_m;
  return b;
}

/// One UAV along the edge, the other crossing it towards the edge; its goal is
/// past the crossing but 20 m inside the area.
CaseGeometry area_edge(const CommonDraws& d, RandomStream& rng) {
  const int side = static_cast<int>(rng.uniform_index(4));  // +x, +y, -x, -y
  const double inside_m = rng.uniform(50.0, 150.0);
  const Vec2 normal = unit(kPi / 2.0 * side);
  const double along = kPi / 2.0 * side + (rng.uniform_index(2) == 0 ? kPi / 2.0 : -kPi / 2.0);
  const double angle = rng.uniform(deg_to_rad(20.0), deg_to_rad(160.0));
  const double z2 = d.z_m + rng.uniform(-10.0, 10.0);
  const Vec2 c = d.design.conflict_point_m;
  const Vec2 towards = std::cos(angle) * unit(along) + std::sin(angle) * normal;
  const double heading2 = std::atan2(towards.y(), towards.x());
  const double after_m = std::min(d.design.leg_m, (inside_m - 20.0) / std::sin(angle));
  CaseGeometry g{{leg(c, along, d.z_m, d.design.leg_m, d.design.leg_m),
                  leg(c, heading2, z2, d.design.leg_m, after_m)}, {}, {}, {}};
  g.area = area_with_edge(c, side, inside_m);
  return g;
}

/// A heading that crosses every UAV's track at 30 to 150 degrees: traffic flying
/// alongside a UAV, or straight at it, would make a case no planner should be
/// measured on.
double crossing_heading_rad(const CaseGeometry& g, RandomStream& rng) {
  const auto crosses = [&](double heading_rad) {
    return std::all_of(g.uavs.begin(), g.uavs.end(), [&](const CaseUav& u) {
      const double a = std::abs(wrap_pi(heading_rad - u.heading_rad));
      return a >= deg_to_rad(30.0) && a <= deg_to_rad(150.0);
    });
  };
  double heading_rad = rng.uniform(-kPi, kPi);
  while (!crosses(heading_rad)) heading_rad = rng.uniform(-kPi, kPi);
  return heading_rad;
}

/// A crossing, and 1 to 3 UAVs flying through 100 m of it, across both tracks,
/// reaching it up to 150 m before or after the others, 10 m above or below.
CaseGeometry committed_traffic(const CommonDraws& d, RandomStream& rng) {
  CaseGeometry g = crossing(d, rng);
  const int n = 1 + static_cast<int>(rng.uniform_index(3));
  for (int k = 0; k < n; ++k) {
    const Vec2 through = d.design.conflict_point_m + Vec2(rng.uniform(-100.0, 100.0), rng.uniform(-100.0, 100.0));
    const double heading = crossing_heading_rad(g, rng);
    const double before_m = d.design.leg_m + rng.uniform(-150.0, 150.0);
    g.traffic.push_back(leg(through, heading, d.z_m + rng.uniform(-10.0, 10.0), before_m, d.design.leg_m));
  }
  return g;
}

CaseGeometry draw_kind(ConflictKind kind, const CommonDraws& d, RandomStream& rng) {
  switch (kind) {
    case ConflictKind::head_on: return head_on(d, rng);
    case ConflictKind::crossing: return crossing(d, rng);
    case ConflictKind::near_miss: return near_miss(d, rng);
    case ConflictKind::altitude_offset: return altitude_offset(d, rng);
    case ConflictKind::converging: return converging(d, rng);
    case ConflictKind::near_thermal: return near_thermal(d, rng);
    case ConflictKind::converging_many: return converging_many(d, rng);
    case ConflictKind::shared_thermal: return shared_thermal(d, rng);
    case ConflictKind::low_altitude: return low_altitude(d, rng);
    case ConflictKind::area_edge: return area_edge(d, rng);
    case ConflictKind::committed_traffic: return committed_traffic(d, rng);
  }
  return {};
}

CaseGeometry draw_case(ConflictKind kind, const ConflictCaseDesign& design, RandomStream& rng) {
  CommonDraws d{design};
  d.heading_rad = rng.uniform(-kPi, kPi);
  d.z_m = rng.uniform(design.min_altitude_m, design.max_altitude_m);
  return draw_kind(kind, d, rng);
}

void write_uavs(std::ostream& y, const char* key, const std::vector<CaseUav>& uavs, int first_id) {
  y << key << ":\n";
  for (std::size_t k = 0; k < uavs.size(); ++k) {
    const CaseUav& u = uavs[k];
    y << "  - {id: " << first_id + static_cast<int>(k) << ", x_m: " << u.start_m.x() << ", y_m: " << u.start_m.y()
      << ", z_m: " << u.z_m << ", heading_rad: " << u.heading_rad << ", goal_x_m: " << u.goal_m.x()
      << ", goal_y_m: " << u.goal_m.y() << "}\n";
  }
}

/// The case file: its class, UAVs, traffic, believed thermals of Table I
/// strength and radius, area, and a planner seed of its own.
std::string case_text(ConflictKind kind, int index, const CaseGeometry& g) {
  std::ostringstream y;
  y.precision(10);
  y << "# " << to_string(kind) << " (case " << index << ", made by soarsim make-rrt-cases)\n"
    << "class: " << to_string(kind) << "\n";
  write_uavs(y, "uavs", g.uavs, 0);
  if (!g.traffic.empty()) write_uavs(y, "traffic", g.traffic, kFirstTrafficId);
  if (!g.thermals_m.empty()) {
    const thermals::truth::Thermal table_i;
    y << "thermals:\n";
    for (const Vec2& t : g.thermals_m) {
      y << "  - {x_m: " << t.x() << ", y_m: " << t.y() << ", peak_mps: " << table_i.peak_mps
        << ", radius_m: " << table_i.radius_m << "}\n";
    }
  }
  if (g.area) {
    y << "area: {x_min_m: " << g.area->min_m.x() << ", y_min_m: " << g.area->min_m.y()
      << ", x_max_m: " << g.area->max_m.x() << ", y_max_m: " << g.area->max_m.y() << "}\n";
  }
  y << "planner: {seed: " << index + 1 << "}\n";
  return y.str();
}

std::string case_file_name(int index) {
  char name[64];
  std::snprintf(name, sizeof name, "case_%03d.yaml", index);
  return name;
}

bool is_traffic(const ConflictCase& c, UavId id) {
  return std::none_of(c.problem.uavs.begin(), c.problem.uavs.end(),
                      [&](const planner::DeconflictionUav& u) { return u.id == id; });
}

/// A real conflict; committed traffic must also meet one of the UAVs to matter.
bool conflicts_as_designed(ConflictKind kind, const ConflictCase& c) {
  const std::vector<planner::Conflict> conflicts = direct_conflicts(c);
  const bool with_traffic = std::any_of(conflicts.begin(), conflicts.end(), [&](const planner::Conflict& x) {
    return is_traffic(c, x.a) != is_traffic(c, x.b);
  });
  return !conflicts.empty() && (kind != ConflictKind::committed_traffic || with_traffic);
}

}  // namespace

std::string_view to_string(ConflictKind kind) {
  switch (kind) {
    case ConflictKind::head_on: return "head-on";
    case ConflictKind::crossing: return "crossing";
    case ConflictKind::near_miss: return "near-miss";
    case ConflictKind::altitude_offset: return "altitude-offset";
    case ConflictKind::converging: return "converging";
    case ConflictKind::near_thermal: return "near-thermal";
    case ConflictKind::converging_many: return "converging-many";
    case ConflictKind::shared_thermal: return "shared-thermal";
    case ConflictKind::low_altitude: return "low-altitude";
    case ConflictKind::area_edge: return "area-edge";
    case ConflictKind::committed_traffic: return "committed-traffic";
  }
  return "unknown";
}

ConflictKind conflict_kind(const ConflictCaseDesign& design, int index) {
  if (index < design.classic_count) return static_cast<ConflictKind>(index % kClassicConflictKinds);
  const int harder = kConflictKinds - kClassicConflictKinds;
  return static_cast<ConflictKind>(kClassicConflictKinds + (index - design.classic_count) % harder);
}

std::vector<planner::Conflict> direct_conflicts(const ConflictCase& conflict) {
  std::vector<planner::PredictedPath> direct;
  for (const planner::DeconflictionUav& u : conflict.problem.uavs) {
    direct.push_back(predict_direct_path(u, conflict.problem, conflict.params));
  }
  direct.insert(direct.end(), conflict.problem.others.begin(), conflict.problem.others.end());
  std::vector<planner::Conflict> found = planner::find_conflicts(direct, conflict.problem.separation);
  std::erase_if(found, [&](const planner::Conflict& x) { return is_traffic(conflict, x.a) && is_traffic(conflict, x.b); });
  return found;
}

bool direct_paths_conflict(const ConflictCase& conflict) { return !direct_conflicts(conflict).empty(); }

std::vector<GeneratedCase> generate_conflict_cases(const ConflictCaseDesign& design) {
  RandomStream rng(design.seed, "rrt.cases");
  std::vector<GeneratedCase> cases;
  while (static_cast<int>(cases.size()) < design.count) {
    const int index = static_cast<int>(cases.size());
    const ConflictKind kind = conflict_kind(design, index);
    std::string text = case_text(kind, index, draw_case(kind, design, rng));
    // Keep only real conflicts: otherwise this case is drawn again.
    if (!conflicts_as_designed(kind, parse_conflict_case("generated", text))) continue;
    cases.push_back({index, kind, case_file_name(index), std::move(text)});
  }
  return cases;
}

void write_conflict_cases(std::span<const GeneratedCase> cases, const std::string& folder) {
  fs::create_directories(folder);
  for (const GeneratedCase& c : cases) {
    write_text_atomically((fs::path(folder) / c.file_name).string(), c.text);
  }
}

}  // namespace soarsim::sim::experiments
