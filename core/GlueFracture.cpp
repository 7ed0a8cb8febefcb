#include "core/GlueFracture.h"

#include <algorithm>
#include <cstdio>

#include "core/Error.h"
#include "core/Substructure.h"

namespace legsim {
namespace {

bool breakable(const FixtureSpec& f) {
  return f.kind == FixtureSpec::Kind::Glue && f.fracture.bendingMoment > 0.0;
}

// Glues an FE substructure releases during its window: its mesh breaks instead.
std::vector<int> releasedByMeshes(const Model& m) {
  std::vector<int> out;
  for (const auto& e : m.elements)
    if (const auto* s = dynamic_cast<const Substructure*>(e.get()))
      out.insert(out.end(), s->releasedFixtures().begin(), s->releasedFixtures().end());
  return out;
}

// Glues next to a piece a test rig holds (a clamp, pin, slider, hinge): the section then carries the
// rig's reaction where the specimen was potted or screwed, not a free bone's load, and the
// sources' specimens did not break there (Kajzer's femurs, held at two screws) [U].
bool nextToARig(const Model& m, const FixtureSpec& glue) {
  for (const auto& f : m.fixtures)
    if (f.kind != FixtureSpec::Kind::Glue && (f.body == glue.body || f.body == glue.other))
      return true;
  return false;
}

}  // namespace

void GlueFractures::listChannels(const Model& m, std::vector<ChannelSpec>& out) {
  for (const auto& f : m.fixtures)
    if (breakable(f)) out.push_back({f.name + ".fractured", "1"});
}

GlueFractures::GlueFractures(const Model& m, const ChannelRecorder& rec) : model_(m) {
  const std::vector<int> meshes = releasedByMeshes(m);
  for (size_t i = 0; i < m.fixtures.size(); ++i) {
    const FixtureSpec& f = m.fixtures[i];
    if (!breakable(f)) continue;
    Section s;
    s.fixture = static_cast<int>(i);
    s.bending = rec.find(f.name + ".bending_moment");
    s.axial = rec.find(f.name + ".axial_force");
    s.flag = rec.find(f.name + ".fractured");
    LEGSIM_ASSERT(s.bending >= 0 && s.axial >= 0 && s.flag >= 0,
                  "breakable glue " + f.name + " has no load cell");
    // An FE window's glue never breaks rigidly (its mesh erodes instead), nor one next to a rig;
    // their channels stay 0.
    s.broken = std::find(meshes.begin(), meshes.end(), s.fixture) != meshes.end() ||
               nextToARig(m, f);
    if (!s.broken) sections_.push_back(s);
  }
}

void GlueFractures::update(double t, RigidSystem& sys, std::vector<dJointID>& joints,
                           std::vector<dJointFeedback>& feedback, double* values) {
  for (Section& s : sections_) {
    values[s.flag] = s.broken ? 1.0 : 0.0;
    if (s.broken) continue;
    const FixtureSpec& f = model_.fixtures[s.fixture];
    const double m = values[s.bending], axial = values[s.axial];
    const double index = fractureIndex(f.fracture, m, axial);
    if (index < 1.0) continue;
    // The ball sits at the section point where the pieces are now.
    const Vec3 p = sys.pointWorld(f.other, f.p_BSection);
    dJointDestroy(joints[s.fixture]);
    dJointID j = dJointCreateBall(sys.world(), nullptr);
    dJointAttach(j, sys.odeBody(f.body), sys.odeBody(f.other));
    dJointSetBallAnchor(j, p.x(), p.y(), p.z());
    feedback[s.fixture] = dJointFeedback{};
    dJointSetFeedback(j, &feedback[s.fixture]);
    joints[s.fixture] = j;
    s.broken = true;
    values[s.flag] = 1.0;
    char compression[64] = "";
    if (f.fracture.axialCompression > 0.0)
      std::snprintf(compression, sizeof compression, ", %.0f N in compression",
                    f.fracture.axialCompression);
    char what[320];
    std::snprintf(what, sizeof what,
                  "bone fractured at the section: bending %.0f N*m, axial %.0f N (index %.2f; "
                  "tolerance %.0f N*m%s; %s)",
                  m, axial, index, f.fracture.bendingMoment, compression,
                  f.fracture.source.c_str());
    events_.push_back({f.name, what, t, ElementEvent::Kind::Fracture});
  }
}

}  // namespace legsim
