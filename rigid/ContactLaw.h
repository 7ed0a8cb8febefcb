#pragma once
// Normal force laws for padded contacts (impactor foam and leg flesh, articular cartilage).
// Loading curve F_load(d) of the deflection d >= 0, either a power law k d^n (n = 2 is the elastic
// foundation of a sphere on a thin layer, Blankevoort 1991 cartilage) or a piecewise-linear table
// (foam and flesh force-deflection). Optional hysteresis: after the deflection peaks at d_max the
// force unloads along a line of slope unloadStiffness, so F = max(0, F_load(d_max) - k_u (d_max -
// d)). A viscous term c * d-dot is added and the total is kept >= 0 (no adhesion). The damping
// grows linearly from zero at first touch to c at the deflection dampingDepth, as in the IMPACT
// function of MSC Adams (its "dmax"), so the force does not jump by c * v when a fast body
// touches.
//
// Energy: stored = F_el^2 / (2 k_u) with hysteresis (E_load(d) without), and the energy lost to the
// hysteresis is E_load(d_max) - F_load(d_max)^2 / (2 k_u), a function of d_max alone.
#include <string>
#include <vector>

namespace legsim {

// What is wrong with a law's parameters: the field (as named in scenario files) and why.
struct LawProblem {
  std::string field, message;  // both empty when the law is valid
};

struct ContactLaw {
  enum class Kind { Power, Table };
  Kind kind = Kind::Power;
  double stiffness = 0.0;          // Power: k, N/m^n
  double exponent = 1.0;           // Power: n
  std::vector<double> deflection;  // Table: d_i, m, strictly increasing, starting at 0
  std::vector<double> force;       // Table: F_i, N, non-decreasing, F_0 = 0; extrapolated linearly
  double unloadStiffness = 0.0;    // k_u, N/m; 0 = elastic (no hysteresis)
  double damping = 0.0;            // c, N*s/m
  double dampingDepth = 0.0;       // m, deflection at which the full damping acts; 0 = at once

  double loadForce(double d) const;   // F_load(d), N
  double loadEnergy(double d) const;  // integral of F_load from 0 to d, J
  // Checks the parameters; check() names the field, validate() gives "field: message" or "".
  LawProblem check() const;
  std::string validate() const;
};

struct ContactResponse {
  double force = 0.0;             // N, >= 0
  double stored = 0.0;            // J
  double dissipatedState = 0.0;   // J (hysteresis so far)
  double dissipationPower = 0.0;  // W (viscous and adhesion cut-off)
};

// Evaluates the law at deflection d and rate ddot, updating the remembered peak deflection dMax.
ContactResponse evaluateContact(const ContactLaw& law, double d, double ddot, double& dMax);

}  // namespace legsim
