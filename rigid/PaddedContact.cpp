#include "rigid/PaddedContact.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace legsim {

namespace {

// The most pieces one skin may have (a leg's flesh has five): the pieces' contacts of a step are
// kept on the stack.
constexpr size_t kMaxSkinPieces = 16;

}  // namespace

struct PaddedContact::Touch {
  ContactPoint c{Vec3::Zero(), Vec3::Zero(), 0.0};
  double depth = 0.0, rate = 0.0;
  Vec3 slip = Vec3::Zero();  // velocity of b's point relative to a's, in the contact plane
};

PaddedContact::PaddedContact(std::string name, CollisionShape a, std::vector<CollisionShape> b,
                             ContactLaw law, ContactFriction friction)
    : ForceElement(std::move(name)),
      a_(std::move(a)),
      b_(std::move(b)),
      law_(std::move(law)),
      friction_(friction) {
  std::map<int, size_t> groupOfSkin;
  for (size_t i = 0; i < b_.size(); ++i) {
    const int skin = b_[i].skin;
    if (skin < 0 || !groupOfSkin.count(skin)) {
      if (skin >= 0) groupOfSkin[skin] = pieces_.size();
      pieces_.push_back({});
    }
    auto& group = pieces_[skin < 0 ? pieces_.size() - 1 : groupOfSkin[skin]];
    group.push_back(i);
    if (group.size() > kMaxSkinPieces)
      throw std::invalid_argument(this->name() + ": more than 16 shapes on one skin");
  }
}

PaddedContact::Touch PaddedContact::touch(const RigidSystem& sys, const CollisionShape& b) const {
  Touch t;
  if (collideShapes(sys, a_, b, &t.c, 1) == 0) return t;
  t.depth = t.c.depth;
  // Velocities of each body's material point at the contact point.
  Vec3 pa = sys.R_WB(a_.body).transpose() * (t.c.p_W - sys.p_WB(a_.body));
  Vec3 pb = sys.R_WB(b.body).transpose() * (t.c.p_W - sys.p_WB(b.body));
  Vec3 v = sys.pointVelocity(a_.body, pa) - sys.pointVelocity(b.body, pb);
  t.rate = v.dot(t.c.n_W);
  t.slip = -(v - t.rate * t.c.n_W);
  return t;
}

double PaddedContact::push(RigidSystem& sys, const CollisionShape& b, const Touch& t, double force,
                           double h, Vec3& resultant) const {
  if (force <= 0.0) return 0.0;
  Vec3 f = force * t.c.n_W;  // pushes b away from a
  double power = 0.0;
  const double speed = t.slip.norm();
  if (friction_.coefficient > 0.0 && speed > 0.0) {
    // Regularised Coulomb friction: c_f |v_t| with c_f = mu F_n / max(|v_t|, v_s), but never
    // more than half the force |v_t| / (h M) that would stop the slip within the step (M: the
    // two points' mobility along the slip), as a backward-Euler step of the contact does;
    // half, so that two such contacts on one body (the buttocks on cushion and back) together
    // stop it rather than reverse it. Taken explicitly the friction reverses the slip within a
    // step once c_f h M > 1 (a seat under kN of belt load) and its booked dissipation runs
    // ahead of the work it does.
    const double muN = friction_.coefficient * force;
    const Vec3 dir = t.slip / speed;
    const double M =
        sys.pointMobility(a_.body, t.c.p_W, dir) + sys.pointMobility(b.body, t.c.p_W, dir);
    double cStep = muN / std::max(speed, friction_.slipSpeed);
    if (M > 0.0) cStep = std::min(cStep, 0.5 / (h * M));
    f -= cStep * t.slip;
    power = cStep * t.slip.squaredNorm();
  }
  sys.addForceAtPoint(b.body, f, t.c.p_W);
  sys.addForceAtPoint(a_.body, -f, t.c.p_W);
  resultant += f;
  return power;
}

EnergyReport PaddedContact::apply(RigidSystem& sys, double* h, const StepContext& ctx) const {
  EnergyReport total;
  double sumForce = 0.0, maxDepth = 0.0;
  Vec3 resultant = Vec3::Zero();
  std::array<Touch, kMaxSkinPieces> touches;
  std::array<double, kMaxSkinPieces> share;  // w_i = dd/dd_i
  for (const auto& group : pieces_) {
    double deepest = 0.0;
    size_t touching = 0, only = 0;
    for (size_t k = 0; k < group.size(); ++k) {
      touches[k] = touch(sys, b_[group[k]]);
      deepest = std::max(deepest, touches[k].depth);
      if (touches[k].depth > 0.0) ++touching, only = k;
    }
    // The pad's deflection d and rate d-dot over the skin's pieces (the header). With one piece
    // touching (most steps) they are its own, as the smooth maximum gives exactly; the powers are
    // scaled by the deepest so that d_i^p cannot underflow.
    double d = deepest, rate = touches[only].rate;
    std::fill_n(share.begin(), group.size(), 0.0);
    share[only] = 1.0;
    if (touching > 1) {
      double sum = 0.0;
      for (size_t k = 0; k < group.size(); ++k)
        if (touches[k].depth > 0.0) sum += std::pow(touches[k].depth / deepest, kSkinExponent);
      d = deepest > 0.0 ? deepest * std::pow(sum, 1.0 / kSkinExponent) : 0.0;
      rate = 0.0;
      for (size_t k = 0; k < group.size(); ++k) {
        share[k] = touches[k].depth > 0.0 ? std::pow(touches[k].depth / d, kSkinExponent - 1) : 0.0;
        rate += share[k] * touches[k].rate;
      }
    }
    ContactResponse r = evaluateContact(law_, d, rate, h[3 * group[0]]);
    for (size_t k = 0; k < group.size(); ++k) {
      const double force = r.force * share[k];
      total.dissipationPower += push(sys, b_[group[k]], touches[k], force, ctx.h, resultant);
      h[3 * group[k] + 1] = force;
      h[3 * group[k] + 2] = touches[k].depth;
      sumForce += force;
    }
    maxDepth = std::max(maxDepth, d);
    total.stored += r.stored;
    total.dissipatedState += r.dissipatedState;
    total.dissipationPower += r.dissipationPower;
  }
  h[3 * b_.size()] = sumForce;
  h[3 * b_.size() + 1] = maxDepth;
  if (friction_.coefficient > 0.0)
    for (int i = 0; i < 3; ++i) h[3 * b_.size() + 2 + i] = resultant[i];
  return total;
}

void PaddedContact::listChannels(std::vector<ChannelSpec>& out) const {
  out.push_back({name() + ".force", "N"});
  out.push_back({name() + ".deflection", "m"});
  if (friction_.coefficient > 0.0)
    for (const char* axis : {".force_x", ".force_y", ".force_z"})
      out.push_back({name() + axis, "N"});
}

void PaddedContact::sampleChannels(const double* h, double* out) const {
  out[0] = h[3 * b_.size()];
  out[1] = h[3 * b_.size() + 1];
  if (friction_.coefficient > 0.0)
    for (size_t i = 0; i < 3; ++i) out[2 + i] = h[3 * b_.size() + 2 + i];
}

}  // namespace legsim
