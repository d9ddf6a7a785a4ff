#pragma once
/// @file
/// Vector types (Eigen) in the world frame: x east, y north, z up, metres.

#include <Eigen/Core>

namespace soarsim {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// Horizontal projection of a 3-D point.
inline Vec2 horizontal(const Vec3& p) { return p.head<2>(); }

}  // namespace soarsim
