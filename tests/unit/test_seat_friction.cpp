// The seat's regularised friction (rigid/PaddedContact.h) on a free body under a large normal load,
// the regime of a seat pan under a belted pelvis in a crash: c_f h M >> 1, where the friction
// taken explicitly would reverse the slip within a step.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/Model.h"
#include "core/Simulation.h"
#include "rigid/PaddedContact.h"

namespace {

using namespace legsim;

// A 3 kg body with a spherical seating surface (a buttock's share; its inertia large, so it slides
// rather than rolls) pressed onto a frictional half-space by a 3000 m/s^2 field
// (9 kN: a seat under belt load), sliding at 1 m/s. mu = 0.5, v_s = 50 mm/s: c_f h M = 3 at 0.1 ms.
Model slidingCapsule() {
  const double mass = 3.0, radius = 0.05, load = 3000.0, k = 3e6;  // k: 9 kN at 3 mm
  Model model;
  model.name = "seat_friction";
  model.gravity = Vec3(0, -load, 0);
  model.timeStep = 1e-4;
  model.endTime = 0.012;
  BodySpec body;
  body.name = "pelvis";
  body.inertia.mass = mass;
  body.inertia.I_Com = Mat3::Identity() * 10.0;      // hardly turns: slides, does not roll
  body.p_WB = Vec3(0, radius - mass * load / k, 0);  // at its static deflection
  body.v_WCom = Vec3(1.0, 0, 0);
  model.bodies.push_back(body);
  ContactLaw law;
  law.kind = ContactLaw::Kind::Power;
  law.stiffness = k;
  law.exponent = 1.0;
  law.damping = 2000.0;  // about 30 % of critical on the normal
  ContactFriction friction;
  friction.coefficient = 0.5;
  friction.slipSpeed = 0.05;
  model.elements.push_back(std::make_unique<PaddedContact>(
      "seat", makeHalfSpace("cushion", kGround, Vec3::UnitY(), 0.0),
      std::vector<CollisionShape>{makeSphere("buttock", 0, Vec3::Zero(), radius)}, law, friction));
  return model;
}

TEST(SeatFriction, StopsASlidingBodyAsCoulombFrictionWouldAndHoldsItWithoutChatter) {
  Model model = slidingCapsule();
  Simulation sim(model);
  const double v0 = 1.0, h = model.timeStep;
  const double deceleration = 0.5 * 3000.0;   // mu g_eff
  const double stopTime = v0 / deceleration;  // 0.667 ms
  // Semi-implicit Euler moves by h v_{n+1}: the discrete stop distance is v0^2 / (2 a) - v0 h / 2.
  const double stopDistance = v0 * v0 / (2.0 * deceleration) - 0.5 * v0 * h;
  double maxSlipAfterStop = 0.0, stoppedAt = 0.0;
  const double radius = 0.05;
  while (sim.time() < model.endTime - 1e-12) {
    sim.step();
    // Slip of the lowest material point (the body may roll slowly: its inertia is large, not
    // infinite).
    const RigidSystem& sys = sim.system();
    const Vec3 contact = sys.comPosition(0) - Vec3(0, radius, 0);
    const Vec3 v = sys.comVelocity(0) + sys.angularVelocity(0).cross(contact - sys.comPosition(0));
    if (sim.time() <= 3.0 * stopTime) stoppedAt = sys.comPosition(0).x();
    if (sim.time() > 3.0 * stopTime) maxSlipAfterStop = std::max(maxSlipAfterStop, std::abs(v.x()));
  }
  sim.closeEnergyAtEnd();
  // Where the cap takes over (|v_t| < 2 mu F_n h M, 0.3 m/s here) the slip halves each step
  // instead of stopping at once: about 0.01 mm further.
  EXPECT_NEAR(stoppedAt, stopDistance, 0.1 * stopDistance);
  // Stopped after a few halvings: the explicit law (c_f h M = 3) leaves it chattering at up to v_s.
  EXPECT_LT(maxSlipAfterStop, 1e-4);
  // The cap halves the last slip in each step: over those few steps the balance's trapezoidal
  // bookkeeping of the friction power (at the step starts) books 1/16 m v_n^2 per step less than
  // the kinetic energy the step removes, 1.7 % of the kinetic energy here.
  const double kinetic0 = 0.5 * 3.0 * v0 * v0;
  EXPECT_LT(std::abs(sim.energy().error()), 0.02 * kinetic0);
  EXPECT_GT(sim.energy().dissipated, 0.97 * kinetic0);
}

}  // namespace
