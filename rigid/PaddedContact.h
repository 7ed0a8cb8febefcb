#pragma once
// A padded contact between a shape and one or more others: impactor foam on the leg's skin
// surfaces, femoral condyle on tibial plateau cartilage, patella on trochlea. FCL gives the deepest
// point, normal and depth per pair; the contact law turns depth and its rate into a normal force
// applied equal and opposite at that point. Frictionless by default: pads and cartilage slide
// (cartilage mu ~ 0.01); friction at the foot is in FrictionContact. A seat can add regularised
// Coulomb friction: a tangential force -c v_t against the slip velocity v_t, c = mu F_n /
// max(|v_t|, v_s) capped at 0.5 / (h M) (half the force that stops the slip within the step, M the
// points' mobility; ADR 0017), which dissipates c |v_t|^2 >= 0 and lets a body creep at most at
// v_s x (tangential load / mu F_n) instead of sticking.
#include "core/ForceElement.h"
#include "rigid/CollisionShape.h"
#include "rigid/ContactLaw.h"

namespace legsim {

struct ContactFriction {
  double coefficient = 0.0;  // mu; 0 = frictionless
  double slipSpeed = 0.01;   // v_s, m/s: the speed below which the friction force is linear
};

class PaddedContact final : public ForceElement {
 public:
  PaddedContact(std::string name, CollisionShape a, std::vector<CollisionShape> b, ContactLaw law,
                ContactFriction friction = {});
  const CollisionShape& face() const { return a_; }  // shape a (the padded face or condyle)

  // History per pair: [peak deflection, last force, last deflection]; then [total force, max
  // deflection]; with friction, the resultant on the b shapes' bodies (world, N).
  int historySize() const override {
    return 3 * static_cast<int>(b_.size()) + 2 + (friction_.coefficient > 0.0 ? 3 : 0);
  }
  EnergyReport apply(RigidSystem& sys, double* history, const StepContext& ctx) const override;
  void listChannels(std::vector<ChannelSpec>& out) const override;
  void sampleChannels(const double* history, double* out) const override;

 private:
  CollisionShape a_;
  std::vector<CollisionShape> b_;
  ContactLaw law_;
  ContactFriction friction_;
};

}  // namespace legsim
