#pragma once
// Contacts with stick-slip friction, solved by ODE's contact joints: foot on the ground, foot on a
// plate or pedal. FCL finds the points; each becomes a dContact whose softness comes from a
// physical stiffness k and damping c through ERP = h k / (h k + c), CFM = 1 / (h k + c) (design.md
// §2), so stiff contacts stay stable at large steps.
#include <string>
#include <vector>

#include "rigid/CollisionShape.h"

namespace legsim {

struct FrictionContactPair {
  std::string name;        // e.g. "right.foot-ground"
  CollisionShape a, b;     // a is usually on a segment, b the surface
  double friction = 0.0;   // Coulomb coefficient mu
  double stiffness = 0.0;  // N/m per contact point
  double damping = 0.0;    // N*s/m per contact point
};

// ERP and CFM that make an ODE contact behave as the spring-damper (k, c) at step h.
void softContactParameters(double k, double c, double h, double& erp, double& cfm);

}  // namespace legsim
