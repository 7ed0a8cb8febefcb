// The moving compartment of a frontal crash (ADR 0015): the crash pulse as an inertial force, and
// the intrusion tables that move a knee bolster, a plate and the pedal's base.
// - A free leg (no ground, no gravity) under the pulse alone: every body accelerates alike, so the
//   leg's centre of mass reaches the table's integral (the vehicle's delta-v, here 2 A T / pi
//   for a half-sine table sampled at its knots: the trapezoid sum, computed independently), the
//   pulse's work is the leg's kinetic energy and the energy balance closes.
// - A prescribed impactor, a plate and the pedal's base follow their tables at every step; a foot
//   on a rising plate rises with it; the pedal pressed by a foot moves with its base while its
//   spring still carries the press.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/TimeTable.h"
#include "input/Scenario.h"
#include "substructures/ShaftSubstructure.h"
#include "support/PressedFoot.h"
#include "support/ScenarioRun.h"

using legsim::TimeTable;
using legsim::testing::ScenarioRun;

namespace {

// 30 gn half-sine over 80 ms, sampled every 10 ms (knots off the 0.1 ms step grid by onset).
constexpr double kPeak = 30.0 * 9.80665, kDuration = 0.080;
std::string halfSineTable() {
  std::string t = "time = \"", a = "deceleration = \"";
  for (int i = 0; i <= 8; ++i) {
    t += std::to_string(10 * i) + " ";
    a += std::to_string(30.0 * std::sin(M_PI * i / 8.0)) + " ";
  }
  return t + "ms\"\n" + a + "gn\"\n";
}
double trapezoidOfHalfSine() {
  double sum = 0.0;
  for (int i = 0; i < 8; ++i)
    sum += 0.5 * kPeak * (std::sin(M_PI * i / 8.0) + std::sin(M_PI * (i + 1) / 8.0)) * 0.010;
  return sum;
}

// The integral of a^2 over the table (exact on its straight pieces), (m/s^2)^2 s.
double squareIntegralOfHalfSine() {
  double sum = 0.0;
  for (int i = 0; i < 8; ++i) {
    const double a = kPeak * std::sin(M_PI * i / 8.0), b = kPeak * std::sin(M_PI * (i + 1) / 8.0);
    sum += (a * a + a * b + b * b) / 3.0 * 0.010;
  }
  return sum;
}

std::string freeLeg(const std::string& step = "0.1 ms") {
  return R"(
[simulation]
name = "free_leg_pulse"
end_time = "100 ms"
time_step = ")" +
         step + R"("
gravity = "0 0 0 m/s^2"

[model]
legs = "right"
pelvis = false

[pulse]
onset = "5.05 ms"
)" + halfSineTable();
}

}  // namespace

TEST(TimeTable, IntegralIsTheAreaUnderTheLines) {
  TimeTable pulse({0.0, 0.01, 0.03}, {0.0, 100.0, 0.0}, 0.005, TimeTable::Outside::Zero);
  EXPECT_DOUBLE_EQ(pulse(0.004), 0.0);
  EXPECT_DOUBLE_EQ(pulse(0.010), 50.0);
  EXPECT_DOUBLE_EQ(pulse(0.040), 0.0);
  EXPECT_NEAR(pulse.integral(0.015), 0.5, 1e-15);       // first triangle: 100 * 0.01 / 2
  EXPECT_NEAR(pulse.integral(1.0), 1.5, 1e-15);         // whole table
  EXPECT_NEAR(pulse.mean(0.010, 0.020), 81.25, 1e-12);  // (0.9375 - 0.125 m/s) / 10 ms
  TimeTable held({0.0, 0.02}, {0.0, 0.05}, 0.0, TimeTable::Outside::Hold);
  EXPECT_DOUBLE_EQ(held(0.5), 0.05);
  EXPECT_DOUBLE_EQ(held(0.01), 0.025);
}

