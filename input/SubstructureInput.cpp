#include "input/SubstructureInput.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.h"
#include "core/Model.h"
#include "injury/FemurSections.h"
#include "substructures/KneeFibreSubstructure.h"
#include "substructures/MaterialRegistry.h"
#include "substructures/ShaftMesh.h"
#include "substructures/ShaftSubstructure.h"

namespace legsim {

namespace {

const LegFrames* findLeg(const LowerLimbShapes& shapes, const std::string& side) {
  for (const auto& leg : shapes.legs)
    if (leg.prefix == side + ".") return &leg;
  return nullptr;
}

int fixtureIndex(const Model& m, const std::string& name) {
  for (size_t i = 0; i < m.fixtures.size(); ++i)
    if (m.fixtures[i].name == name) return static_cast<int>(i);
  LEGSIM_ASSERT(false, "no glue fixture " + name);
  return -1;
}

// The shaft mesh in the bone frame of the pieces: the generator's shaft runs along -y from the
// proximal joint centre; ours runs from the frame origin (hip or knee centre) to the distal joint
// centre, a few degrees off -y. The section is symmetric in z, so the left leg needs no mirror.
HexMesh boneFrameMesh(ShaftProfile profile, const Vec3& distalJoint, const ShaftMeshSpec& spec) {
  profile.spanLength = distalJoint.norm();
  HexMesh mesh = makeShaftMesh(profile, spec);
  Mat3 R = Quat::FromTwoVectors(-Vec3::UnitY(), distalJoint.normalized()).toRotationMatrix();
  for (int i = 0; i < mesh.nodeCount(); ++i) {
    Eigen::Map<Vec3> p(&mesh.positions[3 * i]);
    p = R * Vec3(p);
  }
  return mesh;
}

// `start` is a time, or "contact": the first impactor contact (Model::contactOnsets) less
// `lead_time`, so that the mesh, which starts unstressed, takes up the loads it already carries
// before the impact arrives. Default 1 ms: about three axial wave transits of a soft-tissue-laden
// shaft (0.26 m at about 0.8 km/s: sqrt(E / rho) with the density raised by the spread soft
// tissue, E 17 GPa); a representative choice, not from the sources.
double windowStart(const TomlReader& t, const Model& m) {
  if (!t.has("start") || t.string("start") != "contact") {
    double start = t.quantity("start", dim::time, 0.0);
    if (start < 0 || start >= m.endTime)
      t.fail("start", "expected a time in [0, end_time) (simulation.end_time) or \"contact\"");
    return start;
  }
  if (m.contactOnsets.empty())
    t.fail("start", "\"contact\" needs an impactor moving toward the leg ([[impactors]])");
  double lead = t.quantity("lead_time", dim::time, 1e-3);
  if (lead < 0) t.fail("lead_time", "expected a time >= 0");
  double onset = *std::min_element(m.contactOnsets.begin(), m.contactOnsets.end());
  const double start = std::max(0.0, onset - lead);
  if (start >= m.endTime)
    t.fail("start", "the first contact (less lead_time) comes after simulation.end_time");
  return start;
}

// The window's end: a time after its start; none, or one after the run's end: to the end of the
// run (a shortened run, --set simulation.end_time, keeps its scenario's windows).
double windowEnd(const TomlReader& t, double start) {
  const double end = t.quantity("end", dim::time, 1e300);
  if (end <= start) t.fail("end", "expected a time after start");
  return end;
}

// Cross-sections of the knee ligaments (m^2), shared equally by their Lenhart fibres; they set
// the fibres' mass only (the stiffness is Lenhart's k). ACL 44 mm^2 [U: a typical adult
// mid-substance value]; PCL 1.5 x the ACL (Harner et al. 1995, J Orthop Res 13:429, in-situ laser
// micrometer: about 1.5 times the ACL's area at the proximal and mid-substance levels) [D];
// MCL 25 mm^2 and LCL 18 mm^2 [U: typical adult values].
double kneeLigamentArea(const std::string& ligament) {
  if (ligament == "ACL") return 44e-6;
  if (ligament == "PCL") return 1.5 * 44e-6;
  if (ligament == "MCL") return 25e-6;
  return 18e-6;  // LCL
}

void readKneeFibres(const TomlReader& t, Model& m, const LegFrames& leg) {
  KneeFibreSpec spec;
  spec.name = leg.prefix + "knee_ligaments.fe";
  spec.start = windowStart(t, m);
  spec.end = windowEnd(t, spec.start);
  spec.barsPerFibre = t.integer("bars_per_fibre", 4, 2, 16);
  // Ligament tissue 1.1 g/cm^3 [U: soft-tissue value, as Mo 2018's 1.12 g/cm^3 muscle].
  constexpr Dimension kDensity{{-3, 1, 0, 0}};  // kg/m^3
  spec.density = t.quantity("density", kDensity, 1100.0);
  if (!(spec.density > 0.0)) t.fail("density", "expected a density > 0");
  std::vector<std::string> names, all = {"ACL", "PCL", "MCL", "LCL"};
  std::istringstream list(t.string("ligaments", "ACL PCL MCL LCL"));
  std::vector<double> areas;
  for (std::string w; list >> w;) {
    if (std::find(all.begin(), all.end(), w) == all.end())
      t.fail("ligaments", "expected names among ACL PCL MCL LCL, got \"" + w + "\"");
    if (std::find(names.begin(), names.end(), w) != names.end())
      t.fail("ligaments", "\"" + w + "\" named twice");
    names.push_back(w);
    areas.push_back(kneeLigamentArea(w));
  }
  if (names.empty()) t.fail("ligaments", "expected at least one of ACL PCL MCL LCL");
  if (!t.boolean("enabled", true)) return;  // read and checked, the ligaments stay rigid
  try {
    addKneeFibreSubstructure(m, std::move(spec), leg.prefix, names, areas);
  } catch (const InputError& e) {
    t.fail("region", e.what());
  }
}

void readOne(const TomlReader& t, Model& m, const LowerLimbShapes& shapes) {
  std::string region = t.string("region");
  auto dot = region.find('.');
  std::string side = region.substr(0, dot),
              bone = dot == std::string::npos ? "" : region.substr(dot + 1);
  const LegFrames* leg = findLeg(shapes, side);
  if (!leg || (bone != "femur" && bone != "tibia" && bone != "knee_ligaments"))
    t.fail("region",
           "expected \"right.femur\", \"right.tibia\", \"right.knee_ligaments\" or the same "
           "with \"left.\", of a leg the model has, got \"" +
               region + "\"");
  if (bone == "knee_ligaments") return readKneeFibres(t, m, *leg);
  bool femur = bone == "femur";
  ShaftMeshSpec mesh;
  mesh.fromFraction = leg->cuts[0];
  mesh.toFraction = leg->cuts[1];
  mesh.elementSize = t.quantity("element_size", dim::length, 6e-3);
  // 3 to 8 layers through the cortical wall: 3 for its bending stress (issue 4); 8 [U: the
  // cortex is 2-8 mm thick, so 8 layers give sub-millimetre elements, below the 2 mm edge
  // allowed along the shaft, and bound the mesh's size].
  mesh.wallLayers = t.integer("wall_layers", 3, 3, 8);
  if (mesh.elementSize < 2e-3 || mesh.elementSize > 10e-3)
    t.fail("element_size", "expected 2-10 mm (the sources use 4-8 mm)");

  ShaftSubstructureSpec spec;
  spec.name = leg->prefix + bone + "_shaft.fe";
  spec.window.start = windowStart(t, m);
  spec.window.end = windowEnd(t, spec.window.start);
  const int* piece = femur ? leg->femur : leg->tibia;
  spec.proximal = piece[0], spec.shaft = piece[1], spec.distal = piece[2];
  spec.sections.count = 0;
  for (const auto& p : m.probes)
    if (auto* s = dynamic_cast<const ShaftSectionsProbe*>(p.get());
        s && s->spec().shaft == spec.shaft)
      spec.sections = s->spec();
  std::string cut = leg->prefix + bone;
  spec.upperFixture = fixtureIndex(m, cut + ".upper");
  spec.lowerFixture = fixtureIndex(m, cut + ".lower");

  FeModelSpec fe;
  fe.where = t.file() + ": " + t.dotted("region") + " = \"" + region + "\"";
  try {
    fe.mesh = boneFrameMesh(femur ? femurProfile() : tibiaProfile(),
                            femur ? leg->kneeInFemur : leg->ankleInTibia, mesh);
    // The cortical constants of the bone's bending validation (docs/fe.md), spongy defaults.
    fe.parts = shaftBoneParts(fe.mesh, validatedCorticalValues(bone));
    std::string name = spec.name;
    // A disabled window is still read and checked, so that switching it back on cannot fail.
    if (!t.boolean("enabled", true)) return;
    addShaftSubstructure(m, std::move(spec), std::move(fe));
    m.headlines.push_back({name + ".max_von_mises", "peak von Mises stress, " + region + " shaft"});
    m.headlines.push_back({name + ".eroded_elements", "eroded elements, " + region + " shaft"});
  } catch (const InputError& e) {
    t.fail("region", e.what());
  }
}

// One substructure per bone (or knee): two would both take over the same rigid pieces and glue.
void refuseTwoOnOneRegion(const TomlReader& root) {
  std::vector<std::pair<std::string, std::string>> seen;  // region, the entry's key
  for (const TomlReader& t : root.arrayOfTables("substructures")) {
    if (!t.has("region")) continue;  // readOne reports the missing key
    const std::string region = t.string("region");
    for (const auto& [other, key] : seen)
      if (other == region)
        t.fail("region", "\"" + region + "\" is also the region of " + key +
                             ": expected one substructure per bone or knee");
    seen.emplace_back(region, t.dotted("region"));
  }
}

}  // namespace

void readSubstructures(const TomlReader& root, Model& model, const LowerLimbShapes& shapes) {
  // Shafts first: the knee fibres leave the shaft pieces' inertia alone and apply after them.
  auto knee = [](const TomlReader& t) {
    return t.has("region") && t.string("region").find(".knee_ligaments") != std::string::npos;
  };
  refuseTwoOnOneRegion(root);
  for (bool fibres : {false, true})
    for (const TomlReader& t : root.arrayOfTables("substructures"))
      if (knee(t) == fibres) readOne(t, model, shapes);
}

}  // namespace legsim
