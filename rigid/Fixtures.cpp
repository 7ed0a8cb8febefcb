#include "rigid/Fixtures.h"

#include <algorithm>
#include <cmath>

namespace legsim {

double fractureIndex(const FixtureSpec::FractureTolerance& t, double m, double f) {
  if (!(t.bendingMoment > 0.0)) return 0.0;
  const double axial = t.axialCompression > 0.0 ? std::max(0.0, -f) / t.axialCompression : 0.0;
  return std::abs(m) / t.bendingMoment + axial;
}

EnergyReport AppliedLoad::apply(RigidSystem& sys, double* h, const StepContext& ctx) const {
  Vec3 f = s_.followsBody ? Vec3(sys.R_WB(s_.body) * s_.force) : s_.force;
  sys.addForceAtPoint(s_.body, f, sys.pointWorld(s_.body, s_.p_B));
  EnergyReport r;
  r.inputPower = f.dot(sys.pointVelocity(s_.body, s_.p_B));
  h[0] += r.inputPower * ctx.h;  // left-rectangle sum; the energy balance uses the trapezoid
  return r;
}

void AppliedLoad::listChannels(std::vector<ChannelSpec>& out) const {
  out.push_back({name() + ".work", "J"});
}

void AppliedLoad::sampleChannels(const double* h, double* out) const { out[0] = h[0]; }

}  // namespace legsim
