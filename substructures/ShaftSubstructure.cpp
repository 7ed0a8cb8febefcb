#include "substructures/ShaftSubstructure.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/Error.h"
#include "core/Model.h"
#include "substructures/RigidMotion.h"

namespace legsim {

// Offsets into the element's history (doubles).
struct ShaftSubstructure::Layout {
  static constexpr int kActive = 0;       // 1 inside the window
  static constexpr int kDone = 1;         // 1 once switched out
  static constexpr int kStableStep = 2;   // s, of this rigid step
  static constexpr int kAccumTime = 3;    // s of tie reaction accumulated in this step
  static constexpr int kAccum = 4;        // 12: integral of F, T on the proximal then distal body
  static constexpr int kTie = 16;         // 12: their mean over the last step (N, N*m)
  static constexpr int kTieNow = 28;      // 12: at the current substep
  static constexpr int kEpiLoad = 40;     // 12: other elements' F, T (about the CoM) + gravity
  static constexpr int kSwitchLoss = 52;  // J lost at switch-out (deformation, relative motion)
  static constexpr int kSubsteps = 53;    // FE substeps taken in all
  static constexpr int kMaxVonMises = 54, kMaxPlastic = 55, kEroded = 56;  // of the last step
  static constexpr int kStored = 57;        // J, at the last step start
  static constexpr int kCouplingWork = 58;  // J: the shaft loads' work on the nodes less on the
                                            // shadow, since switch-in
  static constexpr int kSections = 59;      // 2 per output section: axial force, bending moment
  int tieInertia = 0;                       // 13 per epiphysis: mass, CoM (body frame), I_Com
                                            // (rows): lent mass leaves it (MassLending.h)
  int slider = 0;     // 12: the slider's constraint impulse (force, torque about the piece's CoM)
                      // summed over this step's kicks, then its mean force and torque over the step
  int tiedLocal = 0;  // 3 per tied node: from its body's CoM, body axes
  int fInt = 0, fExt = 0;  // 3 per node, N
  int fe = 0;              // the FE model's history
  int size = 0;
};

namespace {

Vec3 vec(const double* p) { return {p[0], p[1], p[2]}; }
void put(double* p, const Vec3& v) { p[0] = v.x(), p[1] = v.y(), p[2] = v.z(); }

// An epiphysis in the fast state: CoM position, orientation (w x y z), CoM velocity, angular
// momentum about the CoM (world axes); 13 doubles.
struct RigidPart {
  Vec3 c, v, L;
  Quat q;
  static RigidPart read(const double* p) {
    return {vec(p), vec(p + 7), vec(p + 10), Quat(p[3], p[4], p[5], p[6])};
  }
  void write(double* p) const {
    put(p, c);
    p[3] = q.w(), p[4] = q.x(), p[5] = q.y(), p[6] = q.z();
    put(p + 7, v);
    put(p + 10, L);
  }
  Mat3 inertiaWorld(const BodyInertia& in) const {
    Mat3 R = q.toRotationMatrix();
    return R * in.I_Com * R.transpose();
  }
  Vec3 omega(const BodyInertia& in) const { return inertiaWorld(in).ldlt().solve(L); }
};

}  // namespace

ShaftSubstructure::ShaftSubstructure(ShaftSubstructureSpec spec)
    : Substructure(spec.name), spec_(std::move(spec)), layout_(std::make_unique<Layout>()) {
  const FeModel& fe = *spec_.fe;
  const int n = fe.nodeCount();
  LEGSIM_ASSERT(static_cast<int>(spec_.nodeMass.size()) == n, "node mass per node");
  bodies_ = {spec_.shaft, spec_.proximal, spec_.distal};
  fixtures_ = {spec_.upperFixture, spec_.lowerFixture};
  if (spec_.slider.fixture >= 0) fixtures_.push_back(spec_.slider.fixture);  // kSliderFixture
  const auto& sets = fe.mesh().nodeSets;
  ties_ = {{spec_.proximal, sets.at("proximal")}, {spec_.distal, sets.at("distal")}};
  free_.assign(n, 1);
  int tied = 0;
  for (const Tie& t : ties_)
    for (int i : t.nodes) free_[i] = 0, ++tied;
  const auto& X = fe.referencePositions();
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  for (int i : ties_[0].nodes) a += vec(&X[3 * i]);
  for (int i : ties_[1].nodes) b += vec(&X[3 * i]);
  a /= static_cast<double>(ties_[0].nodes.size());
  b /= static_cast<double>(ties_[1].nodes.size());
  axis_B_ = (b - a).normalized();
  for (int i = 0; i < n; ++i) {
    LEGSIM_ASSERT(free_[i] || spec_.nodeMass[i] == 0.0, "tied nodes carry no mass of their own");
    freeMass_ += spec_.nodeMass[i];
  }
  rings_ = std::make_unique<NodeRingCoupling>(fe, free_, axis_B_, name());
  const ShaftSectionsSpec& sec = spec_.sections;
  Vec3 axis = sec.p_bottom - sec.p_top;
  for (int k = 1; k + 1 < sec.count; ++k) {
    double f = sec.from + (sec.to - sec.from) * k / (sec.count - 1);
    sections_.emplace_back(fe, sec.p_top + f * axis, axis);
  }

  Layout& L = *layout_;
  L.tieInertia = Layout::kSections + 2 * std::max(0, spec_.sections.count);
  L.slider = L.tieInertia + kInertiaDoubles * kTies;
  L.tiedLocal = L.slider + 12;
  L.fInt = L.tiedLocal + 3 * tied;
  L.fExt = L.fInt + 3 * n;
  L.fe = L.fExt + 3 * n;
  L.size = L.fe + fe.historySize();
}

ShaftSubstructure::~ShaftSubstructure() = default;

BodyInertia ShaftSubstructure::tieInertia(const double* history, int k) const {
  return readInertia(history + layout_->tieInertia + kInertiaDoubles * k);
}

double ShaftSubstructure::tieMass(const double* history, int k) const {
  return history[layout_->tieInertia + kInertiaDoubles * k];  // the first of readInertia's doubles
}

void ShaftSubstructure::setTieInertia(double* history, int k, const BodyInertia& in) const {
  writeInertia(history + layout_->tieInertia + kInertiaDoubles * k, in);
}

double* ShaftSubstructure::part(double* y, int k) const { return y + 6 * nodeCount() + 13 * k; }
const double* ShaftSubstructure::part(const double* y, int k) const {
  return y + 6 * nodeCount() + 13 * k;
}

const double* ShaftSubstructure::feHistory(const double* history) const {
  return history + layout_->fe;
}

int ShaftSubstructure::historySize() const { return layout_->size; }

void ShaftSubstructure::initHistory(const RigidSystem& sys, double* history) const {
  std::fill_n(history, layout_->size, 0.0);
  for (int k = 0; k < kTies; ++k) setTieInertia(history, k, sys.inertia(ties_[k].body));
  spec_.fe->initHistory(history + layout_->fe);
}

bool ShaftSubstructure::isActive(const double* history) const {
  return history[Layout::kActive] != 0.0;
}

bool ShaftSubstructure::wantsSwitchIn(double t, const RigidSystem&, const double* history) const {
  return history[Layout::kDone] == 0.0 && t >= spec_.window.start && t < spec_.window.end;
}

bool ShaftSubstructure::wantsSwitchOut(double t, const RigidSystem&, const double*) const {
  return t >= spec_.window.end;
}

void ShaftSubstructure::initState(const RigidSystem& sys, const double* history, double* y) const {
  std::vector<double> scratch(layout_->size);
  std::copy_n(history, layout_->size, scratch.data());
  switchIn(0.0, sys, scratch.data(), y);  // a consistent state; the window has not begun
}

void ShaftSubstructure::switchIn(double t, const RigidSystem& sys, double* history,
                                 double* y) const {
  const int n = nodeCount();
  const auto& X = spec_.fe->referencePositions();
  double* x = y;
  double* v = y + 3 * n;
  // The nodes take the rigid motion of the shaft: v + w x r (design.md §3).
  for (int i = 0; i < n; ++i) {
    put(x + 3 * i, sys.pointWorld(spec_.shaft, vec(&X[3 * i])));
    put(v + 3 * i, sys.pointVelocity(spec_.shaft, vec(&X[3 * i])));
  }
  // The epiphyses take their rigid state; tied nodes are fixed in them where they are now.
  double* local = history + layout_->tiedLocal;
  for (int k = 0; k < kTies; ++k) {
    int body = ties_[k].body;
    // What the body has now: less the mass it lent before the window (the knee fibres' nodes).
    setTieInertia(history, k, sys.inertia(body));
    const BodyInertia in = sys.inertia(body);
    RigidPart r;
    r.c = sys.comPosition(body);
    r.q = Quat(sys.R_WB(body));
    r.v = sys.comVelocity(body);
    r.L = r.inertiaWorld(in) * sys.angularVelocity(body);
    r.write(part(y, k));
    Mat3 R = sys.R_WB(body);
    for (int i : ties_[k].nodes) {
      put(local, R.transpose() * (vec(x + 3 * i) - r.c));
      local += 3;
    }
  }
  moveTiedNodes(y, history, x, v);
  history[Layout::kActive] = 1.0;
  std::fill_n(history + Layout::kAccum, 48, 0.0);  // accumulators, tie and epiphysis loads
  std::fill_n(history + layout_->slider, 12, 0.0);
  history[Layout::kAccumTime] = 0.0;
  // Internal forces of the unstressed mesh at its starting configuration.
  spec_.fe->calcInternalForces(x, v, 0.0, t, history + layout_->fe, history + layout_->fInt);
  sumTieReaction(y, history);
}

void ShaftSubstructure::fitRigidMotion(const double* y, RigidBodyState& out,
                                       const std::vector<double>& mass) const {
  // Best-fit rigid motion of the nodes weighted by `mass` (Kabsch): x ~ R X + p, and the rigid
  // velocity with their linear and angular momentum (tied nodes have zero mass here). With the
  // free nodes' masses it is the shaft body's motion with the mesh's momentum.
  const int n = nodeCount();
  const auto& X = spec_.fe->referencePositions();
  const double* x = y;
  double M = 0.0;
  Vec3 c = Vec3::Zero(), C = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    M += mass[i];
    c += mass[i] * vec(x + 3 * i), C += mass[i] * vec(&X[3 * i]);
  }
  c /= M, C /= M;
  Mat3 H = Mat3::Zero(), I_B = Mat3::Zero();
  for (int i = 0; i < n; ++i) {
    Vec3 r = vec(&X[3 * i]) - C;
    H += mass[i] * r * (vec(x + 3 * i) - c).transpose();
    I_B += mass[i] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  MeshMomentum h = calcMomentum(mass, x, velocities(y), c);
  Eigen::JacobiSVD<Mat3> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 D = Mat3::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  out.R_WB = svd.matrixV() * D * svd.matrixU().transpose();
  out.p_WB = c - out.R_WB * C;
  out.w_WB = (out.R_WB * I_B * out.R_WB.transpose()).ldlt().solve(h.angular);
  // The velocity of the shaft body's centre of mass (the free nodes' centroid) in that motion.
  out.v_WCom = h.linear / M + out.w_WB.cross(out.R_WB * (spec_.inertia.p_BCom - C));
}

void ShaftSubstructure::fitShadow(const double* y, const double* history,
                                  RigidBodyState& out) const {
  // The shadow follows the nodes that still have an intact element: nodes flying free after a
  // fracture would drag its pose (0.15 kg of them flying at up to 17 m/s in the frontal A0 case,
  // docs/fe.md "After a fracture").
  std::vector<char> intact;
  spec_.fe->markIntactNodes(history + layout_->fe, intact);
  std::vector<double> mass(spec_.nodeMass);
  double kept = 0.0;
  for (int i = 0; i < nodeCount(); ++i) kept += mass[i] *= intact[i];
  // A shaft with less than half its mass intact has no part that stands for it: all nodes then.
  fitRigidMotion(y, out, kept > 0.5 * freeMass_ ? mass : spec_.nodeMass);
}

void ShaftSubstructure::calcRigidReference(const double* y, double* out) const {
  RigidBodyState fit;
  fitRigidMotion(y, fit, spec_.nodeMass);
  const auto& X = spec_.fe->referencePositions();
  for (int i = 0; i < nodeCount(); ++i) put(out + 3 * i, fit.R_WB * vec(&X[3 * i]) + fit.p_WB);
}

RigidBodyState ShaftSubstructure::epiphysisState(const double* y, const double* history,
                                                 int k) const {
  const BodyInertia in = tieInertia(history, k);
  RigidPart r = RigidPart::read(part(y, k));
  RigidBodyState s;
  s.R_WB = r.q.toRotationMatrix();
  s.p_WB = r.c - s.R_WB * in.p_BCom;
  s.v_WCom = r.v;
  s.w_WB = r.omega(in);
  return s;
}

std::vector<RigidBodyState> ShaftSubstructure::switchOut(double, const RigidSystem&,
                                                         double* history, const double* y) const {
  std::vector<RigidBodyState> out(3);
  fitRigidMotion(y, out[0], spec_.nodeMass);
  out[1] = epiphysisState(y, history, 0);
  out[2] = epiphysisState(y, history, 1);
  // What rigid bodies cannot hold (strain energy, the nodes' motion relative to the fit) is lost
  // at the switch: booked as dissipated so the balance stays closed.
  double rigid = 0.0;
  const BodyInertia inertia[] = {spec_.inertia, tieInertia(history, 0), tieInertia(history, 1)};
  for (int b = 0; b < 3; ++b) {
    const BodyInertia& in = inertia[b];
    Vec3 w_B = out[b].R_WB.transpose() * out[b].w_WB;
    rigid += 0.5 * in.mass * out[b].v_WCom.squaredNorm() + 0.5 * w_B.dot(in.I_Com * w_B) -
             in.mass * spec_.gravity.dot(out[b].p_WB + out[b].R_WB * in.p_BCom);
  }
  history[Layout::kSwitchLoss] += storedEnergy(y, history) - rigid;
  history[Layout::kActive] = 0.0;
  history[Layout::kDone] = 1.0;
  return out;
}

void ShaftSubstructure::moveTiedNodes(const double* y, const double* history, double* x, double* v,
                                      bool positions) const {
  // Positions too only after a drift: a kick changes the epiphyses' velocities alone.
  const double* local = history + layout_->tiedLocal;
  for (int k = 0; k < kTies; ++k) {
    RigidPart r = RigidPart::read(part(y, k));
    Vec3 w = r.omega(tieInertia(history, k));
    for (int i : ties_[k].nodes) {
      Vec3 arm = positions ? Vec3(r.q * vec(local)) : Vec3(vec(x + 3 * i) - r.c);
      if (positions) put(x + 3 * i, r.c + arm);
      put(v + 3 * i, r.v + w.cross(arm));
      local += 3;
    }
  }
}

void ShaftSubstructure::sumTieReaction(const double* y, double* history) const {
  // The mesh pulls its tied nodes, and so their bodies, with -f_int.
  const double* fInt = history + layout_->fInt;
  for (int k = 0; k < kTies; ++k) {
    Vec3 c = vec(part(y, k));
    Vec3 F = Vec3::Zero(), T = Vec3::Zero();
    for (int i : ties_[k].nodes) {
      Vec3 f = -vec(fInt + 3 * i);
      F += f;
      T += (vec(y + 3 * i) - c).cross(f);
    }
    put(history + Layout::kTieNow + 6 * k, F);
    put(history + Layout::kTieNow + 6 * k + 3, T);
  }
}

void ShaftSubstructure::kick(double dt, double* y, double* history) const {
  // Half a substep's impulse on the free nodes and the epiphyses.
  const int n = nodeCount();
  double* v = y + 3 * n;
  const double* fInt = history + layout_->fInt;
  const double* fExt = history + layout_->fExt;
  for (int i = 0; i < n; ++i) {
    if (!free_[i]) continue;
    double k = 0.5 * dt / spec_.nodeMass[i];
    for (int d = 0; d < 3; ++d) v[3 * i + d] += k * (fExt[3 * i + d] - fInt[3 * i + d]);
  }
  for (int k = 0; k < kTies; ++k) {
    const double* tie = history + Layout::kTieNow + 6 * k;
    const double* load = history + Layout::kEpiLoad + 6 * k;
    RigidPart r = RigidPart::read(part(y, k));
    r.v += 0.5 * dt * (vec(tie) + vec(load)) / tieMass(history, k);
    r.L += 0.5 * dt * (vec(tie + 3) + vec(load + 3));
    r.write(part(y, k));
    if (k == spec_.slider.tie) holdOnSlider(part(y, k), tieMass(history, k), history);
  }
}

void ShaftSubstructure::drift(double dt, double* y, const double* history) const {
  const int n = nodeCount();
  double* x = y;
  const double* v = y + 3 * n;
  for (int i = 0; i < n; ++i)
    if (free_[i])
      for (int d = 0; d < 3; ++d) x[3 * i + d] += dt * v[3 * i + d];
  for (int k = 0; k < kTies; ++k) {
    RigidPart r = RigidPart::read(part(y, k));
    r.c += dt * r.v;
    Vec3 w = r.omega(tieInertia(history, k));
    double angle = w.norm() * dt;
    if (angle > 0.0) r.q = (Quat(Eigen::AngleAxisd(angle, w.normalized())) * r.q).normalized();
    r.write(part(y, k));
  }
}

void ShaftSubstructure::evolveFast(double t0, double t1, double* y, double* history,
                                   const RigidSystem& sys) const {
  if (!isActive(history)) return;
  const FeModel& fe = *spec_.fe;
  const int n = nodeCount();
  double* x = y;
  double* v = y + 3 * n;
  double* feHist = history + layout_->fe;
  if (history[Layout::kAccumTime] == 0.0) {
    // First piece of this rigid step: the loads of the other elements (held over the step) and
    // the stable step.
    double* fExt = history + layout_->fExt;
    // Gravity and the uniform field of a crash pulse (RigidSystem::fieldAcceleration) act on
    // every node and tied part through its own mass, a node without elements included.
    const Vec3 g = spec_.gravity + sys.fieldAcceleration();
    for (int i = 0; i < n; ++i) put(fExt + 3 * i, spec_.nodeMass[i] * g);
    // Only nodes with intact elements take the shaft's loads: a node whose elements have all
    // failed keeps its mass and flies free (docs/fe.md, "After a fracture").
    std::vector<char> intact;
    fe.markIntactNodes(feHist, intact);
    rings_->spread(sys, spec_.shaft, x, intact, t0, fExt);
    history[Layout::kCouplingWork] -= shadowWork(sys);
    for (int k = 0; k < kTies; ++k) {
      int body = ties_[k].body;
      Vec3 c = vec(part(y, k));
      Vec3 F = tieMass(history, k) * g, T = Vec3::Zero();
      for (const auto& load : sys.forceLog(body)->forces) {
        if (load.couple) {
          T += load.f_W;
          continue;
        }
        F += load.f_W;
        T += (load.p_W - c).cross(load.f_W);
      }
      put(history + Layout::kEpiLoad + 6 * k, F);
      put(history + Layout::kEpiLoad + 6 * k + 3, T);
    }
    history[Layout::kStableStep] = fe.calcStableTimeStep(x, feHist);
  }
  const int steps =
      std::max(1, static_cast<int>(std::ceil((t1 - t0) / history[Layout::kStableStep])));
  const double dt = (t1 - t0) / steps;
  for (int s = 0; s < steps; ++s) {
    // Velocity Verlet (central differences; internal forces at the half-step velocity).
    kick(dt, y, history);
    history[Layout::kCouplingWork] += dt * loadPower(y, history);
    drift(dt, y, history);
    moveTiedNodes(y, history, x, v);
    fe.calcInternalForces(x, v, dt, t0 + (s + 1) * dt, feHist, history + layout_->fInt);
    sumTieReaction(y, history);
    kick(dt, y, history);
    moveTiedNodes(y, history, x, v, false);  // tied velocities after the epiphyses' kick
    for (int j = 0; j < 12; ++j) history[Layout::kAccum + j] += dt * history[Layout::kTieNow + j];
    history[Layout::kAccumTime] += dt;
  }
  history[Layout::kSubsteps] += steps;
}

void ShaftSubstructure::holdOnSlider(double* piece, double mass, double* history) const {
  // The slider's constraint impulse: what takes the piece's velocity across the axis and its
  // angular momentum away after each kick. Positions stay on the line and the orientation fixed,
  // so the constraint does no work (as ODE's slider, which this stands in for in the window).
  RigidPart r = RigidPart::read(piece);
  const Vec3& a = spec_.slider.axis_W;
  const Vec3 along = a * a.dot(r.v);
  double* impulse = history + layout_->slider;
  put(impulse, vec(impulse) + mass * (along - r.v));
  put(impulse + 3, vec(impulse + 3) - r.L);
  r.v = along;
  r.L = Vec3::Zero();
  r.write(piece);
}

void ShaftSubstructure::endStep(const double* y, double* history) const {
  // The last step's mean tie reaction, and the outputs of the state at its end.
  double T = history[Layout::kAccumTime];
  double* slider = history + layout_->slider;
  if (T > 0.0)
    for (int j = 0; j < 6; ++j) slider[6 + j] = slider[j] / T, slider[j] = 0.0;
  if (T > 0.0)
    for (int j = 0; j < 12; ++j) history[Layout::kTie + j] = history[Layout::kAccum + j] / T;
  std::fill_n(history + Layout::kAccum, 12, 0.0);
  history[Layout::kAccumTime] = 0.0;
  const FeModel& fe = *spec_.fe;
  const double* feHist = history + layout_->fe;
  double maxVm = 0.0, maxPlastic = 0.0;
  int eroded = 0;
  for (int e = 0; e < fe.elementCount(); ++e) {
    ElementOutput o = fe.elementOutput(e, feHist);
    if (o.eroded) {
      ++eroded;
      continue;
    }
    maxVm = std::max(maxVm, o.vonMises);
    maxPlastic = std::max(maxPlastic, o.plasticStrain);
  }
  history[Layout::kMaxVonMises] = maxVm;
  history[Layout::kMaxPlastic] = maxPlastic;
  history[Layout::kEroded] = eroded;
  if (spec_.sections.count > 0) calcSectionLoads(y, history);
}

void ShaftSubstructure::calcSectionLoads(const double* y, double* history) const {
  // In the shaft's axes (the mesh's fit), like the load cells and the rigid-mode sections: what
  // the proximal side exerts on the distal side, axial along y (tension +) and the bending
  // resultant about x and z. The end sections are the ties (mean over the step); the others are
  // cuts through the mesh.
  RigidBodyState fit;
  fitShadow(y, history, fit);
  const ShaftSectionsSpec& sec = spec_.sections;
  auto store = [&](int k, const Vec3& f_W, const Vec3& m_W) {
    Vec3 f_B = fit.R_WB.transpose() * f_W, m_B = fit.R_WB.transpose() * m_W;
    history[Layout::kSections + 2 * k] = f_B.y();
    history[Layout::kSections + 2 * k + 1] = std::hypot(m_B.x(), m_B.z());
  };
  auto sectionPoint = [&](double f) {
    return Vec3(fit.R_WB * (sec.p_top + f * (sec.p_bottom - sec.p_top)) + fit.p_WB);
  };
  const double* tie = history + Layout::kTie;
  Vec3 upper = sectionPoint(sec.from), lower = sectionPoint(sec.to);
  Vec3 cProx = vec(part(y, 0)), cDist = vec(part(y, 1));
  // The mesh pulls the proximal piece with F: the proximal side exerts -F on the mesh.
  store(0, -vec(tie), -(vec(tie + 3) + (cProx - upper).cross(vec(tie))));
  for (size_t k = 0; k < sections_.size(); ++k) {
    SectionLoad load = sections_[k].calcLoad(y, history + layout_->fe);
    store(static_cast<int>(k) + 1, load.force, load.moment);
  }
  store(sec.count - 1, vec(tie + 6), vec(tie + 9) + (cDist - lower).cross(vec(tie + 6)));
}

double ShaftSubstructure::shadowWork(const RigidSystem& sys) const {
  // The work the loads on the shaft do on its shadow over the rigid step, at the shadow's
  // velocity at the step start: what the elements that apply them book.
  const RigidSystem::ForceLog& log = *sys.forceLog(spec_.shaft);
  const Vec3 c = sys.comPosition(spec_.shaft), v = sys.comVelocity(spec_.shaft);
  const Vec3 w = sys.angularVelocity(spec_.shaft);
  double power = 0.0;
  for (const auto& load : log.forces)
    power += load.couple ? load.f_W.dot(w) : load.f_W.dot(v + w.cross(load.p_W - c));
  return power * log.h;
}

double ShaftSubstructure::loadPower(const double* y, const double* history) const {
  // The power of the spread loads (gravity left out: its work is in the potential) on the free
  // nodes at their half-step velocities.
  const int n = nodeCount();
  const double* v = velocities(y);
  const double* fExt = history + layout_->fExt;
  double power = 0.0;
  for (int i = 0; i < n; ++i)
    if (free_[i])
      power += (vec(fExt + 3 * i) - spec_.nodeMass[i] * spec_.gravity).dot(vec(v + 3 * i));
  return power;
}

double ShaftSubstructure::storedEnergy(const double* y, const double* history) const {
  // Elastic energy, and the kinetic energy and gravity potential of the free nodes and the
  // epiphyses.
  const int n = nodeCount();
  const double* x = y;
  const double* v = y + 3 * n;
  double e = spec_.fe->energy(history + layout_->fe).elastic();
  for (int i = 0; i < n; ++i) {
    if (!free_[i]) continue;
    e += 0.5 * spec_.nodeMass[i] * vec(v + 3 * i).squaredNorm() -
         spec_.nodeMass[i] * spec_.gravity.dot(vec(x + 3 * i));
  }
  for (int k = 0; k < kTies; ++k) {
    const BodyInertia in = tieInertia(history, k);
    RigidPart r = RigidPart::read(part(y, k));
    e += 0.5 * in.mass * r.v.squaredNorm() + 0.5 * r.omega(in).dot(r.L) -
         in.mass * spec_.gravity.dot(r.c);
  }
  return e;
}

EnergyReport ShaftSubstructure::apply(RigidSystem& sys, double* history,
                                      const StepContext& ctx) const {
  EnergyReport r;
  FeEnergy e = spec_.fe->energy(history + layout_->fe);
  r.dissipatedState =
      e.plastic + e.hourglass + e.bulkViscosity + e.eroded + history[Layout::kSwitchLoss];
  if (!isActive(history)) return r;
  placeShadows(sys, history, ctx.state);
  r.stored = storedEnergy(ctx.state, history);
  history[Layout::kStored] = r.stored;
  return r;
}

void ShaftSubstructure::stateDerivative(double, const double* y, const double* history,
                                        double* ydot) const {
  // For MRIStep's full right-hand-side queries: the nodes' motion under the last forces (the
  // epiphyses' entries are left at zero: they are only ever advanced by evolveFast).
  const int n = nodeCount();
  std::fill_n(ydot, stateSize(), 0.0);
  if (!isActive(history)) return;
  const double* fInt = history + layout_->fInt;
  const double* fExt = history + layout_->fExt;
  for (int i = 0; i < n; ++i) {
    if (!free_[i]) continue;
    for (int d = 0; d < 3; ++d) {
      ydot[3 * i + d] = y[3 * (n + i) + d];
      ydot[3 * (n + i) + d] = (fExt[3 * i + d] - fInt[3 * i + d]) / spec_.nodeMass[i];
    }
  }
}

void ShaftSubstructure::fixtureWrench(int k, const RigidSystem& sys, const double* history,
                                      dJointFeedback& out) const {
  if (k == kSliderFixture) {
    // The rig's slider: its mean constraint force and torque on the held piece (body 1).
    const double* w = history + layout_->slider + 6;
    for (int d = 0; d < 3; ++d) {
      out.f1[d] = w[d], out.t1[d] = w[3 + d];
      out.f2[d] = 0.0, out.t2[d] = 0.0;
    }
    return;
  }
  // Fixture k joins tie body k (proximal epiphysis for the upper glue, body 1 of that joint;
  // distal epiphysis for the lower glue, body 2) to the shaft.
  const double* w = history + Layout::kTie + 6 * k;
  Vec3 F = vec(w), T = vec(w + 3);  // on the epiphysis, torque about its centre of mass
  Vec3 dc = sys.comPosition(ties_[k].body) - sys.comPosition(spec_.shaft);
  Vec3 Fs = -F, Ts = -(T + dc.cross(F));  // on the shaft, about its centre of mass
  const Vec3& f1 = k == 0 ? F : Fs;
  const Vec3& t1 = k == 0 ? T : Ts;
  const Vec3& f2 = k == 0 ? Fs : F;
  const Vec3& t2 = k == 0 ? Ts : T;
  for (int d = 0; d < 3; ++d) {
    out.f1[d] = f1[d], out.t1[d] = t1[d];
    out.f2[d] = f2[d], out.t2[d] = t2[d];
  }
}

Vec3 ShaftSubstructure::linearMomentum(const double* y, const double* history) const {
  // Tied nodes have zero mass here: their motion is their epiphysis's.
  Vec3 P = calcMomentum(spec_.nodeMass, y, velocities(y), Vec3::Zero()).linear;
  for (int k = 0; k < kTies; ++k) P += tieInertia(history, k).mass * RigidPart::read(part(y, k)).v;
  return P;
}

Vec3 ShaftSubstructure::angularMomentum(const double* y, const double* history,
                                        const Vec3& p_WO) const {
  Vec3 L = calcMomentum(spec_.nodeMass, y, velocities(y), p_WO).angular;
  for (int k = 0; k < kTies; ++k) {
    RigidPart r = RigidPart::read(part(y, k));
    L += r.L + (r.c - p_WO).cross(tieInertia(history, k).mass * r.v);
  }
  return L;
}

void ShaftSubstructure::placeShadows(RigidSystem& sys, const double* history,
                                     const double* y) const {
  // The shadows in ODE go where the pieces are, so that contacts and paths see them there.
  RigidBodyState s[3];
  fitShadow(y, history, s[0]);
  s[1] = epiphysisState(y, history, 0);
  s[2] = epiphysisState(y, history, 1);
  for (int b = 0; b < 3; ++b) {
    sys.setPose(bodies_[b], s[b].p_WB, s[b].R_WB);
    sys.setVelocity(bodies_[b], s[b].v_WCom, s[b].w_WB);
  }
}

int ShaftSubstructure::tieOf(int b) const {
  for (int k = 0; k < kTies; ++k)
    if (ties_[k].body == b) return k;
  return -1;
}

bool ShaftSubstructure::lendsMass(int b) const { return tieOf(b) >= 0; }

BodyMotion ShaftSubstructure::bodyMotion(int b, const double* history, const double* y) const {
  const int k = tieOf(b);
  LEGSIM_ASSERT(k >= 0, name() + ": body " + std::to_string(b) + " is not an epiphysis");
  RigidBodyState s = epiphysisState(y, history, k);
  return {tieInertia(history, k), s.p_WB, s.R_WB, s.v_WCom, s.w_WB};
}

void ShaftSubstructure::setBodyMotion(int b, const BodyMotion& m, RigidSystem& sys, double* history,
                                      double* y) const {
  // The epiphysis with new mass properties (the knee fibres' nodes' mass lent or given back): its
  // centre of mass moves in the piece, so the tied nodes' offsets from it move the other way.
  const int k = tieOf(b);
  LEGSIM_ASSERT(k >= 0, name() + ": body " + std::to_string(b) + " is not an epiphysis");
  const Vec3 shift = m.inertia.p_BCom - tieInertia(history, k).p_BCom;  // body frame
  setTieInertia(history, k, m.inertia);
  RigidPart r = RigidPart::read(part(y, k));
  r.c = m.p_WB + m.R_WB * m.inertia.p_BCom;
  r.v = m.v_WCom;
  r.L = r.inertiaWorld(m.inertia) * m.w_WB;
  r.write(part(y, k));
  double* local = history + layout_->tiedLocal;
  for (int j = 0; j < k; ++j) local += 3 * ties_[j].nodes.size();
  for (size_t i = 0; i < ties_[k].nodes.size(); ++i) put(local + 3 * i, vec(local + 3 * i) - shift);
  sys.setInertia(b, m.inertia);
  sys.setPose(b, m.p_WB, m.R_WB);
  sys.setVelocity(b, m.v_WCom, m.w_WB);
}

void ShaftSubstructure::listChannels(std::vector<ChannelSpec>& out) const {
  out.push_back({name() + ".active", "1"});
  out.push_back({name() + ".max_von_mises", "Pa"});
  out.push_back({name() + ".max_plastic_strain", "1"});
  out.push_back({name() + ".eroded_elements", "1"});
  out.push_back({name() + ".internal_energy", "J"});
  out.push_back({name() + ".hourglass_energy", "J"});
  out.push_back({name() + ".substeps", "1"});
  out.push_back({name() + ".coupling_work", "J"});
}

void ShaftSubstructure::sampleChannels(const double* history, double* out) const {
  FeEnergy e = spec_.fe->energy(history + layout_->fe);
  *out++ = history[Layout::kActive];
  *out++ = history[Layout::kMaxVonMises];
  *out++ = history[Layout::kMaxPlastic];
  *out++ = history[Layout::kEroded];
  *out++ = e.internal;
  *out++ = e.hourglass;
  *out++ = history[Layout::kSubsteps];
  *out++ = history[Layout::kCouplingWork];
}

std::vector<std::string> ShaftSubstructure::supersededChannels() const {
  std::vector<std::string> out;
  for (int k = 1; k <= spec_.sections.count; ++k) {
    out.push_back(sectionName(spec_.sections, k) + ".axial_force");
    out.push_back(sectionName(spec_.sections, k) + ".bending_moment");
  }
  return out;
}

void ShaftSubstructure::supersedeChannels(const double* history, double* out) const {
  std::copy_n(history + Layout::kSections, 2 * spec_.sections.count, out);
}

void ShaftSubstructure::listEvents(const double* history, std::vector<ElementEvent>& out) const {
  const FeModel& fe = *spec_.fe;
  const auto& X = fe.referencePositions();
  double first = axis_B_.dot(vec(&X[3 * ties_[0].nodes.front()]));
  double last = axis_B_.dot(vec(&X[3 * ties_[1].nodes.front()]));
  for (int e = 0; e < fe.elementCount(); ++e) {
    ElementOutput o = fe.elementOutput(e, history + layout_->fe);
    if (o.erosionTime < 0.0) continue;
    Vec3 c = Vec3::Zero();
    for (int i : fe.mesh().hexes[e]) c += vec(&X[3 * i]);
    c /= 8.0;
    double along = (axis_B_.dot(c) - first) / (last - first);
    char what[160];
    std::snprintf(what, sizeof what,
                  "element %d eroded at %.0f %% of the meshed shaft from its proximal end "
                  "(bone frame %.1f, %.1f, %.1f mm)",
                  e, 100 * along, 1e3 * c.x(), 1e3 * c.y(), 1e3 * c.z());
    out.push_back({name(), what, o.erosionTime, ElementEvent::Kind::Fracture});
  }
}

}  // namespace legsim
