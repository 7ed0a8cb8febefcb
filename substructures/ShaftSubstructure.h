#pragma once
// The FE substructure of a long-bone shaft in the rigid model (design.md §3, issue 4 item 5):
// inside its window the shaft piece is the FE mesh and the two epiphysis pieces move with it.
// The mesh's end node sets are tied to the epiphyses (tied nodes follow the body; the mesh's
// reaction goes onto the body as a force and a torque at every FE substep). The epiphyses are
// rigid bodies advanced in the same substeps (core/Substructure.h says why), under the loads the
// other elements put on them at the start of the rigid step, held over it. Loads on the shaft
// (muscles, contacts) are spread over the free outer nodes of the two nearest node rings with
// their moment kept; after erosion only over nodes with an intact element, which the shaft's
// shadow follows (docs/fe.md, "After a fracture"). In ODE, all three pieces are kinematic shadows
// placed where this element has them at every step start.
//
// Mass: the shaft body's mass, centre of mass and inertia are set at build time to the lumped
// mass of the mesh's free nodes, the bone's own plus the segment piece's soft tissue spread over
// them in proportion to the bone mass (addShaftSubstructure). Switch-in sets v + w x r on the
// nodes; switch-out gives the body the mesh's linear and angular momentum: both conserve
// momentum exactly (tests/unit/test_shaft_substructure.cpp).
// The epiphyses' inertia is taken from the bodies at switch-in and kept in the history: they lend
// the knee fibres' nodes' mass while active (lendsMass, setBodyMotion; ADR 0016).
//
// Nodes advance by central differences (velocity Verlet; internal forces at the half-step
// velocity, as LS-DYNA) with the stable step of the mesh, inside the multirate step of
// core/ContinuousState.h.
#include <memory>
#include <string>
#include <vector>

#include "core/Substructure.h"
#include "injury/FemurSections.h"
#include "substructures/FeModel.h"
#include "substructures/FeSection.h"
#include "substructures/NodeRings.h"

namespace legsim {

struct ShaftWindow {
  double start = 0.0;  // s
  double end = 1e300;  // s; the rigid shaft is restored then
};

struct ShaftSubstructureSpec {
  std::string name;                   // e.g. "right.femur_shaft.fe"
  std::shared_ptr<const FeModel> fe;  // reference positions in the bone frame of the pieces
                                      // (built by addShaftSubstructure)
  int shaft = -1, proximal = -1, distal = -1;  // body indices
  int upperFixture = -1, lowerFixture = -1;    // glue joints: proximal-shaft, shaft-distal
  ShaftWindow window;
  std::vector<double> nodeMass;  // kg per node: bone plus spread soft tissue; 0 on tied nodes
  BodyInertia inertia;           // the free nodes' lumped inertia in the bone frame (= the shaft
                                 // body's, set by addShaftSubstructure)
  Vec3 gravity = Vec3::Zero();   // m/s^2
  // A rig slider on one epiphysis (the Kajzer rig's femur, held at the hip and free along its
  // axis): in the window the piece moves along axis_W only and keeps its orientation (the
  // constraint impulse is taken out after each kick); the ODE joint is released with the glue
  // joints and reads the constraint's mean reaction. fixture -1: none.
  struct Slider {
    int fixture = -1;             // model fixture index
    int tie = -1;                 // 0 proximal, 1 distal
    Vec3 axis_W = Vec3::UnitY();  // unit, world
  } slider;
  // Section loads that replace the rigid-mode ones inside the window (the femur's 16 sections,
  // injury/FemurSections.h: same names, places and conventions); count 0: none.
  ShaftSectionsSpec sections = [] {
    ShaftSectionsSpec s;
    s.count = 0;
    return s;
  }();
};

class ShaftSubstructure final : public Substructure {
 public:
  explicit ShaftSubstructure(ShaftSubstructureSpec spec);
  ~ShaftSubstructure() override;

  const FeModel& fe() const { return *spec_.fe; }
  int nodeCount() const { return spec_.fe->nodeCount(); }

  // Substructure
  const std::vector<int>& replacedBodies() const override { return bodies_; }
  const std::vector<int>& releasedFixtures() const override { return fixtures_; }
  bool isActive(const double* history) const override;
  bool wantsSwitchIn(double t, const RigidSystem& sys, const double* history) const override;
  bool wantsSwitchOut(double t, const RigidSystem& sys, const double* history) const override;
  void switchIn(double t, const RigidSystem& sys, double* history, double* y) const override;
  std::vector<RigidBodyState> switchOut(double t, const RigidSystem& sys, double* history,
                                        const double* y) const override;
  void endStep(const double* y, double* history) const override;
  void fixtureWrench(int k, const RigidSystem& sys, const double* history,
                     dJointFeedback& out) const override;
  // The epiphyses lend mass (the knee fibres' nodes'); their inertia, taken from the bodies at
  // switch-in, is kept in the history.
  bool lendsMass(int b) const override;
  BodyMotion bodyMotion(int b, const double* history, const double* y) const override;
  void setBodyMotion(int b, const BodyMotion& motion, RigidSystem& sys, double* history,
                     double* y) const override;
  void placeShadows(RigidSystem& sys, const double* history, const double* y) const override;

