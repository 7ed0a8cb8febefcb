// The hexahedron loop of FeModel: per material group, blocks of elements go through kinematics
// (frame, strain increment, hourglass forces), one material call per block, then stress forces,
// energies and erosion. No allocation.
#include "substructures/HexKernel.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "substructures/FeLayout.h"
#include "substructures/FeModel.h"

namespace legsim {

namespace {

constexpr int kBlock = 32;  // elements per material call

struct BlockEntry {
  hex::Frame frame;
  double hx[4][3];        // hourglass mode moments h_m . x, m
  double fw[4][3];        // hourglass generalised forces, world axes, N
  double oldStress[6];    // element frame, Pa
  double scale;           // 1 - ramp / N: the elimination ramp
  double volumetricRate;  // tr D, 1/s
};

struct Block {
  BlockEntry entry[kBlock];
  int element[kBlock];
  double strainIncrement[6 * kBlock];
  double plasticWork[kBlock];
  bool failed[kBlock];
};

// Gathers the nodal velocities; velocity gradient L (1/s) and its symmetric part D in the element
// frame (Voigt).
void velocityGradient(const hex::Frame& f, const double* vel, const int* nodes, double vn[8][3],
                      double l[3][3], double* d) {
  for (int i = 0; i < 8; ++i) {
    const double* v = vel + 3 * nodes[i];
    vn[i][0] = v[0], vn[i][1] = v[1], vn[i][2] = v[2];
  }
  const double inv = 1.0 / f.volume;
  for (int a = 0; a < 3; ++a) {
    double l0 = 0, l1 = 0, l2 = 0;
    for (int i = 0; i < 8; ++i)
      l0 += vn[i][a] * f.gx[i], l1 += vn[i][a] * f.gy[i], l2 += vn[i][a] * f.gz[i];
    l[a][0] = inv * l0, l[a][1] = inv * l1, l[a][2] = inv * l2;
  }
  double dm[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) dm[a][b] = 0.5 * (l[a][b] + l[b][a]);
  hex::toFrame(f.r, dm, d);
}

}  // namespace

// Compiled twice: for x86-64-v3 (AVX2, FMA) and the baseline; the loader picks the one the CPU
// runs. Not with clang (the sanitizer job, docs/fuzzing.md): clang 14 emits no dispatcher for a
// member function cloned out of line, and the calls from other files stay undefined at link.
#if defined(__clang__)
#define LEGSIM_X86_64_V3_CLONES
#else
#define LEGSIM_X86_64_V3_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#endif
LEGSIM_X86_64_V3_CLONES FeEnergy FeModel::calcInternalForces(const double* x, const double* v,
                                                             double dt, double time, double* h,
                                                             double* f, ErosionLog* log) const {
  const Layout& lay = *layout_;
  std::fill(f, f + 3 * nodes_, 0.0);
  double* stress[6];
  for (int c = 0; c < 6; ++c) stress[c] = h + lay.stress + c * lay.nE;
  double plasticE = 0.0, hourglassE = 0.0, bulkE = 0.0, erodedE = 0.0;
  Block blk;  // on the stack: ~25 kB
  for (const Group& g : groups_) {
    const MaterialLaw& law = *laws_[g.law];
    const double e = law.youngsModulus(), nu = law.poissonRatio();
    const double mu = 0.5 * e / (1.0 + nu), rho = law.density(), c = law.waveSpeed();
    const int n = static_cast<int>(g.elements.size());
    for (int start = 0; start < n;) {
      // Kinematics and hourglass forces of up to kBlock active elements.
      int count = 0;
      for (; start < n && count < kBlock; ++start) {
        const int el = g.elements[start];
        const double ramp = h[lay.ramp + el];
        if (ramp >= rampSteps_) continue;
        BlockEntry& b = blk.entry[count];
        const int* nodes = mesh_.hexes[el].data();
        if (!hex::makeFrame(x, nodes, b.frame)) {
          // An element inverted inside its elimination ramp is eliminated at once; any other
          // inversion ends the run.
          if (ramp == 0.0)
            throw DivergenceError(time, "hexahedron " + std::to_string(el) + " inverted");
          h[lay.ramp + el] = rampSteps_;
          erodedE += h[lay.work + el];
          continue;
        }
        double* d = blk.strainIncrement + 6 * count;
        double vn[8][3], l[3][3];
        velocityGradient(b.frame, v, nodes, vn, l, d);
        b.volumetricRate = d[0] + d[1] + d[2];
        for (int k = 0; k < 6; ++k) {
          d[k] *= dt;
          b.oldStress[k] = stress[k][el];
          h[lay.strain + k * lay.nE + el] += d[k];
        }
        b.scale = 1.0 - ramp / rampSteps_;
        // Hourglass: rate form of the generalised forces, stored in the element frame.
        double k[4][3], q[4][3], qdot[4][3];
        hex::modeMoments(b.frame, b.hx);
        hex::hourglassVelocities(vn, b.hx, l, qdot);
        hex::hourglassStiffness(b.frame, hourglassScale_ * e, hourglassScale_ * mu, k);
        double work = 0.0;
        for (int m = 0; m < 4; ++m)
          for (int j = 0; j < 3; ++j) {
            const double rate = b.frame.r[0][j] * qdot[m][0] + b.frame.r[1][j] * qdot[m][1] +
                                b.frame.r[2][j] * qdot[m][2];
            double& stored = h[lay.hourglass + (3 * m + j) * lay.nE + el];
            const double old = stored;
            stored += k[m][j] * rate * dt;
            q[m][j] = stored;
            work += 0.5 * (old + stored) * rate * dt;
          }
        hourglassE += b.scale * work;
        hex::modeForcesToWorld(b.frame, q, b.fw);
        blk.element[count++] = el;
      }
      if (count == 0) break;
      StressUpdateBlock su;
      su.count = count;
      su.elements = blk.element;
      su.strainIncrement = blk.strainIncrement;
      su.dt = dt;
      for (int k = 0; k < 6; ++k) su.stress[k] = stress[k];
      su.plasticStrain = h + lay.plastic;
      su.plasticWork = blk.plasticWork;
      su.failed = blk.failed;
      law.updateStress(su);
      // Stress forces, bulk viscosity, energies, erosion.
      for (int i = 0; i < count; ++i) {
        BlockEntry& b = blk.entry[i];
        const int el = blk.element[i];
        const double* d = blk.strainIncrement + 6 * i;
        double sl[6];
        for (int k = 0; k < 6; ++k) sl[k] = stress[k][el];
        double work = 0.0;  // midpoint stress work of the step per volume
        for (int k = 0; k < 6; ++k) work += (k < 3 ? 0.5 : 1.0) * (b.oldStress[k] + sl[k]) * d[k];
        double sw[6], sm[3][3];
        hex::toWorld(b.frame.r, sl, sw);
        if (b.volumetricRate < 0.0) {
          // Bulk viscosity pressure (LS-DYNA theory manual, linear + quadratic).
          // Element length: the mean edge length from the half lengths (cheaper than cbrt(V)).
          const double len = (2.0 / 3.0) * (b.frame.half[0] + b.frame.half[1] + b.frame.half[2]);
          const double qv = rho * len *
                            (bulkQuadratic_ * len * b.volumetricRate * b.volumetricRate -
                             bulkLinear_ * c * b.volumetricRate);
          sw[0] -= qv, sw[1] -= qv, sw[2] -= qv;
          bulkE -= b.scale * qv * b.volumetricRate * b.frame.volume * dt;
        }
        hex::voigtToMatrix(sw, sm);
        hex::subtractHourglassStress(b.frame, b.hx, b.fw, sm);
        double fe[24] = {};
        hex::addNodalForces(b.frame, sm, b.fw, b.scale, fe);
        h[lay.work + el] += b.scale * work * b.frame.volume;
        plasticE += b.scale * blk.plasticWork[i] * b.frame.volume;
        if (advanceElimination(h[lay.ramp + el], h[lay.failTime + el], blk.failed[i], el, false,
                               time, rampSteps_, log))
          erodedE += h[lay.work + el];
        const int* nodes = mesh_.hexes[el].data();
        for (int k = 0; k < 8; ++k) {
          double* fn = f + 3 * nodes[k];
          fn[0] += fe[3 * k], fn[1] += fe[3 * k + 1], fn[2] += fe[3 * k + 2];
        }
      }
    }
  }
  double* glob = h + lay.globals;
  glob[kPlasticEnergy] += plasticE;
  glob[kHourglassEnergy] += hourglassE;
  glob[kBulkEnergy] += bulkE;
  glob[kErodedEnergy] += erodedE;
  if (!bars_.empty()) calcBarForces(x, v, dt, time, h, f, log);
  return energy(h);
}

void FeModel::calcElementForces(int el, const double* x, const double* h, double* fe) const {
  const Layout& lay = *layout_;
  std::fill(fe, fe + 24, 0.0);
  const double ramp = h[lay.ramp + el];
  if (ramp >= rampSteps_) return;
  hex::Frame fr;
  if (!hex::makeFrame(x, mesh_.hexes[el].data(), fr))
    throw DivergenceError(0.0, "hexahedron " + std::to_string(el) + " inverted");
  const double scale = 1.0 - ramp / rampSteps_;
  double hx[4][3], q[4][3], fw[4][3], sl[6], sw[6], sm[3][3];
  hex::modeMoments(fr, hx);
  for (int m = 0; m < 4; ++m)
    for (int j = 0; j < 3; ++j) q[m][j] = h[lay.hourglass + (3 * m + j) * lay.nE + el];
  hex::modeForcesToWorld(fr, q, fw);
  for (int k = 0; k < 6; ++k) sl[k] = h[lay.stress + k * lay.nE + el];
  hex::toWorld(fr.r, sl, sw);
  hex::voigtToMatrix(sw, sm);
  hex::subtractHourglassStress(fr, hx, fw, sm);
  hex::addNodalForces(fr, sm, fw, scale, fe);
}

double FeModel::calcStableTimeStep(const double* x, const double* h) const {
  const Layout& lay = *layout_;
  double dt = 1e30;
  for (const Group& g : groups_) {
    const double c = laws_[g.law]->waveSpeed();
    // Linear bulk viscosity lowers the limit: dt = L / (c (C1 + sqrt(1 + C1^2)))
    // (LS-DYNA theory manual, time step with bulk viscosity; quadratic term needs the rate).
    const double cEff = c * (bulkLinear_ + std::sqrt(1.0 + bulkLinear_ * bulkLinear_));
    for (int el : g.elements) {
      const double ramp = h[lay.ramp + el];
      if (ramp >= rampSteps_) continue;
      hex::Frame fr;
      if (!hex::makeFrame(x, mesh_.hexes[el].data(), fr)) {
        if (ramp > 0.0) continue;  // eliminated at its next force evaluation
        return 0.0;
      }
      // Flanagan & Belytschko 1981's bound of the element's highest frequency, omega^2 =
      // 8 c^2 sum_I |b_I|^2 (b_I = dV/dx_I / V): dt = 2 / omega. On a cube of side L it gives
      // 0.577 L / c; the critical step of a 4 x 1 x 1 bar of cubes is 0.80 L / c (test), so the
      // bound is conservative where LS-DYNA's volume / largest face area (1.0 L / c) is not.
      double sum = 0.0;
      for (int i = 0; i < 8; ++i)
        sum += fr.gx[i] * fr.gx[i] + fr.gy[i] * fr.gy[i] + fr.gz[i] * fr.gz[i];
      const double length = fr.volume / std::sqrt(2.0 * sum);
      // In the elimination ramp the stiffness is scaled by 1 - k / N, the wave speed by its root.
      dt = std::min(dt, length / (cEff * std::sqrt(1.0 - ramp / rampSteps_)));
    }
  }
  for (int b = 0; b < barCount(); ++b) {
    if (h[lay.barRamp + b] >= rampSteps_) continue;
    const BarSpec& s = bars_[b];
    const double* pa = x + 3 * s.nodeA;
    const double* pb = x + 3 * s.nodeB;
    const double l =
        std::sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) +
                  (pa[2] - pb[2]) * (pa[2] - pb[2]));
    // A tension-only bar is stiff only when longer than its slack length: a slack one shortened
    // toward zero length (a flopping ligament chain) must not shrink the step.
    const bool slackFree = s.tensionOnly || s.transitionStrain > 0.0;
    const double length = slackFree ? barRestLength_[b] : std::min(l, barRestLength_[b]);
    dt = std::min(dt, length / std::sqrt(s.youngsModulus / s.density));
  }
  return safety_ * dt;
}

}  // namespace legsim
