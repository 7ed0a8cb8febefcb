#include "rigid/PaddedContact.h"

#include <algorithm>

namespace legsim {

PaddedContact::PaddedContact(std::string name, CollisionShape a, std::vector<CollisionShape> b,
                             ContactLaw law, ContactFriction friction)
    : ForceElement(std::move(name)),
      a_(std::move(a)),
      b_(std::move(b)),
      law_(std::move(law)),
      friction_(friction) {}

EnergyReport PaddedContact::apply(RigidSystem& sys, double* h, const StepContext& ctx) const {
  EnergyReport total;
  double sumForce = 0.0, maxDepth = 0.0;
  Vec3 resultant = Vec3::Zero();
  for (size_t i = 0; i < b_.size(); ++i) {
    const CollisionShape& b = b_[i];
    double* hp = h + 3 * i;
    ContactPoint c;
    double depth = 0.0, rate = 0.0;
    Vec3 slip = Vec3::Zero();  // velocity of b's point relative to a's, in the contact plane
    if (collideShapes(sys, a_, b, &c, 1) > 0) {
      depth = c.depth;
      // Velocities of each body's material point at the contact point.
      Vec3 pa = sys.R_WB(a_.body).transpose() * (c.p_W - sys.p_WB(a_.body));
      Vec3 pb = sys.R_WB(b.body).transpose() * (c.p_W - sys.p_WB(b.body));
      Vec3 v = sys.pointVelocity(a_.body, pa) - sys.pointVelocity(b.body, pb);
      rate = v.dot(c.n_W);
      slip = -(v - rate * c.n_W);
    }
    ContactResponse r = evaluateContact(law_, depth, rate, hp[0]);
    if (r.force > 0.0) {
      Vec3 f = r.force * c.n_W;  // pushes b away from a
      const double speed = slip.norm();
      if (friction_.coefficient > 0.0 && speed > 0.0) {
        // Regularised Coulomb friction: c_f |v_t| with c_f = mu F_n / max(|v_t|, v_s), but never
        // more than half the force |v_t| / (h M) that would stop the slip within the step (M: the
        // two points' mobility along the slip), as a backward-Euler step of the contact does;
        // half, so that two such contacts on one body (the buttocks on cushion and back) together
        // stop it rather than reverse it. Taken explicitly the friction reverses the slip within a
        // step once c_f h M > 1 (a seat under kN of belt load) and its booked dissipation runs
        // ahead of the work it does.
        const double muN = friction_.coefficient * r.force;
        const Vec3 t = slip / speed;
        const double M = sys.pointMobility(a_.body, c.p_W, t) + sys.pointMobility(b.body, c.p_W, t);
        double cStep = muN / std::max(speed, friction_.slipSpeed);
        if (M > 0.0) cStep = std::min(cStep, 0.5 / (ctx.h * M));
        f -= cStep * slip;
        total.dissipationPower += cStep * slip.squaredNorm();
      }
      sys.addForceAtPoint(b.body, f, c.p_W);
      sys.addForceAtPoint(a_.body, -f, c.p_W);
      resultant += f;
    }
    hp[1] = r.force;
    hp[2] = depth;
    sumForce += r.force;
    maxDepth = std::max(maxDepth, depth);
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
