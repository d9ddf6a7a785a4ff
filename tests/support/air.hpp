#pragma once
/// @file
/// Analytic air for the glider model's tests.

#include "soarsim/common/geometry.hpp"
#include "soarsim/sim/glider.hpp"

namespace soarsim::test {

/// A steady horizontal wind and still air otherwise.
class SteadyWindAir final : public sim::AirSource {
 public:
  explicit SteadyWindAir(Vec2 wind_mps) : wind_(wind_mps) {}
  sim::LocalAir at(double, double, double, double) const override {
    return {0.0, 0.0, wind_.x(), wind_.y()};
  }

 private:
  Vec2 wind_;
};

}  // namespace soarsim::test
