#pragma once
// A force element that replaces rigid bodies by a deformable mesh inside a time window
// (design.md §3), or stands in for other force elements there (the knee ligament fibres, which
// replace no body): outside the window it does nothing; inside, its bodies are kinematic shadows in
// ODE that follow the element's own state (their captured loads go onto it, core/RigidSystem.h),
// the fixtures that held them (the glue joints of a long bone) are released, and the element
// advances its state itself as a fast continuous state (ForceElement::evolveFast). The Simulation
// makes the rigid-side changes of a switch; the element decides when and moves its own state.
//
// Why the epiphyses too: a mesh tied to a body is far stiffer than the rigid step can carry
// (a tied ring of bone elements against a 0.3 kg epiphysis has w h of about 10 at h = 0.1 ms), so
// a body tied to the mesh moves with the mesh's substeps; its other loads (ligaments, contacts,
// muscles), evaluated at the start of the rigid step, are held over it as for any body.
#include <ode/ode.h>

#include <vector>

#include "core/ForceElement.h"
#include "core/MassLending.h"

namespace legsim {

// Rigid state a substructure hands back at switch-out.
struct RigidBodyState {
  Vec3 p_WB = Vec3::Zero();
  Mat3 R_WB = Mat3::Identity();
  Vec3 v_WCom = Vec3::Zero();
  Vec3 w_WB = Vec3::Zero();
};

class Substructure : public ForceElement {
 public:
  using ForceElement::ForceElement;

  // The bodies the element moves while active (a long bone: shaft, proximal and distal pieces).
  virtual const std::vector<int>& replacedBodies() const = 0;
  virtual const std::vector<int>& releasedFixtures() const = 0;  // model fixture indices

  virtual bool isActive(const double* history) const = 0;
  // Asked at the start of each step, in and out of the window.
  virtual bool wantsSwitchIn(double t, const RigidSystem& sys, const double* history) const = 0;
  virtual bool wantsSwitchOut(double t, const RigidSystem& sys, const double* history) const = 0;
  // Sets the fast state y from the rigid motion of the replaced bodies (nodes: v + w x r).
  virtual void switchIn(double t, const RigidSystem& sys, double* history, double* y) const = 0;
  // The rigid states of the replaced bodies, in their order, with the element's linear and
  // angular momentum.
  virtual std::vector<RigidBodyState> switchOut(double t, const RigidSystem& sys, double* history,
                                                const double* y) const = 0;
  // Channels of other elements or probes that the element's own values replace while it is active
  // (the rigid-mode femur sections, read from the mesh inside the window), and those values in
  // the same order.
  virtual std::vector<std::string> supersededChannels() const { return {}; }
  virtual void supersedeChannels(const double* /*history*/, double* /*out*/) const {}

  // Force elements of the model (indices into Model::elements) that this element stands in for
  // while active (the rigid knee ligaments of the FE fibres): the Simulation does not apply them
  // then. At switch-in it hands the k-th one's history to takeOver (before switchIn); at
  // switch-out to handBack (after switchOut), so that a failed fibre stays failed.
  virtual std::vector<int> supersededElements() const { return {}; }
  virtual void takeOver(size_t /*k*/, const double* /*elementHistory*/, double* /*history*/) const {
  }
  virtual void handBack(size_t /*k*/, const double* /*history*/, double* /*elementHistory*/) const {
  }

  // Mass that moves between the element and rigid bodies it does not replace (the knee fibres'
  // nodes and their attachment bodies): at switch-in (`in`, after switchIn) the element takes it
  // from the bodies through `lender`, at switch-out (after switchOut) it gives it back with the
  // nodes' momentum, and it books the energy change. `sys` is read only (the lender changes it);
  // the bodies are where their holders have them (Simulation::placeShadows before a switch).
  virtual void exchangeMass(bool /*in*/, const RigidSystem& /*sys*/, MassLender& /*lender*/,
                            double* /*history*/, double* /*y*/) const {}
  // While active, the motion and inertia of replaced body b as the element holds them, and their
  // change by a mass exchange (MassLending.h): only for bodies that may lend mass (an FE shaft's
  // epiphyses; not the shaft piece, which is the mesh). setBodyMotion also places b's shadow.
  virtual bool lendsMass(int /*b*/) const { return false; }
  virtual BodyMotion bodyMotion(int b, const double* history, const double* y) const;
  virtual void setBodyMotion(int b, const BodyMotion& motion, RigidSystem& sys, double* history,
                             double* y) const;
  // While active: puts the shadows of the replaced bodies in ODE where the element has them (at
  // each step start in apply, and before any switch, so that a switch sees them there).
  virtual void placeShadows(RigidSystem& /*sys*/, const double* /*history*/,
                            const double* /*y*/) const {}

  // While active, after the continuous state has been advanced over a rigid step (y at its end):
  // the element's end-of-step bookkeeping (mean reactions, outputs).
  virtual void endStep(const double* y, double* history) const = 0;
  // While active: the wrench released fixture k carries, in ODE's feedback convention (force and
  // torque about the centre of mass on each of the fixture's two bodies), so that the load cells
  // at the cuts read the mesh's reaction.
  virtual void fixtureWrench(int k, const RigidSystem& sys, const double* history,
                             dJointFeedback& out) const = 0;
};

}  // namespace legsim
