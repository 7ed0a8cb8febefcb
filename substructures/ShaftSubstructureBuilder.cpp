#include <cstdio>

#include "core/Error.h"
#include "core/Model.h"
#include "substructures/MaterialRegistry.h"
#include "substructures/RigidMotion.h"
#include "substructures/ShaftSubstructure.h"

// addShaftSubstructure (substructures/ShaftSubstructure.h): the masses and inertia of a shaft
// substructure and the model changes it makes.
namespace legsim {

namespace {

std::vector<char> tiedNodes(const HexMesh& mesh) {
  std::vector<char> tied(mesh.nodeCount(), 0);
  for (const char* set : {"proximal", "distal"})
    for (int i : mesh.nodeSets.at(set)) tied[i] = 1;
  return tied;
}

double freeMass(const FeModel& fe, const std::vector<char>& tied) {
  double m = 0.0;
  for (int i = 0; i < fe.nodeCount(); ++i)
    if (!tied[i]) m += fe.nodalMass()[i];
  return m;
}

}  // namespace

void addShaftSubstructure(Model& model, ShaftSubstructureSpec spec, FeModelSpec feSpec) {
  for (size_t k = 0; k < model.fixtures.size(); ++k) {
    const FixtureSpec& f = model.fixtures[k];
    if (f.kind == FixtureSpec::Kind::Glue) continue;
    for (int b : {spec.shaft, spec.proximal, spec.distal}) {
      if (f.body != b && f.other != b) continue;
      // One rig slider on an epiphysis is held in the FE substeps (the Kajzer rig's femur).
      if (f.kind == FixtureSpec::Kind::Slider && b != spec.shaft && f.other == kGround &&
          spec.slider.fixture < 0) {
        spec.slider.fixture = static_cast<int>(k);
        spec.slider.tie = b == spec.proximal ? 0 : 1;
        spec.slider.axis_W = f.axis_W.normalized();
        continue;
      }
      throw InputError(spec.name + ": fixture \"" + f.name + "\" holds " + model.bodies[b].name +
                       ", which moves with the FE substructure in its window; hold the bone "
                       "elsewhere (one slider on an epiphysis is allowed) or leave it rigid");
    }
  }
  BodySpec& shaft = model.bodies.at(spec.shaft);
  // Tied nodes belong to the epiphyses; the free nodes carry the shaft piece's whole mass: the
  // bone's plus the piece's soft tissue, spread in proportion to the bone's by raising the
  // materials' density (so the stable step sees the mass the nodes really have). This keeps the
  // rigid model's assumption, soft tissue moving with its bone, inside the window.
  std::vector<char> tied = tiedNodes(feSpec.mesh);
  double bone = freeMass(FeModel(feSpec), tied);
  if (bone >= shaft.inertia.mass)
    throw InputError(spec.name + ": the mesh's bone mass " + std::to_string(bone) +
                     " kg is more than the shaft piece's " + std::to_string(shaft.inertia.mass) +
                     " kg");
  double scale = shaft.inertia.mass / bone;
  for (FePart& part : feSpec.parts) {
    auto law = makeMaterial(part.material, part.values, feSpec.where);
    part.values["density"] = scale * law->density();
  }
  spec.fe = std::make_shared<const FeModel>(std::move(feSpec));
  const FeModel& fe = *spec.fe;
  spec.nodeMass = fe.nodalMass();
  for (int i = 0; i < fe.nodeCount(); ++i)
    if (tied[i]) spec.nodeMass[i] = 0.0;  // moves with its epiphysis, whose mass it is
  MeshMassProperties mp = calcMassProperties(spec.nodeMass, fe.referencePositions().data());
  BodyInertia in;
  in.mass = mp.mass;
  in.p_BCom = mp.p_WCom;  // the reference positions are in the bone frame
  in.I_Com = mp.I_Com;
  shaft.inertia = in;
  spec.inertia = in;
  spec.gravity = model.gravity;
  char note[240];
  std::snprintf(note, sizeof note,
                "%s: %d hexahedra, %d nodes; the shaft body takes the mesh's lumped inertia "
                "(%.3f kg: %.3f kg bone, the rest soft tissue spread over the nodes)",
                spec.name.c_str(), fe.elementCount(), fe.nodeCount(), in.mass, bone);
  model.notes.push_back(note);
  model.elements.push_back(std::make_unique<ShaftSubstructure>(std::move(spec)));
}

}  // namespace legsim
