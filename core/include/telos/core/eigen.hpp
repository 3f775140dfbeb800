#pragma once
/// @file Eigen aliases used across telos. Units are SI (m, rad, s) unless a name says otherwise.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace telos {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
/// A twist `[v; w]`: linear velocity (m/s) then angular velocity (rad/s), in the base frame.
using Twist = Eigen::Matrix<double, 6, 1>;
/// Six joint values (angles in rad, or velocities in rad/s).
using Joints = Eigen::Matrix<double, 6, 1>;
/// A vector of at most six entries that never touches the heap.
using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;

}  // namespace telos
