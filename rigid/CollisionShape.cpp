#include "rigid/CollisionShape.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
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

namespace {

// A sphere or capsule as a segment swept by a ball: the segment's ends in the world, the radius.
struct SweptBall {
  Vec3 p, q;
  double radius;
};

bool isSweptBall(const CollisionShape& s) {
  return s.kind == CollisionShape::Kind::Sphere || s.kind == CollisionShape::Kind::Capsule;
}

SweptBall sweptBall(const RigidSystem& sys, const CollisionShape& s, const Vec3& centre) {
  if (s.kind == CollisionShape::Kind::Sphere)
    return {centre, centre, static_cast<const fcl::Sphered&>(*s.geometry).radius};
  const auto& c = static_cast<const fcl::Capsuled&>(*s.geometry);
  Vec3 half = sys.R_WB(s.body) * s.R_BS * Vec3(0, 0, 0.5 * c.lz);
  return {centre - half, centre + half, c.radius};
}

// Closest points of segments [p1, q1] and [p2, q2] (Ericson 2005, Real-Time Collision Detection,
// section 5.1.9): parameters s, t in [0, 1].
void closestOnSegments(const SweptBall& A, const SweptBall& B, Vec3& c1, Vec3& c2) {
  constexpr double kEps = 1e-12;
  Vec3 d1 = A.q - A.p, d2 = B.q - B.p, r = A.p - B.p;
  double a = d1.dot(d1), e = d2.dot(d2), f = d2.dot(r), s = 0.0, t = 0.0;
  if (a <= kEps && e <= kEps) {
    // both points
  } else if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kEps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  c1 = A.p + d1 * s;
  c2 = B.p + d2 * t;
}

// Sphere and capsule pairs in closed form. FCL sends capsule-capsule and cylinder pairs through
// GJK/EPA (libccd), whose depth is not consistent with its normal from step to step: a 6.25 kg
// impactor at 20 km/h then gained 20 J of 98 J. Here depth = r_a + r_b - distance of the axes,
// the normal is the axis-to-axis direction (the gradient of the depth), so the contact force
// derives from a potential.
int collideSweptBalls(const SweptBall& A, const SweptBall& B, ContactPoint* out) {
  Vec3 c1, c2;
  closestOnSegments(A, B, c1, c2);
  Vec3 d = c2 - c1;
  double dist = d.norm(), depth = A.radius + B.radius - dist;
  if (depth <= 0.0) return 0;
  Vec3 n = dist > 1e-12 ? Vec3(d / dist) : Vec3::UnitY();  // coincident axes: any direction
  out[0] = {c1 + n * (A.radius - 0.5 * depth), n, depth};
  return 1;
}

// A box on a body: its centre, axes (columns) and half sizes in the world.
struct WorldBox {
  Vec3 centre;
  Mat3 axes;
  Vec3 half;
};

// Closest point of the box to x, and whether x is inside (then the nearest face's point).
Vec3 closestOnBox(const WorldBox& b, const Vec3& x, bool& inside, Vec3& faceNormal) {
  Vec3 local = b.axes.transpose() * (x - b.centre);
  Vec3 clamped = local.cwiseMax(-b.half).cwiseMin(b.half);
  inside = (clamped - local).squaredNorm() == 0.0;
  if (inside) {  // project onto the nearest face
    Vec3 gap = b.half - local.cwiseAbs();
    int k = 0;
    gap.minCoeff(&k);
    double sign = local[k] >= 0.0 ? 1.0 : -1.0;
    clamped[k] = sign * b.half[k];
    faceNormal = b.axes.col(k) * sign;
  }
  return b.centre + b.axes * clamped;
}

// Sphere or capsule against a box in closed form: the distance from the box to a point of the
// axis segment is convex along the segment, so a golden-section search finds the closest point
// (60 iterations: 1e-12 of the segment). Depth = r - distance (r + distance when the axis has
// entered the box), normal from the box point to the axis point: the gradient of the depth, so the
// contact force derives from a potential (FCL's GJK/EPA for box-capsule was not: 2.5 % of the
// stored energy per load cycle, tests/unit/test_element_energy.cpp).
int collideBallWithBox(const SweptBall& A, const WorldBox& B, bool ballIsA, ContactPoint* out) {
  auto distance = [&](double s) {
    bool inside;
    Vec3 n;
    Vec3 x = A.p + (A.q - A.p) * s;
    double d = (x - closestOnBox(B, x, inside, n)).norm();
    return inside ? -d : d;
  };
  double lo = 0.0, hi = 1.0;
  if ((A.q - A.p).squaredNorm() > 0.0) {
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = distance(x1), f2 = distance(x2);
    for (int i = 0; i < 60; ++i) {
      if (f1 < f2) {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = distance(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = distance(x2);
      }
    }
  }
  Vec3 x = A.p + (A.q - A.p) * (0.5 * (lo + hi)), faceNormal;
  bool inside;
  Vec3 onBox = closestOnBox(B, x, inside, faceNormal);
  double d = (x - onBox).norm();
  double depth = inside ? A.radius + d : A.radius - d;
  if (depth <= 0.0) return 0;
  Vec3 boxToBall = inside ? faceNormal : Vec3((x - onBox) / d);
  Vec3 p = x - boxToBall * (A.radius - 0.5 * depth);  // the middle of the overlap
  out[0] = {p, ballIsA ? Vec3(-boxToBall) : boxToBall, depth};
  return 1;
}

WorldBox worldBox(const RigidSystem& sys, const CollisionShape& s, const Vec3& centre) {
  const auto& box = static_cast<const fcl::Boxd&>(*s.geometry);
  return {centre, sys.R_WB(s.body) * s.R_BS, 0.5 * box.side};
}

}  // namespace

int collideShapes(const RigidSystem& sys, const CollisionShape& a, const CollisionShape& b,
                  ContactPoint* out, int maxContacts) {
  Vec3 ca = sys.pointWorld(a.body, a.p_BS), cb = sys.pointWorld(b.body, b.p_BS);
  if ((ca - cb).norm() > a.boundingRadius + b.boundingRadius) return 0;  // cheap broad phase
  if (isSweptBall(a) && isSweptBall(b) && maxContacts >= 1)
    return collideSweptBalls(sweptBall(sys, a, ca), sweptBall(sys, b, cb), out);
  if (isSweptBall(a) && b.kind == CollisionShape::Kind::Box && maxContacts >= 1)
    return collideBallWithBox(sweptBall(sys, a, ca), worldBox(sys, b, cb), true, out);
  if (a.kind == CollisionShape::Kind::Box && isSweptBall(b) && maxContacts >= 1)
    return collideBallWithBox(sweptBall(sys, b, cb), worldBox(sys, a, ca), false, out);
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
