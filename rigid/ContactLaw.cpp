#include "rigid/ContactLaw.h"

#include <algorithm>
#include <cmath>

namespace legsim {

double ContactLaw::loadForce(double d) const {
  if (d <= 0.0) return 0.0;
  if (kind == Kind::Power) return stiffness * std::pow(d, exponent);
  size_t n = deflection.size();
  auto it = std::upper_bound(deflection.begin(), deflection.end(), d);
  size_t i = std::min<size_t>(std::max<size_t>(it - deflection.begin(), 1), n - 1);
  double slope = (force[i] - force[i - 1]) / (deflection[i] - deflection[i - 1]);
  return force[i - 1] + slope * (d - deflection[i - 1]);  // linear beyond the last point too
}

double ContactLaw::loadEnergy(double d) const {
  if (d <= 0.0) return 0.0;
  if (kind == Kind::Power) return stiffness * std::pow(d, exponent + 1.0) / (exponent + 1.0);
  double e = 0.0;
  for (size_t i = 1; i < deflection.size() && deflection[i - 1] < d; ++i) {
    double hi = (i + 1 == deflection.size()) ? d : std::min(d, deflection[i]);
    e += 0.5 * (loadForce(deflection[i - 1]) + loadForce(hi)) * (hi - deflection[i - 1]);
  }
  return e;
}

LawProblem ContactLaw::check() const {
  if (damping < 0.0) return {"damping", "must be >= 0"};
  if (dampingDepth < 0.0) return {"damping_depth", "must be >= 0"};
  if (unloadStiffness < 0.0) return {"unload_stiffness", "must be >= 0"};
  if (kind == Kind::Power) {
    if (stiffness <= 0.0) return {"stiffness", "must be > 0"};
    if (exponent < 1.0) return {"exponent", "must be >= 1"};
  } else {
    if (deflection.size() != force.size()) return {"force", "needs one force per deflection"};
    if (deflection.size() < 2)
      return {"force", "the force-deflection table needs at least two (deflection, force) pairs"};
    if (deflection[0] != 0.0) return {"deflection", "the table must start at 0"};
    if (force[0] != 0.0) return {"force", "the table must start at 0 N"};
    for (size_t i = 1; i < deflection.size(); ++i) {
      if (deflection[i] <= deflection[i - 1]) return {"deflection", "deflections must increase"};
      if (force[i] < force[i - 1]) return {"force", "forces must not decrease"};
    }
    if (force.back() <= 0.0) return {"force", "the table must reach a positive force"};
    // Unloading at least as stiff as every loading segment, so the hysteresis loss only grows.
    for (size_t i = 1; unloadStiffness > 0.0 && i < deflection.size(); ++i)
      if (unloadStiffness < (force[i] - force[i - 1]) / (deflection[i] - deflection[i - 1]))
        return {"unload_stiffness", "must be at least the steepest loading slope of the table"};
  }
  if (unloadStiffness > 0.0) {
    // Unloading must not give back more than loading stored: k_u >= F^2 / (2 E_load) everywhere.
    for (double d = 1e-4; d < 0.2; d *= 1.2)
      if (loadForce(d) * loadForce(d) / (2.0 * unloadStiffness) > loadEnergy(d) * (1 + 1e-9))
        return {"unload_stiffness",
                "too low: unloading would return more energy than loading stored"};
  }
  return {};
}

std::string ContactLaw::validate() const {
  LawProblem p = check();
  return p.field.empty() ? "" : p.field + ": " + p.message;
}

ContactResponse evaluateContact(const ContactLaw& law, double d, double ddot, double& dMax) {
  ContactResponse r;
  double elastic = 0.0;
  if (law.unloadStiffness > 0.0) {
    dMax = std::max(dMax, d);
    double fPeak = law.loadForce(dMax);
    elastic = std::max(0.0, fPeak - law.unloadStiffness * (dMax - d));
    r.stored = elastic * elastic / (2.0 * law.unloadStiffness);
    r.dissipatedState = law.loadEnergy(dMax) - fPeak * fPeak / (2.0 * law.unloadStiffness);
  } else {
    elastic = law.loadForce(d);
    r.stored = law.loadEnergy(d);
  }
  double ramp = law.dampingDepth > 0.0 ? std::min(1.0, d / law.dampingDepth) : 1.0;
  double total = d > 0.0 ? std::max(0.0, elastic + ramp * law.damping * ddot) : 0.0;
  r.force = total;
  r.dissipationPower = (total - elastic) * ddot;  // >= 0: viscous, or the cut-off at zero force
  return r;
}

}  // namespace legsim
