// The knee's kinematic measures (injury/KneeMeasures.h) on posed bodies: the bending angle is the
// Grood-Suntay abduction-adduction angle at any flexion, not a coronal-plane projection.
#include <gtest/gtest.h>

#include <cmath>

#include "core/Math.h"
#include "injury/KneeMeasures.h"

namespace {

using legsim::Mat3;
using legsim::Vec3;

Mat3 about(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

legsim::BodyInertia unitBody() {
  legsim::BodyInertia in;
  in.mass = 1.0;
  in.I_Com = Mat3::Identity() * 0.01;
  return in;
}

// A knee (lateral = +z on the right leg) with the femur upright at the origin; the tibia flexed by
// `flexion` about the femur's flexion axis, turned by `valgus` about the floating axis (distal end
// lateral) and by `internal` about its own long axis (anterior turning medially): the
// Grood-Suntay sequence.
legsim::KneeKinematics measured(double flexion, double valgus, double lateralSign,
                                double internal = 0.0) {
  legsim::RigidSystem sys(Vec3::Zero());
  int femur = sys.addBody("femur", unitBody(), Vec3(0, 0.4, 0), Mat3::Identity());
  Mat3 R = about(Vec3::UnitZ(), -flexion) * about(Vec3::UnitX(), -lateralSign * valgus) *
           about(Vec3::UnitY(), lateralSign * internal);
  int tibia = sys.addBody("tibia", unitBody(), Vec3::Zero(), R);
  legsim::KneeFrames k{"knee", femur, Vec3(0, -0.4, 0), Mat3::Identity(), tibia, lateralSign};
  return legsim::measureKnee(sys, k);
}

TEST(KneeMeasures, BendingAngleIsTheGroodSuntayAngleAtAnyFlexion) {
  const double deg = M_PI / 180.0;
  for (double side : {1.0, -1.0})
    for (double flexion : {0.0, 30.0, 60.0, 89.0, 95.0, 120.0}) {
      legsim::KneeKinematics m = measured(flexion * deg, 5.0 * deg, side);
      EXPECT_NEAR(m.bending / deg, 5.0, 1e-9) << "flexion " << flexion << " side " << side;
      EXPECT_NEAR(m.flexion / deg, flexion, 1e-9) << "flexion " << flexion << " side " << side;
    }
}

TEST(KneeMeasures, InternalRotationAboutTheTibiaAxisAtAnyFlexionAndBending) {
  const double deg = M_PI / 180.0;
  for (double side : {1.0, -1.0})
    for (double flexion : {0.0, 60.0, 95.0})
      for (double valgus : {0.0, 6.0}) {
        legsim::KneeKinematics m = measured(flexion * deg, valgus * deg, side, 12.0 * deg);
        EXPECT_NEAR(m.rotation / deg, 12.0, 1e-9) << flexion << " " << valgus << " " << side;
        EXPECT_NEAR(m.bending / deg, valgus, 1e-9) << flexion << " " << valgus << " " << side;
      }
  EXPECT_NEAR(measured(60.0 * deg, 0.0, 1.0, -7.0 * deg).rotation / deg, -7.0, 1e-9);  // external
}

TEST(KneeMeasures, VarusIsNegative) {
  const double deg = M_PI / 180.0;
  EXPECT_NEAR(measured(100.0 * deg, -8.0 * deg, 1.0).bending / deg, -8.0, 1e-9);
}

}  // namespace
