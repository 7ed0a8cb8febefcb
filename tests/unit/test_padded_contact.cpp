// One pad, one compression per skin (ADR 0023): a face pressing several pieces of one leg's skin
// follows its force-deflection law once, at the smooth maximum of the pieces' depths; lone shapes
// (cartilage, seats) each take the law as before.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cmath>

#include "core/RigidSystem.h"
#include "rigid/PaddedContact.h"

using namespace legsim;

namespace {

ContactLaw linearPad() {
  ContactLaw law;
  law.kind = ContactLaw::Kind::Power;
  law.stiffness = 1e5;  // N/m: 1 kN at 10 mm
  law.exponent = 1.0;
  return law;
}

// The total force on the impactor, its face pressed 10 mm into the given leg shapes.
double pressTenMm(std::vector<CollisionShape> leg) {
  RigidSystem sys(Vec3::Zero());
  BodyInertia in;
  in.mass = 1.0;
  in.I_Com = Mat3::Identity() * 1e-3;
  const double r = 0.05, face = 0.03;
  int impactor = sys.addBody("impactor", in, Vec3(0, r + face - 0.010, 0), Mat3::Identity());
  int body = sys.addBody("leg", in, Vec3::Zero(), Mat3::Identity());
  for (auto& s : leg) s.body = body;
  PaddedContact pad("pad", makeSphere("face", impactor, Vec3::Zero(), face), leg, linearPad());
  std::vector<double> h(pad.historySize(), 0.0);
  pad.apply(sys, h.data(), StepContext{0.0, 1e-5});
  const dReal* f = dBodyGetForce(sys.odeBody(impactor));
  return Vec3(f[0], f[1], f[2]).norm();
}

CollisionShape legPiece(const std::string& name, int skin) {
  CollisionShape s = makeCapsule(name, 0, Vec3(0, 0, -0.1), Vec3(0, 0, 0.1), 0.05);
  s.skin = skin;
  return s;
}

}  // namespace

TEST(PaddedContact, OnePieceFollowsTheLaw) {
  EXPECT_NEAR(pressTenMm({legPiece("calf", 0)}), 1000.0, 1e-6);
}

// Two coincident pieces of one skin: one pad at the smooth maximum d = 2^(1/p) x 10 mm, each piece
// taking F(d) w with w = 2^(-(p-1)/p), so 2^(2/p) x 1 kN in all (4.4 % more at p = 32), not two
// pads.
TEST(PaddedContact, TwoPiecesOfOneSkinCompressThePadOnce) {
  const double p = PaddedContact::kSkinExponent;
  EXPECT_NEAR(pressTenMm({legPiece("knee", 0), legPiece("upper_leg", 0)}),
              1000.0 * std::pow(2.0, 2.0 / p), 1e-6);
}

// Two lone shapes (or pieces of two legs' skins) each take the whole law.
TEST(PaddedContact, SeparateSurfacesEachTakeTheLaw) {
  EXPECT_NEAR(pressTenMm({legPiece("a", -1), legPiece("b", -1)}), 2000.0, 1e-6);
  EXPECT_NEAR(pressTenMm({legPiece("right.calf", 0), legPiece("left.calf", 1)}), 2000.0, 1e-6);
}

// The shallower piece takes the share w = (d_i / d)^(p - 1) of the force: a piece 5 mm in beside
// one 10 mm in carries (1/2)^31 of it, nothing a leg would feel.
TEST(PaddedContact, TheDeepestPieceCarriesThePad) {
  CollisionShape shallow = legPiece("knee", 0);
  shallow.p_BS = Vec3(0, -0.005, 0);
  const double total = pressTenMm({legPiece("upper_leg", 0), shallow});
  const double p = PaddedContact::kSkinExponent;
  const double d = 0.010 * std::pow(1.0 + std::pow(0.5, p), 1.0 / p);
  EXPECT_NEAR(total, 1e5 * d * (std::pow(0.010 / d, p - 1) + std::pow(0.005 / d, p - 1)), 1e-6);
}