TEST(CrashPulse, FreeLegReachesTheTablesDeltaVWithItsEnergyBalanced) {
  ScenarioRun run(legsim::loadScenario(freeLeg(), "free_leg.toml", {}));
  run.run();
  const auto& sys = run.sim().system();
  double mass = 0.0;
  for (int b = 0; b < sys.bodyCount(); ++b) mass += sys.inertia(b).mass;
  const legsim::Vec3 v = sys.linearMomentum() / mass;
  const double dv = trapezoidOfHalfSine();
  std::printf(
      "  delta-v %.6f m/s (table %.6f, half-sine 2AT/pi %.6f), kinetic %.3f J, "
      "pulse work %.3f J, balance error %.2e J\n",
      v.x(), dv, 2 * kPeak * kDuration / M_PI, run.sim().energy().kinetic,
      run.sim().energy().inputWork, run.sim().energy().error());
  // The table's values are written with 6 decimals (in gn): the delta-v channel is its integral.
  EXPECT_NEAR(run.value("pulse.delta_v"), dv, 1e-7 * dv);
  EXPECT_NEAR(v.x(), run.value("pulse.delta_v"), 1e-12 * dv);
  EXPECT_NEAR(v.y(), 0.0, 1e-9);
  EXPECT_NEAR(v.z(), 0.0, 1e-9);
  // Uniform acceleration: nothing deforms, so the pulse's work is the kinetic energy, up to the
  // step error of ODE's semi-implicit Euler under a force that changes from step to step: the
  // kinetic energy gains m a_k^2 h^2 / 2 per step more than the trapezoid of the power says, in
  // all (h / 2) m * integral(a^2 dt). The balance error is that, and halves with the step.
  const double ek = 0.5 * mass * dv * dv;
  EXPECT_NEAR(run.sim().energy().kinetic, ek, 1e-5 * ek);  // and a little internal vibration
  const double predicted = 0.5 * 1e-4 * mass * squareIntegralOfHalfSine();
  EXPECT_NEAR(run.sim().energy().error(), predicted, 0.05 * predicted);
  EXPECT_LT(run.sim().energy().error(), 2e-3 * ek);
  ScenarioRun fine(legsim::loadScenario(freeLeg("0.05 ms"), "free_leg.toml", {}));
  fine.run();
  std::printf("  balance error %.3f J at 0.1 ms (predicted %.3f J), %.3f J at 0.05 ms\n",
              run.sim().energy().error(), predicted, fine.sim().energy().error());
  EXPECT_NEAR(fine.sim().energy().error(), 0.5 * predicted, 0.05 * predicted);
}

TEST(CrashPulse, NothingBeforeTheOnset) {
  ScenarioRun run(legsim::loadScenario(freeLeg(), "free_leg.toml", {}));
  run.run(0.005);
  EXPECT_LT(run.sim().system().linearMomentum().norm(), 1e-12);  // round-off of the joints
  EXPECT_EQ(run.value("pulse.delta_v"), 0.0);
}

