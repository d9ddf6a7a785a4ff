#pragma once
/// @file
/// Vector types (Eigen) in the world frame: x east, y north, z up, metres.

#include <Eigen/Core>
#include <limits>

namespace soarsim {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// No bound: the corners of an empty box, a cost not reached yet.
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Horizontal projection of a 3-D point.
inline Vec2 horizontal(const Vec3& p) { return p.head<2>(); }

}  // namespace soarsim
