#pragma once
// A line of action through points fixed on bodies (origin, via points, insertion). Ligament bundles
// use it now; Hill muscles reuse it. A tension T pulls every pair of consecutive points together,
// so the path does no net work beyond T * d(length)/dt.
#include <vector>

#include "core/RigidSystem.h"

namespace legsim {

struct PathPoint {
  int body = kGround;       // body index (kGround for the world)
  Vec3 p_B = Vec3::Zero();  // point in the body frame, m
};

class FibrePath {
 public:
  FibrePath() = default;
  explicit FibrePath(std::vector<PathPoint> points);
  const std::vector<PathPoint>& points() const { return points_; }

  double length(const RigidSystem& sys) const;  // m
  // Length (m) and lengthening velocity (m/s) together, sharing the point kinematics.
  void lengthAndSpeed(const RigidSystem& sys, double& length, double& speed) const;
  // Applies a tension T (N, >= 0 pulls the points together) along every path segment.
  void applyTension(RigidSystem& sys, double tension) const;

 private:
  std::vector<PathPoint> points_;
};

}  // namespace legsim
