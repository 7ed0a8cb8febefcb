// An FE shaft that fractures through (substructures/ShaftSubstructure.h, docs/fe.md "After a
// fracture"): a coarse tibia shaft, its ends tied to two heavy epiphyses (held ends), broken by a
// transverse load at mid-span; after the break the run stays stable, the energy balance closes
// (stored + dissipated = the load's work on the nodes) and nodes without elements fly at constant
// velocity.
#include <gtest/gtest.h>

#include "substructures/NodeRings.h"
#include "substructures/RigidMotion.h"
#include "substructures/ShaftMesh.h"
#include "substructures/ShaftSubstructure.h"

namespace legsim {
namespace {

Vec3 vec(const double* p) { return {p[0], p[1], p[2]}; }

struct FractureRig {
  static constexpr double kStep = 1e-4;  // s, the rigid step
  std::shared_ptr<const FeModel> fe = [] {
    ShaftMeshSpec ms;
    ms.elementSize = 0.015;  // coarse: a few hundred hexahedra keep the test cheap
    FeModelSpec m;
    m.mesh = makeShaftMesh(tibiaProfile(), ms);
    // Brittle cortical bone (failure at 0.2 % plastic strain instead of 1.3 %) so that a
    // moderate load breaks the shaft through within a few milliseconds.
    // The density raised 20-fold as the coupled runs do for the segment's soft tissue
    // (addShaftSubstructure): a longer stable step.
    m.parts = shaftBoneParts(m.mesh, {{"failure_plastic_strain", 0.002}, {"density", 40000.0}},
                             {{"density", 22000.0}});
    return std::make_shared<const FeModel>(std::move(m));
  }();
  std::vector<char> free = [this] {
    std::vector<char> f(fe->nodeCount(), 1);
    for (const char* set : {"proximal", "distal"})
      for (int i : fe->mesh().nodeSets.at(set)) f[i] = 0;
    return f;
  }();
  RigidSystem sys{Vec3::Zero()};
  std::unique_ptr<ShaftSubstructure> sub;
  std::unique_ptr<NodeRingCoupling> rings;  // the same coupling, for the load's work
  std::vector<double> history, y;
  int shaft = -1;
  Vec3 loadPoint = Vec3::Zero();
  double shadowWork = 0.0;  // J, the load's work on the shadow body

  Vec3 centroid(const char* set) const {
    Vec3 c = Vec3::Zero();
    for (int i : fe->mesh().nodeSets.at(set)) c += vec(&fe->referencePositions()[3 * i]);
    return c / static_cast<double>(fe->mesh().nodeSets.at(set).size());
  }

  FractureRig() {
    ShaftSubstructureSpec spec;
    spec.name = "test.shaft.fe";
    spec.fe = fe;
    spec.nodeMass = fe->nodalMass();
    for (int i = 0; i < fe->nodeCount(); ++i)
      if (!free[i]) spec.nodeMass[i] = 0.0;
    MeshMassProperties mp = calcMassProperties(spec.nodeMass, fe->referencePositions().data());
    spec.inertia = {mp.mass, mp.p_WCom, mp.I_Com};
    // Epiphyses of 1000 kg: the ends are as good as held.
    BodyInertia heavy{1000.0, Vec3::Zero(), 10.0 * Mat3::Identity()};
    // The reference positions are world positions: all bodies at the identity pose.
    spec.shaft = shaft = sys.addBody("shaft", spec.inertia, Vec3::Zero(), Mat3::Identity());
    spec.proximal = sys.addBody("proximal", heavy, centroid("proximal"), Mat3::Identity());
    spec.distal = sys.addBody("distal", heavy, centroid("distal"), Mat3::Identity());
    for (int b : {spec.shaft, spec.proximal, spec.distal}) sys.setCaptured(b, true);
    sub = std::make_unique<ShaftSubstructure>(spec);
    Vec3 axis = (centroid("distal") - centroid("proximal")).normalized();
    rings = std::make_unique<NodeRingCoupling>(*fe, free, axis, "test");
    history.resize(sub->historySize());
    y.resize(sub->stateSize());
    sub->initHistory(sys, history.data());
    sub->switchIn(0.0, sys, history.data(), y.data());
    // On the anterior surface at mid-span (the shaft runs along -y, x anterior).
    Vec3 mid = 0.5 * (centroid("proximal") + centroid("distal"));
    loadPoint = mid + Vec3(tibiaProfile().at(0.5).semiAxisAP, 0.0, 0.0);
  }

  // One rigid step under the transverse load f (N, along -x) on the shadow; returns the load's
  // work on the nodes over it (the held nodal forces times the nodes' displacements).
  double step(double t, double f) {
    sys.beginForceLog(kStep);
    if (f > 0.0) sys.addForceAtPoint(shaft, Vec3(-f, 0.0, 0.0), loadPoint);
    StepContext ctx{t, kStep, y.data()};
    sub->apply(sys, history.data(), ctx);
    // What the element applying the load would book: its work on the shadow.
    Vec3 c = sys.comPosition(shaft);
    Vec3 vShadow = sys.comVelocity(shaft) + sys.angularVelocity(shaft).cross(loadPoint - c);
    shadowWork += -f * vShadow.x() * kStep;
    const int n = fe->nodeCount();
    std::vector<double> x0(y.begin(), y.begin() + 3 * n), fExt(3 * n, 0.0);
    std::vector<char> intact;
    fe->markIntactNodes(sub->feHistory(history.data()), intact);
    rings->spread(sys, shaft, x0.data(), intact, t, fExt.data());
    sub->evolveFast(t, t + kStep, y.data(), history.data(), sys);
    sub->endStep(y.data(), history.data());
    double work = 0.0;
    for (int k = 0; k < 3 * n; ++k) work += fExt[k] * (y[k] - x0[k]);
    return work;
  }

