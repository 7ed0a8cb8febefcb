#pragma once
// Posing a joint's secondary degrees of freedom at rest: a set of bodies (the tibia and the foot,
// or the patella) is moved rigidly, with the primary angle (the knee flexion) held, to the nearest
// pose at which the elastic energy of the joint's ligaments and contacts, less the work of a small
// posing load, is at a minimum, i.e. where the joint's passive forces are in equilibrium. This is
// the rule of passive-flexion knee models (Blankevoort & Huiskes 1991; the Lenhart 2015 model's
// secondary coordinates settle the same way) applied to this model's geometry.
#include <functional>
#include <string>
#include <vector>

#include "core/Model.h"

namespace legsim {

// Energy (J) of further passive forces on the moved set as a function of the bodies' poses (e.g.
// the muscles' static tensions), added to the elements' stored energy.
using PoseEnergyTerm = std::function<double(const RigidSystem& sys)>;

struct PosingProblem {
  std::vector<int> bodies;  // moved together as one rigid set
  Vec3 pivot_W = Vec3::Zero();
  Mat3 axes_W = Mat3::Identity();  // columns: translation and rotation directions
  std::array<bool, 3> turns{};     // which of the three axes the set may turn about
  std::vector<int> elements;       // model element indices whose stored energy is minimised
  Vec3 load_W = Vec3::Zero();      // constant posing force on the set (work -F.u)
  double tether = 0.0;   // N/m: spring to the starting pose (rotations at 50 mm from the pivot)
  PoseEnergyTerm extra;  // optional
};

struct PosingResult {
  Vec3 translation = Vec3::Zero();  // m, world
  Vec3 rotation = Vec3::Zero();     // rad, about axes_W's columns
  double energy = 0.0;              // J at the minimum (stored less the load's work)
  double residual = 0.0;            // largest generalised force left, N (torques per 50 mm)
  int iterations = 0;
};

// Moves the bodies' initial poses in the model to the minimum found from the current pose
// (quasi-Newton, BFGS, numerical gradients).
PosingResult settlePose(Model& m, const PosingProblem& p);

// One knee's bodies (model indices); its elements are found by name ("<prefix>MCL", ...).
struct KneeBodies {
  std::string prefix;  // "right." or "left."
  int tibia[3]{};      // proximal, shaft, distal: one frame at the knee centre
  int foot = -2;       // -2: no foot
  int patella = 0;
  int femur = 0;  // the distal femur: the patella is posed in its axes
};

struct KneeRest {
  PosingResult tibia, patella;
  Vec3 tibiaShift_T = Vec3::Zero();  // the tibia's translation in its starting frame, m
};

// The tibia's posing problem without load or tether: the tibia's pieces (and the foot) moved
// about the tibial knee centre in its axes, turning in varus-valgus and axially with the flexion
// held, against the knee's ligaments, condyle contacts and stops. poseKneeAtRest adds its posing
// load and tether; a laxity analysis adds its test load
// (tests/validation/test_knee_restraints.cpp).
PosingProblem tibiaPosingProblem(const Model& m, const KneeBodies& k);

// The knee at rest for its flexion (ADR 0011): the tibia (with the foot) moved, its flexion held,
// to where its ligaments, condyle contacts and knee stops are in equilibrium with a 5 N posing load
// along its axis; then the patella to where its tendon, ligaments and contact are. `tibiaExtra`
// adds passive forces on the tibia (the muscles' tensions at their starting activations, ADR 0018);
// the patella stays passive: its trochlea box is placed from its starting pose, and posed under
// the quadriceps' tension it moved 31 mm proximally in the gait swing, to the box's top edge.
KneeRest poseKneeAtRest(Model& m, const KneeBodies& k, const PoseEnergyTerm& tibiaExtra = {});

// "<what> at 60.0 deg of flexion: tibia moved by (...) mm in its frame, turned ... deg ..."
std::string kneePosingNote(const std::string& what, double flexion, const KneeRest& rest);

}  // namespace legsim
