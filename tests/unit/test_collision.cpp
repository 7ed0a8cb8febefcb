// FCL contact geometry as legsim uses it: which way the normal points and how deep a contact is.
#include <gtest/gtest.h>

#include "rigid/CollisionShape.h"
#include "support/Bodies.h"

using namespace legsim;

namespace {
BodyInertia unit() { return legsim::testing::unitBody(); }
}  // namespace

TEST(Collision, SphereSinkingIntoBoxGivesDepthAndNormalFromAToB) {
  RigidSystem sys(Vec3::Zero());
  int ball = sys.addBody("ball", unit(), Vec3(0, 0.025 - 0.002, 0), Mat3::Identity());  // 2 mm deep
  CollisionShape sphere = makeSphere("sphere", ball, Vec3::Zero(), 0.025);
  CollisionShape box =
      makeBox("box", kGround, Vec3(0, -0.01, 0), Mat3::Identity(), Vec3(0.06, 0.02, 0.09));
  ContactPoint c;
  ASSERT_EQ(collideShapes(sys, sphere, box, &c, 1), 1);
  EXPECT_NEAR(c.depth, 0.002, 1e-4);
  EXPECT_NEAR(c.n_W.y(), -1.0, 1e-3);  // from the sphere (a, above) toward the box (b, below)
  ASSERT_EQ(collideShapes(sys, box, sphere, &c, 1), 1);
  EXPECT_NEAR(c.n_W.y(), 1.0, 1e-3);
}

TEST(Collision, SeparatedShapesGiveNoContact) {
  RigidSystem sys(Vec3::Zero());
  int ball = sys.addBody("ball", unit(), Vec3(0, 0.03, 0), Mat3::Identity());
  CollisionShape sphere = makeSphere("sphere", ball, Vec3::Zero(), 0.025);
  CollisionShape ground = makeHalfSpace("ground", kGround, Vec3::UnitY(), 0.0);
  ContactPoint c;
  EXPECT_EQ(collideShapes(sys, sphere, ground, &c, 1), 0);
}

// FCL's half-space {x : n.x < d} is the solid side; a ground with normal +y and d = 0 is y < 0.
TEST(Collision, SphereOnGroundHalfSpaceGivesDepthAndNormalFromAToB) {
  RigidSystem sys(Vec3::Zero());
  int ball = sys.addBody("ball", unit(), Vec3(0, 0.025 - 0.002, 0), Mat3::Identity());  // 2 mm deep
  CollisionShape sphere = makeSphere("sphere", ball, Vec3::Zero(), 0.025);
  CollisionShape ground = makeHalfSpace("ground", kGround, Vec3::UnitY(), 0.0);
  ContactPoint c;
  ASSERT_EQ(collideShapes(sys, sphere, ground, &c, 1), 1);
  EXPECT_NEAR(c.depth, 0.002, 1e-6);
  EXPECT_NEAR(c.n_W.y(), -1.0, 1e-9);  // from the sphere (a, above) into the ground (b, below)
  EXPECT_NEAR(c.p_W.y(), -0.001, 1e-3);
}

// Crossed capsules (an impactor face across a leg): closed-form depth and the axis-to-axis normal.
TEST(Collision, CrossedCapsulesGiveAxisToAxisDepthAndNormal) {
  RigidSystem sys(Vec3::Zero());
  int leg = sys.addBody("leg", unit(), Vec3::Zero(), Mat3::Identity());
  int face = sys.addBody("face", unit(), Vec3(0, 0.02, 0.10), Mat3::Identity());
  CollisionShape shank = makeCapsule("shank", leg, Vec3(0, -0.2, 0), Vec3(0, 0.2, 0), 0.057);
  CollisionShape pad = makeCapsule("pad", face, Vec3(-0.15, 0, 0), Vec3(0.15, 0, 0), 0.05);
  ContactPoint c;
  ASSERT_EQ(collideShapes(sys, pad, shank, &c, 1), 1);
  EXPECT_NEAR(c.depth, 0.107 - 0.10, 1e-12);
  EXPECT_NEAR(c.n_W.z(), -1.0, 1e-12);                  // from the pad (a) toward the shank (b)
  EXPECT_NEAR(c.p_W.z(), 0.10 - 0.05 + 0.0035, 1e-12);  // the middle of the overlap
  EXPECT_NEAR(c.p_W.y(), 0.02, 1e-12);                  // at the pad's height on the shank
  // Moved clear: no contact.
  sys.setPose(face, Vec3(0, 0.02, 0.108), Mat3::Identity());
  EXPECT_EQ(collideShapes(sys, pad, shank, &c, 1), 0);
}
