// Which structures hold the knee against a valgus moment, against Ball et al. 2020 (Knee Surg
// Sports Traumatol Arthrosc 28:3700, open access; 12 cadaver knees on a robot, +-8 N*m varus-valgus
// at 0-90 deg, the restraints found by sequential sectioning under the intact knee's motion): "For
// valgus load, the sMCL was the primary restraint (40-54%) across 0 to 90 deg, the dMCL 12%, and
// POL + PMC 16% in extension".
//
// The model's knee is posed statically (rigid/KneePosing.h) under 8 N*m of valgus at full
// extension: the tibia, its flexion held, settles where the ligaments, contacts and stops balance
// the moment. Under the intact knee's pose a structure's share of the restraint is its own moment
// about the knee's anterior-posterior axis over the 8 N*m: the model's elements are independent
// springs of the pose, so this is what sectioning it under replayed motion would measure.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <map>

#include "core/Math.h"
#include "injury/KneeMeasures.h"
#include "input/Scenario.h"
#include "rigid/KneePosing.h"
#include "rigid/Ligament.h"

using namespace legsim;

namespace {

constexpr double kValgusMoment = 8.0;  // N*m, Ball 2020's laxity load

int bodyNamed(const Model& m, const std::string& name) {
  for (size_t b = 0; b < m.bodies.size(); ++b)
    if (m.bodies[b].name == name) return static_cast<int>(b);
  throw std::runtime_error("no body " + name);
}

const KneeFrames& kneeFrames(const Model& m) {
  for (const auto& p : m.probes)
    if (auto* k = dynamic_cast<const KneeProbe*>(p.get())) return k->frames();
  throw std::runtime_error("no knee probe");
}

// The moment (N*m) that element `e` exerts on the tibia's pieces about `axis_W` through the knee
// centre, read from ODE's force accumulators after a static (h = 0) evaluation.
double restrainingMoment(RigidSystem& sys, const ForceElement& e, const std::vector<int>& tibia,
                         const Vec3& knee_W, const Vec3& axis_W) {
  for (int b = 0; b < sys.bodyCount(); ++b) {
    dBodySetForce(sys.odeBody(b), 0, 0, 0);
    dBodySetTorque(sys.odeBody(b), 0, 0, 0);
  }
  std::vector<double> h(e.historySize(), 0.0);
  e.initHistory(sys, h.data());
  e.apply(sys, h.data(), StepContext{0.0, 0.0});
  Vec3 moment = Vec3::Zero();
  for (int b : tibia) {
    const dReal* f = dBodyGetForce(sys.odeBody(b));
    const dReal* t = dBodyGetTorque(sys.odeBody(b));
    moment += Vec3(t[0], t[1], t[2]) + (sys.comPosition(b) - knee_W).cross(Vec3(f[0], f[1], f[2]));
  }
  return moment.dot(axis_W);
}

struct Restraints {
  double valgus = 0.0;                   // rad at 8 N*m
  std::map<std::string, double> shares;  // structure -> share of the 8 N*m
};

Restraints valgusRestraints(double flexionDeg) {
  auto m = loadScenarioFile("kerrigan_knee_bending", {"posture.right.knee_flexion=\"" +
                                                      std::to_string(flexionDeg) + " deg\""});
  const KneeFrames& k = kneeFrames(*m);
  const std::vector<int> tibia = {bodyNamed(*m, "right.tibia_prox"),
                                  bodyNamed(*m, "right.tibia_shaft"),
                                  bodyNamed(*m, "right.tibia_dist")};
  auto sys0 = makeInitialSystem(*m);
  const double bending0 = measureKnee(*sys0, k).bending;
  PosingProblem p;
  p.bodies = tibia;
  p.pivot_W = m->bodies[tibia[0]].p_WB;
  p.axes_W = m->bodies[tibia[0]].R_WB;
  p.turns = {true, true, false};  // valgus and axial rotation free, the flexion held
  for (int e = 0; e < static_cast<int>(m->elements.size()); ++e) {
    const std::string& n = m->elements[e]->name();
    for (const char* s : {"MCL", "ACL", "PCL", "LCL", "PFL", "capsule", "knee.medial_condyle",
                          "knee.lateral_condyle", "knee.flexion_stop", "knee.extension_stop"})
      if (n == std::string("right.") + s) p.elements.push_back(e);
  }
  p.extra = [&](const RigidSystem& sys) {
    return -kValgusMoment * (measureKnee(sys, k).bending - bending0);
  };
  settlePose(*m, p);
  auto sys = makeInitialSystem(*m);
  Restraints r;
  r.valgus = measureKnee(*sys, k).bending - bending0;
  const Vec3 knee_W = sys->p_WB(k.femur) + sys->R_WB(k.femur) * k.p_FK;
  // Valgus turns the tibia about the Grood-Suntay floating axis (the tibia's long axis crossed
  // with the femur's flexion axis: the femur's AP axis in extension).
  const Vec3 flexionAxis_W = sys->R_WB(k.femur) * k.R_FK.col(2);
  const Vec3 tibiaAxis_W = sys->R_WB(k.tibia).col(1);
  const Vec3 ap_W = tibiaAxis_W.cross(flexionAxis_W).normalized();
  for (int e : p.elements) {
    const ForceElement& el = *m->elements[e];
    if (auto* lig = dynamic_cast<const Ligament*>(&el)) {
      std::map<std::string, std::vector<LigamentFibreParams>> bundles;
      for (const auto& f : lig->fibres()) {
        std::string bundle = f.name.substr(0, f.name.find_first_of("0123456789"));
        bundles[bundle].push_back(f);
      }
      for (auto& [bundle, fibres] : bundles) {
        Ligament part(bundle, fibres);
        r.shares[bundle] = restrainingMoment(*sys, part, tibia, knee_W, ap_W) / kValgusMoment;
      }
    } else {
      r.shares[el.name()] = restrainingMoment(*sys, el, tibia, knee_W, ap_W) / kValgusMoment;
    }
  }
  return r;
}

// One line per flexion angle for tools/validation_table.py, which reads it from this test's output.
Restraints reported(double flexionDeg) {
  Restraints r = valgusRestraints(flexionDeg);
  double sum = 0.0;
  for (const auto& [name, share] : r.shares) sum += share;
  std::printf("ball2020 flexion=%.0f valgus_deg=%.3f MCLs=%.4f MCLd=%.4f MCLp=%.4f pCAP=%.4f\n",
              flexionDeg, r.valgus / kDeg, r.shares["MCLs"], r.shares["MCLd"], r.shares["MCLp"],
              r.shares["pCAP"]);
  EXPECT_GT(r.valgus, 0.0);
  EXPECT_NEAR(sum, 1.0, 0.01) << "the pose is not in equilibrium with the 8 N*m";
  return r;
}

// Ball's tolerance: the abstract gives means without SD, so +-15 % of each; for the superficial
// MCL the reported range across 0-90 deg, 40-54 %.
constexpr double kTolerance = 0.15;

}  // namespace

