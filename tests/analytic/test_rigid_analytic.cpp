// Closed-form references for the rigid core: free fall, a pendulum, momentum conservation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/Model.h"
#include "core/Simulation.h"
#include "rigid/ArticularBushing.h"

using namespace legsim;

namespace {
BodyInertia ball(double m, double r) {
  BodyInertia b;
  b.mass = m;
  b.I_Com = Mat3::Identity() * 0.4 * m * r * r;
  return b;
}
}  // namespace

TEST(RigidAnalytic, FreeFallMatchesClosedForm) {
  Model m;
  m.gravity = Vec3(0, -9.81, 0);
  m.timeStep = 1e-4;
  m.endTime = 0.5;
  m.bodies.push_back(
      {"ball", ball(2.0, 0.05), Vec3(0, 10, 0), Mat3::Identity(), Vec3(1.0, 2.0, 0)});
  Simulation sim(m);
  sim.run();
  double t = sim.time();
  Vec3 p = sim.system().comPosition(0);
  // Semi-implicit Euler: position error O(h); 1e-3 m at h = 0.1 ms over 0.5 s.
  EXPECT_NEAR(p.x(), 1.0 * t, 1e-9);
  EXPECT_NEAR(p.y(), 10 + 2.0 * t - 0.5 * 9.81 * t * t, 1e-3);
  EXPECT_NEAR(sim.energy().error(), 0.0, 1e-2);
}

TEST(RigidAnalytic, SmallPendulumPeriod) {
  // A point-like bob on a stiff bushing-free pin: ODE ball joint to the world at the pivot.
  Model m;
  m.gravity = Vec3(0, -9.81, 0);
  m.timeStep = 1e-4;
  const double L = 1.0, theta0 = 0.05;
  m.endTime = 2 * kPi * std::sqrt(L / 9.81);  // one small-angle period
  Vec3 bob(L * std::sin(theta0), -L * std::cos(theta0), 0);
  m.bodies.push_back({"bob", ball(1.0, 1e-3), bob, Mat3::Identity()});
  FixtureSpec pin;
  pin.kind = FixtureSpec::Kind::Pin;
  pin.body = 0;
  pin.p_W = Vec3::Zero();
  m.fixtures.push_back(pin);
  Simulation sim(m);
  sim.run();
  Vec3 p = sim.system().comPosition(0);
  double theta = std::atan2(p.x(), -p.y());
  // After one period the bob is back at theta0 (finite-amplitude correction ~ theta0^2/16 = 0.016
  // %).
  EXPECT_NEAR(theta, theta0, 0.002 * theta0 + 2e-4);
}

TEST(RigidAnalytic, MomentumConservedWithInternalForces) {
  Model m;
  m.gravity = Vec3::Zero();
  m.timeStep = 1e-4;
  m.endTime = 0.2;
  m.bodies.push_back(
      {"a", ball(1.0, 0.05), Vec3(0, 0, 0), Mat3::Identity(), Vec3(1, 0, 0), Vec3(0, 0, 3)});
  m.bodies.push_back(
      {"b", ball(3.0, 0.05), Vec3(0.12, 0.01, 0), Mat3::Identity(), Vec3(-1, 0.5, 0)});
  // Undamped: a damper between two separated points is not a central force, so only the spring
  // conserves angular momentum (the damped case is checked for linear momentum and energy below).
  BushingParams p{0, 1, Vec3(0.06, 0, 0), Vec3(-0.05, 0, 0), 5e4, 0.0};
  m.elements.push_back(std::make_unique<ArticularBushing>("spring", p));
  Simulation sim(m);
  Vec3 p0 = sim.system().linearMomentum();
  Vec3 h0 = sim.system().angularMomentum(Vec3::Zero());
  sim.run();
  EXPECT_NEAR((sim.system().linearMomentum() - p0).norm(), 0.0, 1e-9);
  EXPECT_NEAR((sim.system().angularMomentum(Vec3::Zero()) - h0).norm(), 0.0, 1e-6);
  // Energy: kinetic + stored + dissipated stays at its initial value within O(h).
  EXPECT_NEAR(sim.energy().error(), 0.0, 0.01 * sim.energyScale());
}

TEST(RigidAnalytic, DampedSpringBalancesEnergyAndLinearMomentum) {
  Model m;
  m.gravity = Vec3::Zero();
  m.timeStep = 1e-4;
  m.endTime = 0.2;
  m.bodies.push_back({"a", ball(1.0, 0.05), Vec3(0, 0, 0), Mat3::Identity(), Vec3(1, 0, 0)});
  m.bodies.push_back(
      {"b", ball(3.0, 0.05), Vec3(0.12, 0.01, 0), Mat3::Identity(), Vec3(-1, 0.5, 0)});
  BushingParams p{0, 1, Vec3(0.06, 0, 0), Vec3(-0.05, 0, 0), 5e4, 20.0};
  m.elements.push_back(std::make_unique<ArticularBushing>("spring", p));
  Simulation sim(m);
  Vec3 p0 = sim.system().linearMomentum();
  sim.run();
  EXPECT_NEAR((sim.system().linearMomentum() - p0).norm(), 0.0, 1e-9);
  EXPECT_GT(sim.energy().dissipated, 0.1 * sim.energy().initial);
  EXPECT_NEAR(sim.energy().error(), 0.0, 0.01 * sim.energyScale());
}
