#include "rigid/ArticularBushing.h"

namespace legsim {

ArticularBushing::ArticularBushing(std::string name, const BushingParams& p)
    : ForceElement(std::move(name)), p_(p) {}

EnergyReport ArticularBushing::apply(RigidSystem& sys, double* h, const StepContext&) const {
  Vec3 a = sys.pointWorld(p_.parent, p_.p_PJ), b = sys.pointWorld(p_.child, p_.p_CJ);
  Vec3 va = sys.pointVelocity(p_.parent, p_.p_PJ), vb = sys.pointVelocity(p_.child, p_.p_CJ);
  Vec3 d = b - a, v = vb - va;
  Vec3 f = -p_.stiffness * d - p_.damping * v;  // on the child
  sys.addForceAtPoint(p_.child, f, b);
  sys.addForceAtPoint(p_.parent, -f, a);
  for (int i = 0; i < 3; ++i) h[i] = f[i];
  EnergyReport r;
  r.stored = 0.5 * p_.stiffness * d.squaredNorm();
  r.dissipationPower = p_.damping * v.squaredNorm();
  return r;
}

void ArticularBushing::listChannels(std::vector<ChannelSpec>& out) const {
  out.push_back({name() + ".force", "N"});
}

void ArticularBushing::sampleChannels(const double* h, double* out) const {
  out[0] = Vec3(h[0], h[1], h[2]).norm();
}

}  // namespace legsim
