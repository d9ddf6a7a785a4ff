#pragma once
/// @file
/// The paper's wind-map generator (§IV-A): from the number of thermals at the
/// start, their lifetime, drift, radius, strength and maximum altitude ranges, the
/// area and the separation between thermals, and a seed, the thermals of a field.

#include <optional>
#include <span>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "soarsim/common/ids.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/thermals/truth/field.hpp"

namespace soarsim::thermals::truth {

/// The thermals asked for do not fit in the area at the requested separation.
class GenerationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GeneratorParams {
  int count = 12;                  ///< thermals at the start (the paper's 12)
  Range initial_age_s{0.0, 0.0};   ///< their ages at t = 0

  static constexpr auto params() {
    using P = GeneratorParams;
    return std::tuple{
        param("count", &P::count, "", ParamRange::closed(0, 10000),
              "thermals generated at the start (paper §VI-A)"),
        param("initial_age_s", &P::initial_age_s, "s", ParamRange::closed(0.0, 1e7),
              "age at t = 0 of the generated thermals (below `lifetime_s`)"),
    };
  }
};

/// The most discs of diameter separation_m that fit, centres in a width x height
/// rectangle (the hexagonal packing bound): no request above it can succeed.
double max_thermals_at_separation(double width_m, double height_m, double separation_m);

/// A uniform point at least min_separation_m from every centre in `others` at
/// t_s, or none after `attempts` tries.
std::optional<Vec2> place_thermal(const FieldArea& area, double min_separation_m,
                                  std::span<const Thermal> others, double t_s, RandomStream& rng,
                                  int attempts);

/// A thermal with parameters drawn from `draw`, at `centre_m` at time t_s, born at birth_s.
Thermal draw_thermal(const ThermalDraw& draw, RandomStream& rng, ThermalId id, Vec2 centre_m,
                     double t_s, double birth_s);

/// count thermals present at t = 0, each at least params.min_separation_m from the
/// others and from `existing` (explicit thermals), ids from `ids`.
/// @throws GenerationError when they cannot be placed (the packing bound, or a
///         bounded number of attempts: never an endless loop).
std::vector<Thermal> generate_thermals(const FieldParams& params, const GeneratorParams& generator,
                                       std::span<const Thermal> existing, RandomStream& rng,
                                       IdSource<ThermalId>& ids);

}  // namespace soarsim::thermals::truth
