#include "muscles/HillMuscle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/Error.h"

namespace legsim {

HillShape HillShape::standard() {
  HillShape s;
  // F_l width: literature.md §1 gives C_sh 0.3-0.5 for most muscles; the middle of the range.
  s.widthCsh = 0.4;
  // F_v: C_mvl = 1.4, the eccentric multiplier of Rajagopal 2016's Millard 2012 curves (within
  // literature.md's 1.3-1.5). C_short = 0.25 (Hill's a/F0, within 0.1-1) gives the isometric slope
  // (1 + C_short) / C_short = 5, Millard's; C_leng follows from the same slope on the eccentric
  // side, (C_mvl - 1) / C_leng = 5: C_leng = 0.08 (within 0.07-0.17). The curve is then smooth at
  // 0.
  s.cShort = 0.25;
  s.cMvl = 1.4;
  s.cLeng = s.cShort * (s.cMvl - 1.0) / (1.0 + s.cShort);
  // Passive element: Thelen 2003 (gait2392's constants, parameters.md §1.4): KshapePassive 4,
  // FmaxMuscleStrain 0.6.
  s.passiveShape = 4.0;
  s.passiveStrain = 0.6;
  // Damper: Rajagopal 2016's fibre damping 0.1 (Millard 2012, normalised by F_max and V_max).
  s.damping = 0.1;
  // Activation: Thelen 2003 time constants of gait2392, 10 ms and 40 ms; bounds 0.005-1 (the
  // resting in-vivo level of literature.md §1).
  s.tauActivation = 0.010;
  s.tauDeactivation = 0.040;
  s.minActivation = 0.005;
  return s;
}

double ExcitationProfile::at(double t) const {
  if (time.empty()) return 0.0;
  if (t <= time.front()) return excitation.front();
  if (t >= time.back()) return excitation.back();
  size_t i = std::upper_bound(time.begin(), time.end(), t) - time.begin();
  double u = (t - time[i - 1]) / (time[i] - time[i - 1]);
  return excitation[i - 1] + u * (excitation[i] - excitation[i - 1]);
}

double forceLength(double l, double c) {
  double x = (l - 1.0) / c;
  return std::exp(-x * x);
}

double forceVelocity(double v, const HillShape& s) {
  if (v <= -1.0) return 0.0;
  if (v <= 0.0) return s.cShort * (1.0 + v) / (s.cShort - v);
  return (s.cLeng + s.cMvl * v) / (s.cLeng + v);
}

double passiveForce(double l, const HillShape& s) {
  if (l <= 1.0) return 0.0;
  double k = s.passiveShape, e0 = s.passiveStrain;
  return (std::exp(k * (l - 1.0) / e0) - 1.0) / (std::exp(k) - 1.0);
}

double passiveEnergy(double l, const HillShape& s) {
  if (l <= 1.0) return 0.0;
  double k = s.passiveShape, e0 = s.passiveStrain;
  return ((e0 / k) * (std::exp(k * (l - 1.0) / e0) - 1.0) - (l - 1.0)) / (std::exp(k) - 1.0);
}

double wintersMaxVelocity(double restingFibreLength, double fastFibreFraction) {
  return (2.0 + 8.0 * fastFibreFraction) * restingFibreLength;
}

HillMuscle::HillMuscle(HillMuscleParams p) : ForceElement(p.name), p_(std::move(p)) {
  LEGSIM_ASSERT(p_.maxForce > 0 && p_.optimalLength > 0 && p_.maxVelocity > 0,
                "muscle " + p_.name + ": F_max, l_opt and V_max must be positive");
  LEGSIM_ASSERT(p_.profile.time.size() == p_.profile.excitation.size(),
                "muscle " + p_.name + ": excitation profile needs one value per time");
}

void HillMuscle::fibreGeometry(double pathLength, double& fibre, double& cosAlpha) const {
  double along = std::max(pathLength - p_.tendonSlackLength, 1e-6);
  double thickness = p_.optimalLength * std::sin(p_.pennation);
  fibre = std::hypot(along, thickness);
  cosAlpha = along / fibre;
}

double HillMuscle::excitation(double t, const double* h) const {
  double u = p_.profile.time.empty() ? p_.initialActivation : p_.profile.at(t);
  if (p_.reflex.enabled && h[1] >= 0.0 && t >= h[1] + p_.reflex.delay)
    u = std::max(u, p_.reflex.excitation);
  return std::clamp(u, p_.shape.minActivation, 1.0);
}

void HillMuscle::initHistory(const RigidSystem& sys, double* h) const {
  double fibre = 0.0, cosAlpha = 0.0;
  fibreGeometry(p_.path.length(sys), fibre, cosAlpha);
  h[0] = fibre;
  h[1] = -1.0;
  h[2] = 0.0;
  h[3] = fibre / p_.optimalLength;
  h[4] = std::clamp(p_.initialActivation, p_.shape.minActivation, 1.0);
  h[5] = h[4];
}

void HillMuscle::initState(const RigidSystem&, const double* h, double* y) const { y[0] = h[4]; }

void HillMuscle::stateDerivative(double, const double* y, const double* h, double* ydot) const {
  // The excitation is held over the rigid step (lock-step coupling): the value apply() evaluated at
  // the step's start, so profile breaks and the reflex onset fall on step boundaries and the
  // right-hand side is smooth inside each step.
  double a = y[0], u = h[5];
  double tau =
      u > a ? p_.shape.tauActivation * (0.5 + 1.5 * a) : p_.shape.tauDeactivation / (0.5 + 1.5 * a);
  ydot[0] = (u - a) / tau;
}

EnergyReport HillMuscle::apply(RigidSystem& sys, double* h, const StepContext& ctx) const {
  double l = 0.0, ldot = 0.0;
  p_.path.lengthAndSpeed(sys, l, ldot);
  double fibre = 0.0, cosAlpha = 0.0;
  fibreGeometry(l, fibre, cosAlpha);
  double vFibre = ldot * cosAlpha;  // d(l_fibre)/dt for a rigid tendon and constant thickness
  double a = ctx.state ? ctx.state[0] : h[4];
  const HillShape& s = p_.shape;
  double lNorm = fibre / p_.optimalLength, vNorm = vFibre / p_.maxVelocity;
  double fCE = a * forceLength(lNorm, s.widthCsh) * forceVelocity(vNorm, s) * p_.maxForce;
  double fPE = passiveForce(lNorm, s) * p_.maxForce;
  double fDE = s.damping * vNorm * p_.maxForce;
  double fibreForce = std::max(0.0, fCE + fPE + fDE);  // a muscle only pulls
  double tension = fibreForce * cosAlpha;
  p_.path.applyTension(sys, tension);

  // Reflex: the first time the fibre is stretched beyond the threshold.
  if (p_.reflex.enabled && h[1] < 0.0 && (fibre - h[0]) / h[0] > p_.reflex.thresholdStrain)
    h[1] = ctx.t;
  h[2] = tension;
  h[3] = lNorm;
  h[4] = a;
  h[5] = excitation(ctx.t, h);

  EnergyReport r;
  r.stored = passiveEnergy(lNorm, s) * p_.maxForce * p_.optimalLength;
  r.dissipationPower = (fibreForce - fCE - fPE) * vFibre;  // damper, or the cut-off at zero
  r.inputPower = -fCE * vFibre;                            // the contractile element's work
  return r;
}

void HillMuscle::listChannels(std::vector<ChannelSpec>& out) const {
  out.push_back({name() + ".force", "N"});
  out.push_back({name() + ".fibre_length", "1"});
  out.push_back({name() + ".activation", "1"});
}

void HillMuscle::sampleChannels(const double* h, double* out) const {
  out[0] = h[2];
  out[1] = h[3];
  out[2] = h[4];
}

void HillMuscle::listEvents(const double* h, std::vector<ElementEvent>& out) const {
  if (h[1] >= 0.0)
    out.push_back({name(), "stretch reflex triggered", h[1], ElementEvent::Kind::Reflex});
}

}  // namespace legsim
