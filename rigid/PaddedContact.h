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
//
// One skin, one compression (ADR 0023): the b shapes that share a skin (CollisionShape::skin, a
// leg's flesh capsules and knee sphere) are pieces of one surface, so a face pressing several of
// them is one pad compressed once, not one pad per piece. Its deflection is the smooth maximum
// d = (sum d_i^p)^(1/p) of the pieces' depths d_i, the law gives one force F(d, d-dot), and piece
// i carries F w_i along its own normal, w_i = (d_i / d)^(p - 1) = dd/dd_i. The forces are the
// gradient of the law's energy in d, so the pad stays conservative (its power is F d-dot) and
// equals the single-shape law when one piece touches.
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
  // deflection (of a skin: its pad's d)]; with friction, the resultant on the b shapes' bodies
  // (world, N). The pieces of a skin keep the skin's peak deflection in its first piece's slot.
  int historySize() const override {
    return 3 * static_cast<int>(b_.size()) + 2 + (friction_.coefficient > 0.0 ? 3 : 0);
  }
  EnergyReport apply(RigidSystem& sys, double* history, const StepContext& ctx) const override;
  void listChannels(std::vector<ChannelSpec>& out) const override;
  void sampleChannels(const double* history, double* out) const override;

  // p of the smooth maximum. [U] a smoothing of max(d_i), not a property of the pad: two pieces at
  // equal depth act as one 2.2 % deeper (2^(1/p)) and push 4.4 % harder in all; the pedestrian
  // impactor's peak force is within 1 % of p = 64's (ADR 0023).
  static constexpr double kSkinExponent = 32.0;

 private:
  struct Touch;  // one pair's contact at the current poses
  Touch touch(const RigidSystem& sys, const CollisionShape& b) const;
  // Applies a normal force along the pair's normal (plus friction), returns the friction's power.
  double push(RigidSystem& sys, const CollisionShape& b, const Touch& t, double force, double h,
              Vec3& resultant) const;
  CollisionShape a_;
  std::vector<CollisionShape> b_;
  ContactLaw law_;
  ContactFriction friction_;
  std::vector<std::vector<size_t>> pieces_;  // indices into b_, one list per skin (or lone shape)
};

}  // namespace legsim