  // Stored plus dissipated energy of the substructure now.
  double energy() {
    StepContext ctx{0.0, kStep, y.data()};
    sys.beginForceLog(kStep);
    EnergyReport r = sub->apply(sys, history.data(), ctx);
    return r.stored + r.dissipatedState;
  }

  // Per node: belongs to an element that is not yet eliminated.
  std::vector<char> attached() const {
    std::vector<char> a(fe->nodeCount(), 0);
    for (int e = 0; e < fe->elementCount(); ++e)
      if (!fe->isEroded(e, sub->feHistory(history.data())))
        for (int i : fe->mesh().hexes[e]) a[i] = 1;
    return a;
  }
};

// The mid-span cross-section is broken through when no path of intact elements joins the two
// ties: a flood fill over elements sharing a node, from the proximal tie's elements.
bool brokenThrough(const FractureRig& rig) {
  const FeModel& fe = *rig.fe;
  const double* h = rig.sub->feHistory(rig.history.data());
  std::vector<std::vector<int>> byNode(fe.nodeCount());
  for (int e = 0; e < fe.elementCount(); ++e)
    if (!fe.isEroded(e, h))
      for (int i : fe.mesh().hexes[e]) byNode[i].push_back(e);
  std::vector<char> seen(fe.elementCount(), 0), reachedNode(fe.nodeCount(), 0);
  std::vector<int> todo;
  for (int i : fe.mesh().nodeSets.at("proximal"))
    for (int e : byNode[i]) todo.push_back(e);
  while (!todo.empty()) {
    int e = todo.back();
    todo.pop_back();
    if (seen[e]) continue;
    seen[e] = 1;
    for (int i : fe.mesh().hexes[e]) {
      reachedNode[i] = 1;
      for (int other : byNode[i])
        if (!seen[other]) todo.push_back(other);
    }
  }
  for (int i : fe.mesh().nodeSets.at("distal"))
    if (reachedNode[i]) return false;
  return true;
}

TEST(ShaftFracture, BrokenThroughShaftRunsStableWithItsEnergyBalanceClosed) {
  FractureRig rig;
  const double load = 12000.0;  // N, transverse at mid-span
  double e0 = rig.energy(), work = 0.0, t = 0.0;
  int step = 0, brokenAt = -1;
  // Load until the shaft is broken through and 3 ms beyond (the load then bears on the two
  // halves and breaks them further, making nodes without elements in the rings it would load),
  // then 2 ms without load.
  std::vector<Vec3> orphanVelocity(rig.fe->nodeCount());
  std::vector<char> orphan(rig.fe->nodeCount(), 0);
  int orphans = 0;
  double maxOrphanChange = 0.0;
  for (; step < 200; ++step, t += FractureRig::kStep) {
    if (brokenAt < 0 && brokenThrough(rig)) brokenAt = step;
    bool loaded = brokenAt < 0 || step < brokenAt + 30;
    if (brokenAt >= 0 && step >= brokenAt + 50) break;
    work += rig.step(t, loaded ? load : 0.0);
    // Nodes whose elements are all gone keep the velocity they left with (no gravity here).
    std::vector<char> attached = rig.attached();
    const double* v = rig.sub->velocities(rig.y.data());
    for (int i = 0; i < rig.fe->nodeCount(); ++i) {
      if (!rig.free[i] || attached[i]) continue;
      if (!orphan[i]) {
        orphan[i] = 1, ++orphans, orphanVelocity[i] = vec(v + 3 * i);
        continue;
      }
      maxOrphanChange = std::max(maxOrphanChange, (vec(v + 3 * i) - orphanVelocity[i]).norm());
    }
  }
  ASSERT_GE(brokenAt, 0) << "the shaft did not break through in 20 ms";
  EXPECT_GE(step, brokenAt + 50) << "the run stopped after the break";
  EXPECT_GT(orphans, 0);
  EXPECT_LT(maxOrphanChange, 1e-9) << "a node without elements was loaded";
  double e1 = rig.energy();
  // The coupling_work channel (the last one) is the load's work on the nodes less on the shadow.
  std::vector<ChannelSpec> specs;
  rig.sub->listChannels(specs);
  std::vector<double> channels(specs.size());
  rig.sub->sampleChannels(rig.history.data(), channels.data());
  ASSERT_EQ(specs.back().name, "test.shaft.fe.coupling_work");
  EXPECT_NEAR(channels.back(), work - rig.shadowWork, 1e-6 * work);
  std::printf(
      "broken through at %.1f ms; %d free nodes without elements; load work %.3f J "
      "(on the shadow %.3f J), energy change %.3f J\n",
      1e3 * brokenAt * FractureRig::kStep, orphans, work, rig.shadowWork, e1 - e0);
  // Stored + dissipated grew by the load's work: the midpoint stress work and the erosion
  // bookkeeping keep it to 1 %.
  EXPECT_NEAR(e1 - e0, work, 0.01 * work);
}

}  // namespace
}  // namespace legsim
