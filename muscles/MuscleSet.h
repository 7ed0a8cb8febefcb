#pragma once
// Muscle sets as data (data/muscles/*.csv, each naming its source): set A, the 40 Hill bars of
// Soni 2006 (F_max at 70 N/cm^2, whole-bar optimal lengths, standing activations); set B, the 22
// muscles of Mo 2018 (F_max at 0.5 MPa) with Rajagopal 2016 fibre lengths, tendons and pennation.
// A set is built onto every leg of the model with a pre-impact muscle state (Soni 2007):
//   S1 unaware: quiet-standing activations N_a, stretch reflex on;
//   S2 bracing: activation 1.0 in every muscle, reflex off;
//   S3 cadaver: activation 0.005 in every muscle, reflex off.
#include <map>
#include <string>
#include <vector>

#include "muscles/HillMuscle.h"
#include "rigid/LowerLimb.h"

namespace legsim {

enum class MuscleState { Unaware, Bracing, Cadaver };

struct MuscleSetOptions {
  std::string set;  // "soni2006_set_a" or "mo2018_set_b"
  MuscleState state = MuscleState::Unaware;
  double reflexThresholdStrain = 0.01;  // S1 only; see HillMuscle.h
  double reflexDelay = 0.020;           // s, Soni 2007
  double reflexExcitation = 1.0;
  double fastFibreFraction = 0.5;  // C_fast of Winters' V_max, the same for every muscle
  // S1: move the standing activations N_a to the nearest static equilibrium (StandingBalance.h).
  bool balanceStanding = true;
  // Elastic tendons (Thelen 2003 law) for every muscle with a tendon; the strain at F_max.
  bool compliantTendons = false;
  double tendonStrainAtMaxForce = 0.049;  // OpenSim's default, which Rajagopal 2016 uses
  // Per-muscle excitation tables (by the set's muscle name), replacing the state's level.
  std::map<std::string, ExcitationProfile> profiles;
};

// The shipped sets and the names of their muscles (for checking scenario keys).
std::vector<std::string> muscleSetNames();
std::vector<std::string> musclesOf(const std::string& set);

// Adds the set's muscles to every leg in `shapes.legs` ("right.vastus_lateralis", ...).
// Throws InputError when the set needs a body the model lacks (the pelvis) or a name is unknown.
void addMuscleSet(const MuscleSetOptions& options, const LowerLimbShapes& shapes, Model& model);

}  // namespace legsim
