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
  // Written so that a NaN time (or NaN table times) falls on the first value: upper_bound would
  // otherwise return the first entry and index before it.
  if (!(t > time.front())) return excitation.front();
  if (!(t < time.back())) return excitation.back();
  size_t i = std::upper_bound(time.begin(), time.end(), t) - time.begin();
  if (i == 0 || i >= time.size()) return excitation.front();  // unordered (NaN) table times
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

// Thelen 2003 eq. 6: an exponential toe up to 0.609 e_0 (F_T = 0.33 F_max there), then linear with
// slope 1.712 / e_0, so that F_T = F_max near e_0.
double tendonForce(double e, double e0) {
  if (e <= 0.0) return 0.0;
  const double kToe = 3.0, fToe = 0.33, eToe = 0.609 * e0, kLin = 1.712 / e0;
  if (e <= eToe) return fToe / (std::exp(kToe) - 1.0) * (std::exp(kToe * e / eToe) - 1.0);
  return kLin * (e - eToe) + fToe;
}

double tendonEnergy(double e, double e0) {
  if (e <= 0.0) return 0.0;
  const double kToe = 3.0, fToe = 0.33, eToe = 0.609 * e0, kLin = 1.712 / e0;
  auto toe = [&](double x) {
    return fToe / (std::exp(kToe) - 1.0) * ((eToe / kToe) * (std::exp(kToe * x / eToe) - 1.0) - x);
  };
  if (e <= eToe) return toe(e);
  double d = e - eToe;
  return toe(eToe) + fToe * d + 0.5 * kLin * d * d;
}

double wintersMaxVelocity(double restingFibreLength, double fastFibreFraction) {
  return (2.0 + 8.0 * fastFibreFraction) * restingFibreLength;
}

HillMuscle::HillMuscle(HillMuscleParams p) : ForceElement(p.name), p_(std::move(p)) {
  LEGSIM_ASSERT(!p_.compliantTendon || p_.tendonSlackLength > 0,
                "muscle " + p_.name + ": a compliant tendon needs a tendon slack length");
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
  if (h[9] >= 0.0 && t >= h[9]) return p_.shape.minActivation;  // released
  double u = p_.profile.time.empty() ? p_.initialActivation : p_.profile.at(t);
  if (p_.reflex.enabled && h[1] >= 0.0 && t >= h[1] + p_.reflex.delay)
    u = std::max(u, p_.reflex.excitation);
  return std::clamp(u, p_.shape.minActivation, 1.0);
}

double HillMuscle::cosPennation(double fibre) const {
  double s = p_.optimalLength * std::sin(p_.pennation) / fibre;
  return std::sqrt(std::max(0.0, 1.0 - s * s));
}

double HillMuscle::fibreVelocity(double pathLength, double fibre, double a) const {
  const HillShape& s = p_.shape;
  double cosAlpha = cosPennation(fibre);
  double tendonLength = pathLength - fibre * cosAlpha;
  double fT = tendonForce(tendonLength / p_.tendonSlackLength - 1.0, p_.tendonStrainAtMaxForce) *
              p_.maxForce;
  double l = fibre / p_.optimalLength;
  double target = fT / std::max(cosAlpha, 1e-3) - passiveForce(l, s) * p_.maxForce;
  double active = a * forceLength(l, s.widthCsh) * p_.maxForce;
  // g(v) = active F_v(v) + damping v - target rises with v (strictly, thanks to the damper):
  // Newton's method kept inside a bracket that bisection shrinks when a step leaves it.
  const double vm = p_.maxVelocity, c = s.damping * p_.maxForce / vm;
  auto g = [&](double v) { return active * forceVelocity(v / vm, s) + c * v - target; };
  auto slope = [&](double v) {
    double x = v / vm, d = 0.0;
    if (x > -1.0 && x <= 0.0) d = s.cShort * (s.cShort + 1.0) / ((s.cShort - x) * (s.cShort - x));
    if (x > 0.0) d = s.cLeng * (s.cMvl - 1.0) / ((s.cLeng + x) * (s.cLeng + x));
    return active * d / vm + c;
  };
  double lo = -vm, hi = vm;
  while (g(lo) > 0.0) lo *= 2.0;
  while (g(hi) < 0.0) hi *= 2.0;
  double v = 0.0;
  for (int i = 0; i < 60; ++i) {
    double gv = g(v);
    (gv > 0.0 ? hi : lo) = v;
    double next = v - gv / slope(v);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - v) < 1e-12 * vm) return next;
    v = next;
  }
  return v;
}

