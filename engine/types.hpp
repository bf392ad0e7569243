#pragma once
// Basic vector types shared by the engine.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace granudamp {

using Vec3 = Eigen::Vector3d;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;  // one column per particle

}  // namespace granudamp
