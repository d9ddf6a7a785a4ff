#pragma once
/// @file
/// The glider model's view of the true thermal field: the engine's AirSource.

#include "soarsim/sim/glider.hpp"
#include "soarsim/thermals/truth/field.hpp"

namespace soarsim::sim {

class FieldAir final : public AirSource {
 public:
  explicit FieldAir(const thermals::truth::ThermalField& field) : field_(field) {}

  VerticalAir at(double x_m, double y_m, double z_m, double t_s) const override {
    const thermals::truth::AirSample s = field_.sample(x_m, y_m, z_m, t_s);
    return {s.w_mps, s.updraft_mps};
  }

 private:
  const thermals::truth::ThermalField& field_;
};

}  // namespace soarsim::sim
