#pragma once
// Long bones that break in rigid mode (ADR 0022). A glue joint between two pieces of a long bone
// (ADR 0002) whose section load reaches the bone's fracture tolerance (fractureIndex >= 1) is
// replaced by a ball joint at the section: the pieces stay together in compression and shear
// (periosteum, soft tissue and the fragments' contact) but carry no bending moment or torsion,
// as a fractured shaft, like the fracture joints of MADYMO pedestrian models. Glues that an FE
// substructure releases are left to the mesh's own fracture (element erosion).
#include <ode/ode.h>

#include <string>
#include <vector>

#include "core/Channels.h"
#include "core/Model.h"

namespace legsim {

class GlueFractures {
 public:
  // The channel of each breakable glue, "<glue>.fractured" (0, then 1 from the fracture on).
  static void listChannels(const Model& model, std::vector<ChannelSpec>& out);

  GlueFractures(const Model& model, const ChannelRecorder& recorder);
  // After a step's channels are sampled: breaks every intact glue past its tolerance (its joint
  // and feedback slot in `joints` and `feedback` are replaced) and writes the channels.
  void update(double t, RigidSystem& sys, std::vector<dJointID>& joints,
              std::vector<dJointFeedback>& feedback, double* values);
  // One Fracture event per broken section: where, when, the load and the tolerance.
  const std::vector<ElementEvent>& events() const { return events_; }

 private:
  struct Section {
    int fixture = 0;
    int bending = 0, axial = 0, flag = 0;  // recorder channels
    bool broken = false;
  };
  const Model& model_;
  std::vector<Section> sections_;
  std::vector<ElementEvent> events_;
};

}  // namespace legsim
