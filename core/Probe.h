#pragma once
// A probe computes output channels from the rigid state without applying forces: knee bending angle
// and shear, segment load cells (from the glue joints' constraint wrench), body positions.
#include <ode/ode.h>

#include <vector>

#include "core/Channels.h"
#include "core/RigidSystem.h"

namespace legsim {

class Probe {
 public:
  virtual ~Probe() = default;
  virtual void listChannels(std::vector<ChannelSpec>& out) const = 0;
  // fixtureFeedback[i] is the constraint wrench of model fixture i during the last step.
  virtual void sample(const RigidSystem& sys, const std::vector<dJointFeedback>& fixtureFeedback,
                      double* out) const = 0;
};

}  // namespace legsim
