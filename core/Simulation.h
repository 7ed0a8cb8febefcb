#pragma once
// One run of a Model. The Simulation owns the state: the ODE world (rigid bodies), the elements'
// history array, the contact joints of the current step and the energy accumulators. One step is a
// fixed series of stages: contacts -> forces -> rigid integration -> bookkeeping -> outputs.
#include <functional>
#include <memory>
#include <vector>

#include "core/ContinuousState.h"
#include "core/EvaluationWindow.h"
#include "core/GlueFracture.h"
#include "core/Model.h"
#include "core/PeakDetector.h"

namespace legsim {

class Substructure;

// Energy terms of the balance  E_kin + E_grav + stored + dissipated - W_input - W_constraint = E_0.
struct EnergyBalance {
  double kinetic = 0.0, gravity = 0.0, stored = 0.0;
  double dissipated = 0.0;       // viscous, integrated over the steps
  double dissipatedState = 0.0;  // hysteresis and damage, a function of the elements' history
  double inputWork = 0.0;        // by applied loads
  double constraintWork = 0.0;   // by ODE joints and contacts (rig fixtures, ground, glue)
  double initial = 0.0;          // E_kin + E_grav + stored at t = 0
  double total() const {
    return kinetic + gravity + stored + dissipated + dissipatedState - inputWork - constraintWork;
  }
  double error() const { return total() - initial; }
};

class Simulation {
 public:
  explicit Simulation(const Model& model);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const Model& model() const { return model_; }
  RigidSystem& system() { return *sys_; }
  const RigidSystem& system() const { return *sys_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  const EnergyBalance& energy() const { return energy_; }
  const std::vector<double>& history() const { return history_; }
  // Element i's slices of the history and of the continuous state.
  const double* elementHistory(size_t i) const { return history_.data() + historyOffset_[i]; }
  const double* elementState(size_t i) const { return continuous_->data() + stateOffset_[i]; }
  ChannelRecorder& recorder() { return recorder_; }
  const ChannelRecorder& recorder() const { return recorder_; }

  // Advances one fixed step. Throws DivergenceError on NaN or energy growth. The energy balance
  // is closed at the start of each step (the state at time() - h after it); run() closes the last.
  void step();
  void closeEnergyAtEnd();
  // Runs to the model's end time, writing channels at the output interval when the recorder is
  // open. progress(t), when given, is called after every step, so that a run whose steps are slow
  // (an FE run: 10-100 ms a step) still reports; it should cost no more than a clock read when it
  // has nothing to show (core/RunProgress.h).
  // onStep(sim), when given, is called after every step (field outputs such as VTK frames).
  void run(const std::function<void(double)>& progress = {},
           const std::function<void(const Simulation&)>& onStep = {});

  std::vector<ElementEvent> events() const;
  // The evaluation window: closes the recorder's window peaks when it ends (ADR 0021).
  const EvaluationWindow& window() const { return *window_; }
  // Energy scale of the run, for relative balance errors: largest kinetic energy seen plus the
  // magnitudes of the work terms, J.
  double energyScale() const { return energyScale_; }
  const std::vector<dJointFeedback>& fixtureFeedback() const { return fixtureFeedback_; }

 private:
  void createFixtures();
  void createContinuousState();
  StepContext context(size_t element) const;
  void createContactJoints();
  void sampleChannels();
  EnergyReport applyElements(std::vector<double>& history);
  // Throws the DivergenceError naming the element that put a bad load on `body` (the elements
  // re-applied on a copy of the history).
  [[noreturn]] void reportBadLoad(int body, std::vector<double> history);
  [[noreturn]] void reportEnergyGrowth(double balance) const;
  void advance();  // the body of step()
  void closeEnergyBalance(const EnergyReport& now);
  void accountConstraintWork();
  void applyReleases();
  void switchSubstructures();
  void switchIn(int element);
  void switchOut(int element);
  void placeShadows();
  void exchangeMass(int element, bool in);
  void refixGlue(const std::vector<int>& bodies);
  const Substructure& substructure(int element) const;
  void endSubstructureSteps();
  void supersedeChannels();
  double prescribedBodyPower();

  const Model& model_;
  std::unique_ptr<RigidSystem> sys_;
  std::vector<double> history_;     // all elements' history, concatenated
  std::vector<int> historyOffset_;  // per element
  std::vector<int> stateOffset_;    // per element, into the continuous state
  std::vector<int> applyOrder_;     // substructures first: they place their shadow bodies
  std::vector<int> substructures_;  // element indices of the Substructure elements
  std::vector<int> supersededBy_;   // per element: the substructure (element index) standing in
                                    // for it while active, -1 none
  std::vector<std::vector<int>> superseded_;  // per substructure: recorder channels it replaces
  std::vector<double> supersedeScratch_;
  std::unique_ptr<ContinuousState> continuous_;
  std::vector<dJointID> fixtureJoints_;
  std::vector<dJointFeedback> fixtureFeedback_;
  // Owned here, so that a constructor that throws (a non-finite initial load) does not leak it
  // (found by the fuzzer, docs/fuzzing.md); destroyed before sys_'s world.
  struct JointGroupDestroy {
    void operator()(dxJointGroup* g) const { dJointGroupDestroy(g); }
  };
  std::unique_ptr<dxJointGroup, JointGroupDestroy> contactGroup_;
  std::vector<dJointID> contactJoints_;
  std::vector<dJointFeedback> contactFeedback_;
  std::vector<int> contactPair_;       // friction pair of each contact joint of this step
  std::vector<Vec3> contactNormal_;    // its normal, pointing into body a (the sole)
  std::vector<int> reactionFixtures_;  // rig fixtures (not glue) with a reaction channel
  std::vector<int> releaseChannel_;    // per release rule
  std::vector<PeakDetector> releasePeak_;
  std::vector<double> contactForce_;  // total contact force per friction pair in the last step, N
  std::vector<Vec3> v0_, w0_;         // body velocities at the start of the step
  ChannelRecorder recorder_;
  std::unique_ptr<EvaluationWindow> window_;
  std::unique_ptr<GlueFractures> fractures_;  // rigid-mode bone fracture (ADR 0022)
  int fractureChannels_ = 0;                  // the last channels before the energy ones
  std::vector<int> channelOffset_;            // per element, then per probe
  EnergyBalance energy_;
  EnergyReport lastPowers_;  // element powers at the last closed time of the balance
  long lastClosedStep_ = -1;
  double closedBalance_ = 0.0;  // energy_.error() when the balance was last closed
  double energyScale_ = 0.0;
  double time_ = 0.0;
  long steps_ = 0;
};

}  // namespace legsim
