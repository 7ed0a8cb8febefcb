#pragma once
// The Model: everything a run needs, built once from a scenario and immutable afterwards, so that a
// sweep can share it between runs. It holds no state: bodies are described by their initial pose
// and velocity; elements keep their memory in the Simulation's history array.
#include <memory>
#include <string>
#include <vector>

#include "core/EvaluationWindow.h"
#include "core/ForceElement.h"
#include "core/Probe.h"
#include "core/ScenarioSource.h"
#include "rigid/Fixtures.h"
#include "rigid/FrictionContact.h"

namespace legsim {

struct BodySpec {
  std::string name;
  BodyInertia inertia;
  Vec3 p_WB = Vec3::Zero();      // initial frame origin, m
  Mat3 R_WB = Mat3::Identity();  // initial orientation
  Vec3 v_WCom = Vec3::Zero();    // initial CoM velocity, m/s
  Vec3 w_WB = Vec3::Zero();      // initial angular velocity, rad/s
  bool kinematic = false;        // prescribed: moves at its initial velocity whatever the forces
  bool gravity = true;           // false: a guided body (an impactor on rails) that gravity ignores
  bool logForces = false;        // keep a log of the forces applied to it (RigidSystem::forceLog)
};

// Channel names that the summary reports first (the headline injury measures of the scenario).
struct HeadlineChannel {
  std::string channel;      // e.g. "impactor.force"
  std::string label;        // e.g. "peak impactor force"
  bool useMinimum = false;  // report the most negative value instead of the largest
};

// A reference curve or corridor for a channel (scenario [[references]]): drawn in report.html, and
// rated by ISO/TS 18571 in summary.json when it is a single curve (injury/ReferenceRating.h).
struct ReferenceSpec {
  std::string channel;  // e.g. "impactor.force"
  std::string file;     // as named in the scenario, for messages and the report
  std::string source;   // where the data come from
  int cfc = 0;          // SAE J211 class the channel is filtered with before rating (0: none)
  std::string text;     // the CSV text (time and value, or time, lower and upper)
};

struct Model {
  std::string name;                   // scenario name
  std::string description;            // what it reproduces and the source, as written
  ScenarioSource source;              // the file, its hash and the overrides applied
  Vec3 gravity = Vec3(0, -9.81, 0);   // m/s^2
  double timeStep = 1e-4;             // s, fixed ODE step
  double endTime = 0.1;               // s
  double outputInterval = 1e-3;       // s
  double fieldOutputInterval = 1e-3;  // s, between VTK frames of active FE substructures
  double energyTolerance = 0.25;      // balance error / energy scale beyond which a run is stopped

  std::vector<BodySpec> bodies;
  std::vector<std::unique_ptr<ForceElement>> elements;
  std::vector<FixtureSpec> fixtures;
  std::vector<FrictionContactPair> frictionContacts;
  std::vector<std::unique_ptr<Probe>> probes;
  std::vector<HeadlineChannel> headlines;
  // When each impactor, moving in a straight line at its initial speed, first touches the skin
  // (gap / speed, within the 0.5 mm placement step), s: for windows that open before contact.
  std::vector<double> contactOnsets;
  // Releases triggered by a channel's peak: once |channel| has exceeded `threshold` and fallen back
  // below `fraction` of its largest value, the listed elements are released
  // (ForceElement::release).
  struct ReleaseRule {
    std::string channel;
    double threshold = 0.0, fraction = 0.95;
    std::vector<int> elements;
  };
  std::vector<ReleaseRule> releases;
  // What the builder decided that a user should know (e.g. a muscle's tendon added to fit the
  // geometry); written to run.log and summary.json.
  std::vector<std::string> notes;
  std::vector<ReferenceSpec> references;
  EvaluationWindowSpec window;  // where the criteria and peaks are read ([criteria], ADR 0021)

  int findBody(const std::string& body) const;  // -2 when absent
};

// A rigid system holding the model's bodies at their initial pose and velocity (no joints, no
// forces): the Simulation's starting state, and a scratch system for geometric set-up queries.
std::unique_ptr<RigidSystem> makeInitialSystem(const Model& model);

}  // namespace legsim
