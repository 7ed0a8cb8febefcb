#include "core/FibrePath.h"

#include "core/Error.h"

namespace legsim {

FibrePath::FibrePath(std::vector<PathPoint> points) : points_(std::move(points)) {
  LEGSIM_ASSERT(points_.size() >= 2, "a fibre path needs at least two points");
}

double FibrePath::length(const RigidSystem& sys) const {
  double l = 0.0;
  Vec3 prev = sys.pointWorld(points_[0].body, points_[0].p_B);
  for (size_t i = 1; i < points_.size(); ++i) {
    Vec3 p = sys.pointWorld(points_[i].body, points_[i].p_B);
    l += (p - prev).norm();
    prev = p;
  }
  return l;
}

void FibrePath::lengthAndSpeed(const RigidSystem& sys, double& length, double& speed) const {
  length = 0.0;
  speed = 0.0;
  Vec3 prevP = sys.pointWorld(points_[0].body, points_[0].p_B);
  Vec3 prevV = sys.pointVelocity(points_[0].body, points_[0].p_B);
  for (size_t i = 1; i < points_.size(); ++i) {
    Vec3 p = sys.pointWorld(points_[i].body, points_[i].p_B);
    Vec3 v = sys.pointVelocity(points_[i].body, points_[i].p_B);
    Vec3 d = p - prevP;
    double l = d.norm();
    length += l;
    if (l > 0.0) speed += d.dot(v - prevV) / l;
    prevP = p;
    prevV = v;
  }
}

void FibrePath::applyTension(RigidSystem& sys, double tension) const {
  if (tension == 0.0) return;
  for (size_t i = 1; i < points_.size(); ++i) {
    Vec3 a = sys.pointWorld(points_[i - 1].body, points_[i - 1].p_B);
    Vec3 b = sys.pointWorld(points_[i].body, points_[i].p_B);
    Vec3 d = b - a;
    double l = d.norm();
    if (l <= 0.0) continue;
    Vec3 f = tension * d / l;  // on the first point, toward the second
    sys.addForceAtPoint(points_[i - 1].body, f, a);
    sys.addForceAtPoint(points_[i].body, -f, b);
  }
}

}  // namespace legsim
