#pragma once
// The rigid core: one ODE world holding every rigid body. ODE's bodies are the rigid state
// (design.md §2): there is no second copy. Bodies are addressed by index; index kGround is the
// fixed world.
//
// ODE wants a body's origin at its centre of mass, while anatomical data give points in a bone
// frame B (origin at a joint centre). Each body therefore keeps p_BCom, and every query here takes
// and returns points in the anatomical frame B.
#include <ode/ode.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/Math.h"

namespace legsim {

constexpr int kGround = -1;

// Initialises ODE once per process (thread-safe; every RigidSystem calls it). A thread other than
// the first to use ODE also needs dAllocateODEDataForThread (sweep/OdeThread.h).
void initialiseOde();

struct BodyInertia {
  double mass = 0.0;           // kg
  Vec3 p_BCom = Vec3::Zero();  // centre of mass in the body frame B, m
  Mat3 I_Com = Mat3::Zero();   // inertia about the CoM in B axes, kg m^2
};

class RigidSystem {
 public:
  explicit RigidSystem(const Vec3& gravity_W);
  ~RigidSystem();
  RigidSystem(const RigidSystem&) = delete;
  RigidSystem& operator=(const RigidSystem&) = delete;

  // Adds a body whose frame B sits at p_WB with orientation R_WB. Returns its index.
  int addBody(const std::string& name, const BodyInertia& inertia, const Vec3& p_WB,
              const Mat3& R_WB);
  int bodyCount() const { return static_cast<int>(bodies_.size()); }
  const std::string& bodyName(int b) const { return bodies_[b].name; }
  int findBody(const std::string& name) const;  // -2 when absent
  static int indexOf(dBodyID id) {
    return static_cast<int>(reinterpret_cast<intptr_t>(dBodyGetData(id)));
  }
  dBodyID odeBody(int b) const { return b == kGround ? nullptr : bodies_[b].id; }
  dWorldID world() const { return world_; }
  const Vec3& gravity() const { return gravity_; }
  // A uniform inertial acceleration field (the crash pulse in the compartment frame, ADR 0015),
  // set by the element that applies it to the rigid bodies at each step. Bodies captured by an FE
  // substructure are not given it as a force: the substructure applies it to its nodes, as it
  // does gravity, so that the load is distributed over the mesh as the inertia is.
  void setFieldAcceleration(const Vec3& a_W) { field_ = a_W; }
  const Vec3& fieldAcceleration() const { return field_; }
  const BodyInertia& inertia(int b) const { return bodies_[b].inertia; }

  // Kinematics (kGround gives the identity frame at rest).
  Mat3 R_WB(int b) const;
  Vec3 p_WB(int b) const;                             // body-frame origin in W
  Vec3 pointWorld(int b, const Vec3& p_BQ) const;     // p_WQ
  Vec3 pointVelocity(int b, const Vec3& p_BQ) const;  // v_WQ
  Vec3 comPosition(int b) const;                      // p_WCom
  Vec3 comVelocity(int b) const;
  Vec3 angularVelocity(int b) const;  // w_WB, expressed in W
  // Mobility of the body's material point at p_WQ along the unit direction d_W: the velocity change
  // along d per unit impulse along d, 1/m + (r x d) . I_W^-1 (r x d) (the inverse of the point's
  // effective mass). Zero for the ground and for kinematic or captured bodies, which forces do not
  // move in ODE.
  double pointMobility(int b, const Vec3& p_WQ, const Vec3& d_W) const;

  // State setters used while placing the model and by prescribed motions.
  void setPose(int b, const Vec3& p_WB, const Mat3& R_WB);
  void setVelocity(int b, const Vec3& v_WCom, const Vec3& w_WB);
  void setKinematic(int b, bool kinematic);  // moves with its set velocity, unaffected by forces
  void setGravity(int b, bool on);           // whether gravity acts on the body (default on)
  // Gives a body new mass properties (mass moving between a body and FE nodes at a switch); the
  // frame's pose and the velocity of its points are kept. A kinematic body stays kinematic.
  void setInertia(int b, const BodyInertia& inertia);

  // Forces: added for the coming step; ODE clears them after each step. No-ops on kGround.
  void addForceAtPoint(int b, const Vec3& f_W, const Vec3& p_WQ);
  void addTorque(int b, const Vec3& t_W);

  // Optional log of the forces applied to chosen bodies over a step, for virtual load cells inside
  // a body (injury/FemurSections.h). Off by default; logging a body reserves room once, so that a
  // step does not allocate. beginForceLog(h) starts a step: it clears the entries and keeps the
  // logged bodies' velocities at the step start (h = 0 until the first step).
  struct AppliedForce {
    Vec3 f_W, p_W;  // force and its point; for a couple, f_W is the torque and p_W unused
    bool couple = false;
  };
  struct ForceLog {
    std::vector<AppliedForce> forces;
    Vec3 v0 = Vec3::Zero(), w0 = Vec3::Zero();  // CoM and angular velocity at the step start
    double h = 0.0;                             // the step, s (0: no step yet)
  };
  void logAppliedForces(int b);
  void beginForceLog(double h);
  const ForceLog* forceLog(int b) const;  // nullptr when b is not logged
  bool gravityActs(int b) const;

  // While a body is replaced by a deformable substructure (design.md §3) it is a kinematic shadow
  // that follows the substructure; the forces and torques elements add to it are captured in its
  // force log, for the substructure to take, and do not reach ODE. Captured bodies are left out of
  // the energy and momentum sums (the substructure reports its own).
  void setCaptured(int b, bool on);
  bool captured(int b) const { return b != kGround && bodies_[b].captured; }

  // Energy of the rigid bodies: kinetic, and potential of gravity relative to the world origin.
  double kineticEnergy() const;
  double kineticEnergy(int body) const;  // 0 for a prescribed body
  double gravityPotential() const;
  Vec3 linearMomentum() const;
  Vec3 angularMomentum(const Vec3& p_WO) const;  // about the point O
  bool finite() const;                           // every position, orientation and velocity finite

 private:
  struct Body {
    std::string name;
    dBodyID id;
    BodyInertia inertia;
    int log = -1;  // index into logs_, -1 when not logged
    bool captured = false;
  };
  void record(int b, const Vec3& f, const Vec3& p, bool couple);
  dWorldID world_;
  // The world's own stepping "threading implementation": ODE's default one is a single object
  // shared by every world and not safe to step from two threads at once (ode/objects.h,
  // dWorldSetStepThreadingImplementation), which parallel sweeps do.
  dThreadingImplementationID threading_;
  Vec3 gravity_;
  Vec3 field_ = Vec3::Zero();
  std::vector<Body> bodies_;
  std::vector<ForceLog> logs_;
};

}  // namespace legsim
