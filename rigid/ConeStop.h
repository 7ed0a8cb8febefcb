#pragma once
// A range-of-motion stop on the angle between two segments' axes: the angle phi between a child
// axis (e.g. the tibia's long axis) and a reference axis of the parent (e.g. the femur's long axis
// for the thigh-calf contact, its posterior axis for the hyperextension stop). Beyond [lower,
// upper] the limit stiffness ramps in over a transition width, with damping ramped the same way,
// the law of JointCapsule's axes (capsuleLimit). The torque acts about n = (r x u)/|r x u|, the
// axis along which phi grows (dphi/dt = n . (w_child - w_parent)), so the element's power is
// Q * phi-dot exactly.
//
// Why not a Cardan angle: the knee's flexion stops were once JointCapsule axes on the Cardan z
// angle, whose rate map is singular at 90 deg of the x angle (varus/valgus). A knee whose
// ligaments have all failed folds towards that, and there the Cardan stop's torque and its
// damping grew without bound (ADR 0020). phi is well defined at every orientation; its gradient n
// is a unit vector, singular only where u is parallel to r (phi = 0 or pi), which a stop places
// in its free range or far beyond its limit (then the torque is left out).
#include "core/ForceElement.h"
#include "rigid/JointCapsule.h"

namespace legsim {

struct ConeStopSpec {
  int parent = 0, child = 0;
  Vec3 r_P = Vec3::UnitY();  // reference axis, parent frame (unit)
  Vec3 u_C = Vec3::UnitY();  // moving axis, child frame (unit)
  CapsuleAxis range;         // on phi in [0, pi]: lower/upper, stiffness, transition, damping
};

// The angle (rad) between unit vectors r and u, accurate at every angle.
double angleBetween(const Vec3& r, const Vec3& u);

class ConeStop final : public ForceElement {
 public:
  ConeStop(std::string name, const ConeStopSpec& spec);

  int historySize() const override { return 1; }  // the angle, for output
  EnergyReport apply(RigidSystem& sys, double* history, const StepContext& ctx) const override;
  void listChannels(std::vector<ChannelSpec>& out) const override;
  void sampleChannels(const double* history, double* out) const override;

  double angle(const RigidSystem& sys) const;  // phi, rad

 private:
  ConeStopSpec s_;
};

}  // namespace legsim
