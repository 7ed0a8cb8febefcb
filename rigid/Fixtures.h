#pragma once
// Test-rig boundary conditions: hard ODE joints where a scenario fixes something (clamps, pins,
// sliders, hinges to the world), the glue that holds a long bone's three pieces together outside
// the impact window, and applied loads such as a 400 N axial preload.
#include <string>

#include "core/ForceElement.h"

namespace legsim {

struct FixtureSpec {
  enum class Kind { Clamp, Pin, Slider, Hinge, NoRotation, Glue };
  std::string name;
  Kind kind = Kind::Clamp;
  int body = kGround;           // the constrained body (first body of a glue)
  int other = kGround;          // kGround for rig fixtures; the second piece for glue
  Vec3 p_W = Vec3::Zero();      // anchor (pin, hinge; section point of a glue), world, at start
  Vec3 axis_W = Vec3::UnitX();  // slider or hinge axis, world
  // Glue only: the section's rigid-mode fracture tolerance (ADR 0022). A bending moment of 0: the
  // glue never breaks.
  struct FractureTolerance {
    double bendingMoment = 0.0;     // N*m, resultant
    double axialCompression = 0.0;  // N; 0: bending alone
    std::string source;
  };
  FractureTolerance fracture;
  Vec3 p_BSection = Vec3::Zero();  // glue: the section point in the second piece's frame
};

// A glued section's fracture index |M| / M_t + max(0, -F) / F_t, F the axial force (tension +):
// the linear interaction of Mertz's Tibia Index. 1 or more breaks the section; 0 for a tolerance
// without a bending moment.
double fractureIndex(const FixtureSpec::FractureTolerance& t, double bendingMoment,
                     double axialForce);

// A constant force at a point of a body: direction fixed in the world or following the body.
struct AppliedLoadSpec {
  std::string name;
  int body = kGround;
  Vec3 p_B = Vec3::Zero();    // point of application in the body frame, m
  Vec3 force = Vec3::Zero();  // N, in world axes, or in body axes when followsBody
  bool followsBody = false;
};

class AppliedLoad final : public ForceElement {
 public:
  explicit AppliedLoad(const AppliedLoadSpec& s) : ForceElement(s.name), s_(s) {}
  const AppliedLoadSpec& spec() const { return s_; }
  // History: [work done so far, J]; channel <name>.work.
  int historySize() const override { return 1; }
  EnergyReport apply(RigidSystem& sys, double* history, const StepContext& ctx) const override;
  void listChannels(std::vector<ChannelSpec>& out) const override;
  void sampleChannels(const double* history, double* out) const override;

 private:
  AppliedLoadSpec s_;
};

}  // namespace legsim