namespace {

// A free right leg (no gravity) and a 10 kg bolster box 5 mm in front of the knee that intrudes
// 30 mm toward it over 30 ms from 10 ms, then stays.
TEST(CrashPulse, ActsOnAnFeShaftNodeByNodeAsOnItsInertia) {
  // The free leg (no gravity, no ground) with its tibia shaft as an FE mesh from the start. Its
  // internal forces depend on relative positions and velocities only, so a uniform field adds a
  // uniform translation to whatever else the leg does: every node's velocity differs from that of
  // the same run without the pulse by the table's delta-v, up to the integrators' mismatch. ODE
  // moves a body by h v(n+1) per step and the FE's velocity Verlet by h (v(n) + v(n+1)) / 2, so
  // under an acceleration the two drift apart by about h dv / 2, which the knee and ankle
  // contacts then push against: measured 1.41e-3, 7.06e-4, 3.54e-4 m/s at 0.1, 0.05, 0.025 ms
  // steps (first order, 0.7 % of the delta-v here). With the pulse applied at the shaft's centre of
  // mass instead, as before the field reached the nodes, the two rings there took it as a point
  // load: 1.42e-2 m/s at 0.1 ms.
  auto nodeVelocities = [](const std::string& onset, double* dv) {
    std::string text = freeLeg() +
                       "\n[[substructures]]\nregion = \"right.tibia\"\nstart = \"0 ms\"\n"
                       "element_size = \"10 mm\"\n";
    ScenarioRun run(
        legsim::loadScenario(text, "free_leg_fe.toml",
                             {"simulation.end_time=\"6 ms\"", "pulse.onset=\"" + onset + "\""}));
    run.run();
    const auto& elements = run.model().elements;
    size_t i = 0;
    while (elements[i]->name() != "right.tibia_shaft.fe") ++i;
    const auto& shaft = dynamic_cast<const legsim::ShaftSubstructure&>(*elements[i]);
    const double* v = shaft.velocities(run.sim().elementState(i));
    *dv = run.value("pulse.delta_v");
    return std::vector<double>(v, v + 3 * shaft.nodeCount());
  };
  double dv = 0.0, none = 0.0;
  const std::vector<double> pulsed = nodeVelocities("0.05 ms", &dv);
  const std::vector<double> still = nodeVelocities("1 s", &none);
  ASSERT_EQ(none, 0.0);
  ASSERT_GT(dv, 0.05);  // 6 ms of the half-sine
  double spread = 0.0;
  for (size_t k = 0; k < pulsed.size(); k += 3)
    spread = std::max(
        spread, (legsim::Vec3(pulsed[k], pulsed[k + 1], pulsed[k + 2]) -
                 legsim::Vec3(still[k], still[k + 1], still[k + 2]) - dv * legsim::Vec3::UnitX())
                    .norm());
  std::printf("  FE tibia under the pulse: delta-v %.5f m/s, largest node deviation %.2e m/s\n", dv,
              spread);
  EXPECT_LT(spread, 0.01 * dv);
}

const char* kBolster = R"(
[simulation]
name = "bolster"
end_time = "60 ms"
time_step = "0.1 ms"
gravity = "0 0 0 m/s^2"

[model]
legs = "right"
pelvis = false

[posture.right]
hip_flexion = "90 deg"
knee_flexion = "90 deg"

[[impactors]]
name = "bolster"
mass = "10 kg"
shape = "box"
size = "60 150 400 mm"
direction = "0 0 -1"
aim_landmark = "right.knee_centre"
gap = "5 mm"

[impactors.pad]
deflection = "0 10 20 mm"
force = "0 2 6 kN"

[impactors.intrusion]
onset = "10 ms"
time = "0 30 ms"
displacement = "0 30 mm"
)";

}  // namespace

TEST(Intrusion, KneeBolsterFollowsItsTableAndPushesTheKnee) {
  ScenarioRun run(legsim::loadScenario(kBolster, "bolster.toml", {}));
  const int body = run.model().findBody("bolster");
  const legsim::Vec3 p0 = run.model().bodies[body].p_WB;
  double worst = 0.0;
  run.run(-1.0, [&](const legsim::Simulation& sim) {
    const double t = sim.time(), s = t < 0.010 ? 0.0 : std::min(0.030, t - 0.010);
    const legsim::Vec3 expected = p0 + legsim::Vec3(0, 0, -s);
    worst = std::max(worst, (sim.system().p_WB(body) - expected).norm());
  });
  std::printf(
      "  largest deviation from the table %.2e m, peak bolster force %.0f N, balance %.2e "
      "of %.1f J\n",
      worst, run.peak("bolster.force").maxValue, run.sim().energy().error(),
      run.sim().energyScale());
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(run.value("bolster.intrusion"), 0.030, 1e-15);
  EXPECT_GT(run.peak("bolster.force").maxValue, 100.0);  // it closed the 5 mm gap and pressed
  EXPECT_LT(std::abs(run.sim().energy().error()), 0.01 * run.sim().energyScale());
}

namespace {

// The pressed foot of tests/analytic/test_brake_pedal.cpp on a plate or a pedal whose base
// intrudes 20 mm toward the foot.
using legsim::testing::pressedFoot;

const char* kIntrusion = R"(
direction = "0 1 0"
time = "0 20 80 ms"
displacement = "0 0 20 mm"
)";

