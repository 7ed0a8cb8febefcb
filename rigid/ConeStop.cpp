#include "rigid/ConeStop.h"

#include <cmath>

namespace legsim {

double angleBetween(const Vec3& r, const Vec3& u) {
  return std::atan2(r.cross(u).norm(), r.dot(u));
}

ConeStop::ConeStop(std::string name, const ConeStopSpec& spec)
    : ForceElement(std::move(name)), s_(spec) {
  s_.r_P.normalize();
  s_.u_C.normalize();
}

double ConeStop::angle(const RigidSystem& sys) const {
  return angleBetween(sys.R_WB(s_.parent) * s_.r_P, sys.R_WB(s_.child) * s_.u_C);
}

EnergyReport ConeStop::apply(RigidSystem& sys, double* h, const StepContext&) const {
  const Vec3 r = sys.R_WB(s_.parent) * s_.r_P, u = sys.R_WB(s_.child) * s_.u_C;
  const Vec3 ru = r.cross(u);
  const double phi = std::atan2(ru.norm(), r.dot(u));
  h[0] = phi;
  double torque = 0.0, energy = 0.0, ramp = 0.0;
  capsuleLimit(s_.range, phi, torque, energy, ramp);
  EnergyReport rep;
  rep.stored = energy;
  // 1e-9: |r x u| = sin(phi); below it the direction n is lost in round-off (phi within 1e-9 rad
  // of 0 or pi), and the stop's range keeps its torque zero there.
  if (ru.norm() < 1e-9) return rep;
  const Vec3 n = ru / ru.norm();
  const double rate = n.dot(sys.angularVelocity(s_.child) - sys.angularVelocity(s_.parent));
  const double damping = ramp * s_.range.limitDamping + s_.range.neutralDamping;
  const Vec3 tau = (torque - damping * rate) * n;  // on the child
  sys.addTorque(s_.child, tau);
  sys.addTorque(s_.parent, -tau);
  rep.dissipationPower = damping * rate * rate;
  return rep;
}

void ConeStop::listChannels(std::vector<ChannelSpec>& out) const {
  out.push_back({name() + ".angle", "rad"});
}

void ConeStop::sampleChannels(const double* h, double* out) const { out[0] = h[0]; }

}  // namespace legsim
