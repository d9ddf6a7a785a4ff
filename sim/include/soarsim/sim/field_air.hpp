#pragma once
/// @file
/// The glider model's view of the true thermal field and wind: the engine's AirSource.

#include "soarsim/sim/glider.hpp"
#include "soarsim/thermals/truth/field.hpp"
#include "soarsim/thermals/truth/wind.hpp"

namespace soarsim::sim {

class FieldAir final : public AirSource {
 public:
  FieldAir(const thermals::truth::ThermalField& field, const thermals::truth::WindField& wind)
      : field_(field), wind_(wind), calm_(wind.params().calm()) {}

  LocalAir at(double x_m, double y_m, double z_m, double t_s) const override {
    const thermals::truth::AirSample s = field_.sample(x_m, y_m, z_m, t_s);
    if (calm_) return {s.w_mps, s.updraft_mps};
    const Vec2 w = wind_.at(x_m, y_m, z_m, t_s);
    return {s.w_mps, s.updraft_mps, w.x(), w.y()};
  }

 private:
  const thermals::truth::ThermalField& field_;
  const thermals::truth::WindField& wind_;
  bool calm_;
};

}  // namespace soarsim::sim
