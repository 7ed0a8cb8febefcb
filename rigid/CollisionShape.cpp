#include "rigid/CollisionShape.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <limits>

namespace legsim {

CollisionShape makeSphere(std::string name, int body, const Vec3& c, double r) {
  CollisionShape s{std::move(name),  body, CollisionShape::Kind::Sphere,     c,
                   Mat3::Identity(), r,    std::make_shared<fcl::Sphered>(r)};
  return s;
}

CollisionShape makeCapsule(std::string name, int body, const Vec3& a, const Vec3& b, double r) {
  Vec3 axis = b - a;
  double len = axis.norm();
  Mat3 R = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis / len).toRotationMatrix();
  CollisionShape s{std::move(name),
                   body,
                   CollisionShape::Kind::Capsule,
                   0.5 * (a + b),
                   R,
                   0.5 * len + r,
                   std::make_shared<fcl::Capsuled>(r, len)};
  return s;
}

CollisionShape makeBox(std::string name, int body, const Vec3& c, const Mat3& R, const Vec3& size) {
  CollisionShape s{std::move(name),
                   body,
                   CollisionShape::Kind::Box,
                   c,
                   R,
                   0.5 * size.norm(),
                   std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z())};
  return s;
}

CollisionShape makeCylinder(std::string name, int body, const Vec3& c, const Mat3& R, double r,
                            double len) {
  CollisionShape s{std::move(name),
                   body,
                   CollisionShape::Kind::Cylinder,
                   c,
                   R,
                   std::hypot(r, 0.5 * len),
                   std::make_shared<fcl::Cylinderd>(r, len)};
  return s;
}

CollisionShape makeHalfSpace(std::string name, int body, const Vec3& n, double offset) {
  CollisionShape s{std::move(name),
                   body,
                   CollisionShape::Kind::HalfSpace,
                   Vec3::Zero(),
                   Mat3::Identity(),
                   std::numeric_limits<double>::infinity(),
                   std::make_shared<fcl::Halfspaced>(n.normalized(), offset)};
  return s;
}

int collideShapes(const RigidSystem& sys, const CollisionShape& a, const CollisionShape& b,
                  ContactPoint* out, int maxContacts) {
  Vec3 ca = sys.pointWorld(a.body, a.p_BS), cb = sys.pointWorld(b.body, b.p_BS);
  if ((ca - cb).norm() > a.boundingRadius + b.boundingRadius) return 0;  // cheap broad phase
  Mat3 Ra = sys.R_WB(a.body) * a.R_BS, Rb = sys.R_WB(b.body) * b.R_BS;
  fcl::CollisionObjectd oa(a.geometry, Ra, ca), ob(b.geometry, Rb, cb);
  fcl::CollisionRequestd request(static_cast<size_t>(maxContacts), true);
  request.gjk_solver_type = fcl::GST_LIBCCD;  // GST_INDEP gives wrong depths (build-notes.md)
  fcl::CollisionResultd result;
  fcl::collide(&oa, &ob, request, result);
  int n = static_cast<int>(result.numContacts());
  for (int i = 0; i < n; ++i) {
    const auto& c = result.getContact(static_cast<size_t>(i));
    out[i] = {c.pos, c.normal.normalized(), c.penetration_depth};
  }
  return n;
}

}  // namespace legsim