std::string plate(bool intrudes) {
  return std::string(R"(
[[plates]]
name = "toe_pan"
normal = "0 1 0"
touch_soles = true
friction = 0.6
)") + (intrudes ? std::string("[plates.intrusion]") + kIntrusion : "");
}

std::string pedal(bool intrudes) {
  return std::string(R"(
[pedal]
normal = "0 1 0"
stiffness = "50 kN/m"
damping = "500 N*s/m"
friction = 0.6
)") + (intrudes ? std::string("[pedal.intrusion]") + kIntrusion : "");
}

// The foot's height averaged over the run's last 100 ms (the free leg keeps swinging on it).
double footHeight(const std::string& support) {
  ScenarioRun run(legsim::loadScenario(pressedFoot(support), "foot.toml", {}));
  const int foot = run.model().findBody("right.foot");
  double sum = 0.0;
  int samples = 0;
  run.run(-1.0, [&](const legsim::Simulation& sim) {
    if (sim.time() < run.model().endTime - 0.1) return;
    sum += sim.system().p_WB(foot).y(), ++samples;
  });
  return sum / samples;
}

}  // namespace

TEST(Intrusion, PlateFollowsItsTableAndLiftsTheFoot) {
  ScenarioRun run(legsim::loadScenario(pressedFoot(plate(true)), "foot.toml", {}));
  const int body = run.model().findBody("toe_pan");
  double worst = 0.0;
  run.run(-1.0, [&](const legsim::Simulation& sim) {
    const double t = sim.time(), s = t < 0.020 ? 0.0 : 0.020 * std::min(1.0, (t - 0.020) / 0.060);
    worst = std::max(worst, (sim.system().p_WB(body) - legsim::Vec3(0, s, 0)).norm());
  });
  const double lift =
      run.sim().system().p_WB(run.model().findBody("right.foot")).y() - footHeight(plate(false));
  std::printf(
      "  plate off its table by at most %.2e m; foot lifted %.4f mm; balance %.2e of %.1f J\n",
      worst, lift * 1e3, run.sim().energy().error(), run.sim().energyScale());
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(lift, 0.020, 1e-4);
  EXPECT_LT(std::abs(run.sim().energy().error()), 0.01 * run.sim().energyScale());
}

// The free leg (no pelvis, no gravity) keeps swinging on the foot after the base has stopped, and
// its inertia adds some +-30 N to the pedal force at any instant: force, travel and lift are
// averaged over the last 100 ms (the instant at 400 ms had passed by chance).
TEST(Intrusion, PedalMovesWithItsBaseAndItsSpringStillCarriesThePress) {
  ScenarioRun run(legsim::loadScenario(pressedFoot(pedal(true)), "foot.toml", {}));
  const int foot = run.model().findBody("right.foot");
  double force = 0.0, travel = 0.0, height = 0.0;
  int samples = 0;
  run.run(-1.0, [&](const legsim::Simulation& sim) {
    if (sim.time() < run.model().endTime - 0.1) return;
    force += run.value("pedal.force"), travel += run.value("pedal.travel");
    height += sim.system().p_WB(foot).y();
    ++samples;
  });
  force /= samples, travel /= samples, height /= samples;
  const auto& sys = run.sim().system();
  const double base = sys.p_WB(run.model().findBody("pedal_base")).y() -
                      run.model().bodies[run.model().findBody("pedal_base")].p_WB.y();
  const double lift = height - footHeight(pedal(false));
  std::printf(
      "  base moved %.4f mm; over the last 100 ms: foot lifted %.4f mm, pedal force %.2f N, "
      "travel %.3f mm; balance %.2e of %.1f J\n",
      base * 1e3, lift * 1e3, force, travel * 1e3, run.sim().energy().error(),
      run.sim().energyScale());
  EXPECT_NEAR(base, 0.020, 1e-12);
  EXPECT_NEAR(lift, 0.020, 1e-4);
  EXPECT_NEAR(force, 500.0, 5.0);
  EXPECT_NEAR(travel, 0.010, 1e-4);
  EXPECT_LT(std::abs(run.sim().energy().error()), 0.01 * run.sim().energyScale());
}
