#include "rigid/Fixtures.h"

namespace legsim {

EnergyReport AppliedLoad::apply(RigidSystem& sys, double*, const StepContext&) const {
  Vec3 f = s_.followsBody ? Vec3(sys.R_WB(s_.body) * s_.force) : s_.force;
  sys.addForceAtPoint(s_.body, f, sys.pointWorld(s_.body, s_.p_B));
  EnergyReport r;
  r.inputPower = f.dot(sys.pointVelocity(s_.body, s_.p_B));
  return r;
}

}  // namespace legsim