  // ForceElement
  int historySize() const override;
  void initHistory(const RigidSystem& sys, double* history) const override;
  EnergyReport apply(RigidSystem& sys, double* history, const StepContext& ctx) const override;
  int stateSize() const override { return 6 * nodeCount() + 13 * kTies; }
  void initState(const RigidSystem& sys, const double* history, double* y) const override;
  void stateDerivative(double t, const double* y, const double* history,
                       double* ydot) const override;
  bool hasFastState() const override { return true; }
  void evolveFast(double t0, double t1, double* y, double* history,
                  const RigidSystem& sys) const override;
  void listChannels(std::vector<ChannelSpec>& out) const override;
  void sampleChannels(const double* history, double* out) const override;
  void listEvents(const double* history, std::vector<ElementEvent>& out) const override;
  std::vector<std::string> supersededChannels() const override;
  void supersedeChannels(const double* history, double* out) const override;

  // Linear and angular momentum (about p_WO) of the free nodes and the epiphyses in state y.
  Vec3 linearMomentum(const double* y, const double* history) const;
  Vec3 angularMomentum(const double* y, const double* history, const Vec3& p_WO) const;
  // Positions and velocities of the nodes in y (3 * nodes each).
  static const double* positions(const double* y) { return y; }
  const double* velocities(const double* y) const { return y + 3 * nodeCount(); }
  const double* feHistory(const double* history) const;
  // The reference positions carried by the mesh's best-fit rigid motion (3 * nodes): x minus
  // these is the deformation.
  void calcRigidReference(const double* y, double* out) const;

 private:
  static constexpr int kTies = 2;  // proximal, distal
  // Fixture indices in releasedFixtures(): the upper and lower glue, then the rig slider if any.
  static constexpr int kSliderFixture = 2;
  struct Layout;
  struct Tie {
    int body;
    std::vector<int> nodes;
  };
  void fitRigidMotion(const double* y, RigidBodyState& out, const std::vector<double>& mass) const;
  void fitShadow(const double* y, const double* history, RigidBodyState& out) const;
  RigidBodyState epiphysisState(const double* y, const double* history, int k) const;
  BodyInertia tieInertia(const double* history, int k) const;
  double tieMass(const double* history, int k) const;  // per substep: no BodyInertia copy
  void setTieInertia(double* history, int k, const BodyInertia& in) const;
  int tieOf(int body) const;  // the tie whose body this is, -1 none
  double* part(double* y, int k) const;
  const double* part(const double* y, int k) const;
  void moveTiedNodes(const double* y, const double* history, double* x, double* v,
                     bool positions = true) const;
  void sumTieReaction(const double* y, double* history) const;
  void kick(double dt, double* y, double* history) const;
  void holdOnSlider(double* piece, double mass, double* history) const;
  void drift(double dt, double* y, const double* history) const;
  double storedEnergy(const double* y, const double* history) const;
  // The ring coupling's energy error (docs/fe.md, "After a fracture"): the loads on the shaft
  // act on the nodes, their elements book them at the shadow's motion.
  double shadowWork(const RigidSystem& sys) const;
  double loadPower(const double* y, const double* history) const;

  ShaftSubstructureSpec spec_;
  std::vector<int> bodies_;  // shaft, proximal, distal
  std::vector<int> fixtures_;
  std::vector<Tie> ties_;                    // proximal, distal
  std::vector<char> free_;                   // per node: not tied
  std::unique_ptr<NodeRingCoupling> rings_;  // loads on the shaft onto the mesh
  Vec3 axis_B_;                              // unit shaft axis, proximal to distal, bone frame
  double freeMass_ = 0.0;
  std::vector<FeSection> sections_;  // interior sections 2 .. count-1; the end ones are the ties
  void calcSectionLoads(const double* y, double* history) const;
  std::unique_ptr<Layout> layout_;
};

// Builds the substructure of `shaft` (a body of the model) between the bodies `proximal` and
// `distal`, gives the shaft body the free nodes' lumped mass (bone plus its soft tissue) and adds
// the element to the model. Throws InputError when the mesh is heavier than the segment piece or
// a rig fixture holds one of the pieces (it would stop acting on a kinematic shadow).
struct Model;
void addShaftSubstructure(Model& model, ShaftSubstructureSpec spec, FeModelSpec fe);

}  // namespace legsim
