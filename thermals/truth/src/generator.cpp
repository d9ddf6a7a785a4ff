#include "soarsim/thermals/truth/generator.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "soarsim/common/angles.hpp"

namespace soarsim::thermals::truth {
namespace {

constexpr int kAttemptsPerThermal = 2000;

}  // namespace

double max_thermals_at_separation(double width_m, double height_m, double separation_m) {
  if (separation_m <= 0.0) return std::numeric_limits<double>::infinity();
  // Discs of radius s/2 around the centres lie in the rectangle grown by s/2 on
  // every side; no packing of equal discs is denser than the hexagonal one.
  const double s = separation_m;
  const double area = (width_m + s) * (height_m + s);
  const double disc = kPi * 0.25 * s * s;
  return area * (kPi / std::sqrt(12.0)) / disc;
}

std::optional<Vec2> place_thermal(const FieldArea& area, double min_separation_m,
                                  std::span<const Thermal> others, double t_s, RandomStream& rng,
                                  int attempts) {
  const double sep2 = min_separation_m * min_separation_m;
  for (int a = 0; a < attempts; ++a) {
    const Vec2 p(rng.uniform(area.margin_m, area.width_m - area.margin_m),
                 rng.uniform(area.margin_m, area.height_m - area.margin_m));
    bool clear = true;
    for (const Thermal& other : others) {
      clear = clear && (other.centre_at(t_s) - p).squaredNorm() >= sep2;
    }
    if (clear) return p;
  }
  return std::nullopt;
}

Thermal draw_thermal(const ThermalDraw& draw, RandomStream& rng, ThermalId id, Vec2 centre_m,
                     double t_s, double birth_s) {
  Thermal t;
  t.id = id;
  t.radius_m = rng.uniform(draw.radius_m.min, draw.radius_m.max);
  t.peak_mps = rng.uniform(draw.peak_mps.min, draw.peak_mps.max);
  t.max_altitude_m = rng.uniform(draw.max_altitude_m.min, draw.max_altitude_m.max);
  t.lifetime_s = draw.lifetime_s;
  const double heading = draw.drift_heading_rad ? *draw.drift_heading_rad : rng.uniform(-kPi, kPi);
  t.drift_mps = draw.drift_speed_mps * Vec2(std::cos(heading), std::sin(heading));
  t.birth_s = birth_s;
  t.centre_at_birth_m = centre_m - t.drift_mps * (t_s - birth_s);
  return t;
}

std::vector<Thermal> generate_thermals(const FieldParams& params, const GeneratorParams& generator,
                                       std::span<const Thermal> existing, RandomStream& rng,
                                       IdSource<ThermalId>& ids) {
  const FieldArea& a = params.area;
  const double width = a.width_m - 2.0 * a.margin_m;
  const double height = a.height_m - 2.0 * a.margin_m;
  const double wanted = generator.count + static_cast<double>(existing.size());
  const double bound = max_thermals_at_separation(width, height, params.min_separation_m);
  if (wanted > bound) {
    throw GenerationError(std::to_string(generator.count + existing.size()) +
                          " thermals cannot be " + std::to_string(params.min_separation_m) +
                          " m apart in the area: at most " + std::to_string(int(bound)) + " fit");
  }
  std::vector<Thermal> all;  // the thermals alive at t = 0 the new ones must keep clear of
  for (const Thermal& t : existing) {
    if (t.alive_at(0.0)) all.push_back(t);
  }
  std::vector<Thermal> made;
  for (int i = 0; i < generator.count; ++i) {
    const std::optional<Vec2> p =
        place_thermal(a, params.min_separation_m, all, 0.0, rng, kAttemptsPerThermal);
    if (!p) {
      throw GenerationError("could not place thermal " + std::to_string(i + 1) + " of " +
                            std::to_string(generator.count) + " at least " +
                            std::to_string(params.min_separation_m) + " m from the others after " +
                            std::to_string(kAttemptsPerThermal) +
                            " attempts (random placement fills about half of the densest packing)");
    }
    const double age = rng.uniform(generator.initial_age_s.min, generator.initial_age_s.max);
    Thermal t = draw_thermal(params.draw, rng, ids.next(), *p, 0.0, age > 0.0 ? -age : 0.0);
    all.push_back(t);
    made.push_back(t);
  }
  return made;
}

}  // namespace soarsim::thermals::truth
