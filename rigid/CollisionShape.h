#pragma once
// A collision shape fixed on a body (or the world), with its pose in the body frame. Geometry is
// FCL's; capsules have their axis along the shape frame's z (FCL convention). Spheres, capsules and
// boxes are collided in closed form (ADR 0005), half-spaces by FCL.
#include <fcl/geometry/collision_geometry.h>

#include <memory>
#include <string>

#include "core/RigidSystem.h"

namespace legsim {

struct CollisionShape {
  enum class Kind { Sphere, Capsule, Box, HalfSpace };
  std::string name;
  int body = kGround;
  Kind kind = Kind::Sphere;
  Vec3 p_BS = Vec3::Zero();      // shape centre in the body frame, m
  Mat3 R_BS = Mat3::Identity();  // shape axes in the body frame
  double boundingRadius = 0.0;   // m, around p_BS (infinite for half-spaces)
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  // Shapes with the same skin (>= 0) are pieces of one continuous surface, such as a leg's flesh
  // capsules and knee sphere: a pad pressing several of them at once is compressed once
  // (PaddedContact). -1: a surface of its own (cartilage, seat faces, soles).
  int skin = -1;
};

CollisionShape makeSphere(std::string name, int body, const Vec3& centre, double radius);
// A capsule whose segment runs from a to b (body frame), radius r.
CollisionShape makeCapsule(std::string name, int body, const Vec3& a, const Vec3& b, double radius);
CollisionShape makeBox(std::string name, int body, const Vec3& centre, const Mat3& R_BS,
                       const Vec3& size);
// The solid half-space {x : n . x <= offset} in the body frame.
CollisionShape makeHalfSpace(std::string name, int body, const Vec3& normal, double offset);

struct ContactPoint {
  Vec3 p_W;      // contact point, m
  Vec3 n_W;      // unit normal, from shape a toward shape b
  double depth;  // penetration, m (> 0)
};

// Deepest contact (up to maxContacts) between two shapes at the current body poses.
int collideShapes(const RigidSystem& sys, const CollisionShape& a, const CollisionShape& b,
                  ContactPoint* out, int maxContacts);

}  // namespace legsim
