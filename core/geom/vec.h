// File: vec.h
// Points and vectors of the core. Eigen's fixed-size vectors: arithmetic,
// norms and products come from a well-kept library, not from here.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace bicameral {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

}  // namespace bicameral
