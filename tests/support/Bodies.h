#pragma once
// Small bodies for tests that need something to push or pull.
#include "core/RigidSystem.h"

namespace legsim::testing {

// 1 kg, 1e-3 kg*m^2 about every axis, centre of mass at the frame origin.
inline BodyInertia unitBody() {
  BodyInertia b;
  b.mass = 1.0;
  b.I_Com = Mat3::Identity() * 1e-3;
  return b;
}

}  // namespace legsim::testing