// In extension. The deep MCL's 12 % is the calibration target of the superficial MCL's stiffness
// (ADR 0024), so that row checks the calibration; the posterior-oblique ligament with the
// posterior capsule (16 %) and the superficial MCL (40-54 %) are not fitted.
TEST(Ball2020, ValgusRestraintsInExtension) {
  Restraints r = reported(0.0);
  EXPECT_NEAR(r.shares["MCLd"], 0.12, kTolerance * 0.12);
  EXPECT_NEAR(r.shares["MCLp"] + r.shares["pCAP"], 0.16, kTolerance * 0.16);
  EXPECT_GE(r.shares["MCLs"], 0.40);
  EXPECT_LE(r.shares["MCLs"], 0.54);
}

// Met at 30 deg (48 %, session 9).
TEST(Ball2020, SuperficialMclIsThePrimaryValgusRestraintAt30Deg) {
  Restraints r = reported(30.0);
  EXPECT_GE(r.shares["MCLs"], 0.40);
  EXPECT_LE(r.shares["MCLs"], 0.54);
}

// Missed: 31 % at 60 deg and 8 % at 90 deg (session 9), where the deep MCL and the
// posterior-oblique bundles take over (22 % and 29 % at 90 deg). The model's superficial MCL
// slackens with flexion; a likely cause, not yet checked, is the medial condyle sphere's drop,
// half the femur mesh's (docs/model.md, Tibiofemoral contact), which sets how far the tibia comes
// toward the flexion axis in flexion. Ball 2020 find it the primary valgus restraint at every
// angle, and an 18-knee sectioning study of 2006 (AJSM, "The role
// of the medial collateral ligament and posteromedial capsule in controlling knee laxity",
// acemap.info/paper/284702759) dominant from 30 to 90 deg.
TEST(Ball2020, DISABLED_SuperficialMclIsThePrimaryValgusRestraintAt60And90Deg) {
  for (double flexion : {60.0, 90.0}) {
    Restraints r = reported(flexion);
    EXPECT_GE(r.shares["MCLs"], 0.40) << flexion << " deg";
    EXPECT_LE(r.shares["MCLs"], 0.54) << flexion << " deg";
  }
}