double HillMuscle::equilibriumFibreLength(double pathLength, double a) const {
  // At rest (v = 0): tendon force = (A F_l + F_PE) F_max cos(alpha); the excess of the tendon force
  // falls as the fibre lengthens (the tendon shortens), so bisect on the fibre length.
  const HillShape& s = p_.shape;
  double thickness = p_.optimalLength * std::sin(p_.pennation);
  auto excess = [&](double fibre) {
    double cosAlpha = cosPennation(fibre);
    double fT = tendonForce((pathLength - fibre * cosAlpha) / p_.tendonSlackLength - 1.0,
                            p_.tendonStrainAtMaxForce);
    double l = fibre / p_.optimalLength;
    return fT - (a * forceLength(l, s.widthCsh) + passiveForce(l, s)) * cosAlpha;
  };
  double lo = thickness + 1e-6 * p_.optimalLength, hi = 3.0 * p_.optimalLength;
  if (excess(lo) <= 0.0) return lo;
  if (excess(hi) >= 0.0) return hi;
  for (int i = 0; i < 80; ++i) {
    double mid = 0.5 * (lo + hi);
    (excess(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double HillMuscle::staticTension(double pathLength, double activation) const {
  double a = std::clamp(activation, p_.shape.minActivation, 1.0);
  double fibre = 0.0, cosAlpha = 0.0;
  if (p_.compliantTendon) {
    fibre = equilibriumFibreLength(pathLength, a);
    cosAlpha = cosPennation(fibre);
  } else {
    fibreGeometry(pathLength, fibre, cosAlpha);
  }
  double l = fibre / p_.optimalLength;
  return p_.maxForce * (a * forceLength(l, p_.shape.widthCsh) + passiveForce(l, p_.shape)) *
         cosAlpha;
}

void HillMuscle::initHistory(const RigidSystem& sys, double* h) const {
  double pathLength = 0.0, speed = 0.0;
  p_.path.lengthAndSpeed(sys, pathLength, speed);
  double a = std::clamp(p_.initialActivation, p_.shape.minActivation, 1.0);
  double fibre = 0.0, cosAlpha = 0.0;
  if (p_.compliantTendon)
    fibre = equilibriumFibreLength(pathLength, a);
  else
    fibreGeometry(pathLength, fibre, cosAlpha);
  h[0] = fibre;
  h[1] = -1.0;
  h[2] = 0.0;
  h[3] = fibre / p_.optimalLength;
  h[4] = a;
  h[5] = a;
  h[6] = pathLength;
  h[7] = speed;
  h[8] = 0.0;
  h[9] = -1.0;
}

void HillMuscle::initState(const RigidSystem&, const double* h, double* y) const {
  y[0] = h[4];
  if (p_.compliantTendon) y[1] = h[0];
}

void HillMuscle::stateDerivative(double t, const double* y, const double* h, double* ydot) const {
  // The excitation is held over the rigid step (lock-step coupling): the value apply() evaluated at
  // the step's start, so profile breaks and the reflex onset fall on step boundaries and the
  // right-hand side is smooth inside each step.
  double a = y[0], u = h[5];
  double tau =
      u > a ? p_.shape.tauActivation * (0.5 + 1.5 * a) : p_.shape.tauDeactivation / (0.5 + 1.5 * a);
  ydot[0] = (u - a) / tau;
  if (p_.compliantTendon) {
    // The path length moves on with the speed it had at the step's start (lock-step).
    double pathLength = h[6] + h[7] * (t - h[8]);
    ydot[1] = fibreVelocity(pathLength, y[1], a);
  }
}

EnergyReport HillMuscle::apply(RigidSystem& sys, double* h, const StepContext& ctx) const {
  double l = 0.0, ldot = 0.0;
  p_.path.lengthAndSpeed(sys, l, ldot);
  h[6] = l;
  h[7] = ldot;
  h[8] = ctx.t;
  if (p_.compliantTendon) return applyCompliant(sys, h, ctx, l);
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

  record(h, ctx.t, fibre, tension, a);

  EnergyReport r;
  r.stored = passiveEnergy(lNorm, s) * p_.maxForce * p_.optimalLength;
  r.dissipationPower = (fibreForce - fCE - fPE) * vFibre;  // damper, or the cut-off at zero
  r.inputPower = -fCE * vFibre;                            // the contractile element's work
  return r;
}

void HillMuscle::record(double* h, double t, double fibre, double tension, double a) const {
  // Reflex: the first time the fibre is stretched beyond the threshold.
  if (p_.reflex.enabled && h[1] < 0.0 && (fibre - h[0]) / h[0] > p_.reflex.thresholdStrain)
    h[1] = t;
  h[2] = tension;
  h[3] = fibre / p_.optimalLength;
  h[4] = a;
  h[5] = excitation(t, h);  // held over the step by stateDerivative
}

EnergyReport HillMuscle::applyCompliant(RigidSystem& sys, double* h, const StepContext& ctx,
                                        double pathLength) const {
  const HillShape& s = p_.shape;
  double a = ctx.state ? ctx.state[0] : h[4];
  double fibre = ctx.state ? ctx.state[1] : h[0];
  double cosAlpha = cosPennation(fibre);
  double strain = (pathLength - fibre * cosAlpha) / p_.tendonSlackLength - 1.0;
  double tension = tendonForce(strain, p_.tendonStrainAtMaxForce) * p_.maxForce;
  p_.path.applyTension(sys, tension);
  // The fibre's velocity and forces in the equilibrium the continuous state follows.
  double v = fibreVelocity(pathLength, fibre, a), lNorm = fibre / p_.optimalLength;
  double fCE =
      a * forceLength(lNorm, s.widthCsh) * forceVelocity(v / p_.maxVelocity, s) * p_.maxForce;
  double fDE = s.damping * p_.maxForce * v / p_.maxVelocity;
  record(h, ctx.t, fibre, tension, a);
  EnergyReport r;
  r.stored = tendonEnergy(strain, p_.tendonStrainAtMaxForce) * p_.maxForce * p_.tendonSlackLength +
             passiveEnergy(lNorm, s) * p_.maxForce * p_.optimalLength;
  r.dissipationPower = fDE * v;
  r.inputPower = -fCE * v;
  return r;
}

void HillMuscle::listChannels(std::vector<ChannelSpec>& out) const {
  out.push_back({name() + ".force", "N"});
  out.push_back({name() + ".fibre_length", "1"});
  out.push_back({name() + ".activation", "1"});
  out.push_back({name() + ".length", "m"});  // musculotendon path length
}

void HillMuscle::sampleChannels(const double* h, double* out) const {
  out[0] = h[2];
  out[1] = h[3];
  out[2] = h[4];
  out[3] = h[6];
}

void HillMuscle::release(double* h, double t) const {
  if (h[9] < 0.0) h[9] = t;
}

void HillMuscle::listEvents(const double* h, std::vector<ElementEvent>& out) const {
  if (h[1] >= 0.0)
    out.push_back({name(), "stretch reflex triggered", h[1], ElementEvent::Kind::Reflex});
  if (h[9] >= 0.0)
    out.push_back({name(), "activation released", h[9], ElementEvent::Kind::Release});
}

}  // namespace legsim
