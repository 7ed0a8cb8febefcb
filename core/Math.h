#pragma once
// Vector types used across legsim. Frames follow docs/notation.md: p_WQ is the position of point Q
// in the world frame W, R_WB the rotation taking body-frame B coordinates to W.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace legsim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;  // one degree in radians

// Rotation from intrinsic Cardan angles applied about z, then x, then y (the OpenSim hip/knee
// order: flexion about z, adduction about x, rotation about y), angles in radians.
inline Mat3 rotationZXY(const Vec3& zxy) {
  return (Eigen::AngleAxisd(zxy[0], Vec3::UnitZ()) * Eigen::AngleAxisd(zxy[1], Vec3::UnitX()) *
          Eigen::AngleAxisd(zxy[2], Vec3::UnitY()))
      .toRotationMatrix();
}

}  // namespace legsim
