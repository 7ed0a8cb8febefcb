#include "input/VehicleFront.h"

#include <algorithm>
#include <sstream>

#include "core/Error.h"
#include "injury/KneeMeasures.h"
#include "input/CsvTable.h"
#include "input/Embedded.h"
#include "rigid/ContactLaw.h"
#include "rigid/PaddedContact.h"

namespace legsim {
namespace {

const char* kFile = "data/vehicles/generic_fronts.csv";

struct Part {
  std::string name;
  double height = 0, setback = 0, radius = 0;  // m: centre above the ground, face behind the front
  ContactLaw law;
};

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

// The shipped front's parts. Unloading: three times the steepest loading slope (vehicle fronts
// deform mostly plastically; representative), so the contact keeps the energy balance.
std::vector<Part> shippedParts(const std::string& front) {
  CsvTable t(embeddedFile(kFile), kFile);
  std::vector<Part> parts;
  for (size_t r = 0; r < t.rows(); ++r) {
    if (t.text(r, "front") != front) continue;
    Part p;
    p.name = t.text(r, "part");
    p.height = t.number(r, "height_m");
    p.setback = t.number(r, "setback_m");
    p.radius = t.number(r, "radius_m");
    p.law.kind = ContactLaw::Kind::Table;
    p.law.deflection = numbers(t.text(r, "deflection_m"));
    p.law.force = numbers(t.text(r, "force_N"));
    p.law.damping = 500.0;      // N*s/m, representative: damps the leg's rebound off the part
    p.law.dampingDepth = 5e-3;  // m
    double steepest = 0.0;
    for (size_t i = 1; i < p.law.deflection.size(); ++i)
      steepest = std::max(steepest, (p.law.force[i] - p.law.force[i - 1]) /
                                        (p.law.deflection[i] - p.law.deflection[i - 1]));
    p.law.unloadStiffness = 3.0 * steepest;
    if (LawProblem q = p.law.check(); !q.field.empty())
      t.fail(r, q.field == "deflection" ? "deflection_m" : "force_N", q.message);
    parts.push_back(p);
  }
  return parts;
}

// A part's keys in the scenario replace the shipped values.
void overridePart(const TomlReader& t, Part& p) {
  p.height = t.quantity("height", dim::length, p.height);
  p.setback = t.quantity("setback", dim::length, p.setback);
  p.radius = t.quantity("radius", dim::length, p.radius);
  if (p.radius <= 0) t.fail("radius", "must be positive");
  if (p.height - p.radius < 0) t.fail("height", "the part reaches below the ground");
  if (t.has("deflection") || t.has("force")) {
    p.law.deflection = t.list("deflection", dim::length);
    p.law.force = t.list("force", dim::force);
  }
  p.law.unloadStiffness = t.quantity("unload_stiffness", dim::stiffness, p.law.unloadStiffness);
  p.law.damping = t.quantity("damping", dim::damping, p.law.damping);
  p.law.dampingDepth = t.quantity("damping_depth", dim::length, p.law.dampingDepth);
  if (LawProblem q = p.law.check(); !q.field.empty()) t.fail(q.field, q.message);
}

Vec3 landmark(const TomlReader& t, const Model& m, const LowerLimbShapes& shapes) {
  std::string name = t.string("aim_landmark", shapes.landmarks.empty() ? "" : "right.knee_centre");
  const Landmark* l = shapes.findLandmark(name);
  if (!l)
    t.fail("aim_landmark",
           "unknown landmark \"" + name + "\"; the model has: " + shapes.landmarkNames());
  return m.bodies[l->body].p_WB + m.bodies[l->body].R_WB * l->p_B;
}

}  // namespace

std::vector<std::string> vehicleFrontNames() {
  CsvTable t(embeddedFile(kFile), kFile);
  std::vector<std::string> out;
  for (size_t r = 0; r < t.rows(); ++r)
    if (std::find(out.begin(), out.end(), t.text(r, "front")) == out.end())
      out.push_back(t.text(r, "front"));
  return out;
}

void readVehicle(const TomlReader& t, Model& m, const LowerLimbShapes& shapes,
                 double groundHeight) {
  std::vector<Part> parts = shippedParts(t.choice("front", vehicleFrontNames()));
  for (auto& p : parts)
    if (auto o = t.optionalTable(p.name)) overridePart(*o, p);
  double speed = t.quantity("speed", dim::velocity);
  if (speed < 0) t.fail("speed", "must be >= 0 (the direction gives the sense)");
  Vec3 dir = t.vector("direction", dim::none, Vec3(0, 0, -1));
  dir.y() = 0.0;  // the vehicle drives on the ground
  // Without overflow (TomlReader::direction): a component of 1e308 is a direction, not inf.
  if (dir.stableNorm() < 1e-9) t.fail("direction", "must have a horizontal component");
  dir = dir.stableNormalized();
  double width = t.quantity("width", dim::length, 1.6);
  if (width <= 0) t.fail("width", "must be positive");
  double gap = t.quantity("gap", dim::length, 1e-3);
  if (gap < 0) t.fail("gap", "must be >= 0");
  for (const auto& b : m.bodies)
    if (b.name == "vehicle") t.fail("front", "\"vehicle\" is already a body of the model");

  // The vehicle body's origin: the foremost point of its front at ground level, on the line of
  // travel through the aimed landmark. Its parts are capsules across the vehicle (horizontal,
  // perpendicular to the travel), their faces `setback` behind the front.
  Vec3 aim = landmark(t, m, shapes);
  aim.y() = groundHeight;
  const int body = static_cast<int>(m.bodies.size());
  const Vec3 across = Vec3::UnitY().cross(dir).normalized();
  std::vector<CollisionShape> faces;
  for (const auto& p : parts) {
    Vec3 c = Vec3::UnitY() * p.height - dir * (p.setback + p.radius);
    faces.push_back(makeCapsule("vehicle." + p.name, body, c - 0.5 * width * across,
                                c + 0.5 * width * across, p.radius));
  }
  // A prescribed body: the car's speed hardly changes in striking a pedestrian (1.2 t against
  // 77 kg), and the work it does is counted as input work. The mass only sets the inertia shown.
  BodySpec b;
  b.name = "vehicle";
  b.inertia.mass = 1200.0;
  b.inertia.I_Com = Mat3::Identity() * 1000.0;
  b.v_WCom = speed * dir;
  b.kinematic = true;
  b.gravity = false;
  b.p_WB = aim;
  m.bodies.push_back(b);
  // Back along the travel until every face clears the skin, then by the gap.
  auto sys = makeInitialSystem(m);
  auto touching = [&](const Vec3& p) {
    sys->setPose(body, p, Mat3::Identity());
    ContactPoint c;
    for (const auto& f : faces)
      for (const auto& s : shapes.flesh)
        if (collideShapes(*sys, f, s, &c, 1) > 0) return true;
    return false;
  };
  Vec3 p = aim;
  for (int i = 0; i < 4000 && touching(p); ++i) p -= dir * 0.5e-3;
  m.bodies[body].p_WB = p - dir * gap;
  for (size_t i = 0; i < parts.size(); ++i) {
    std::string name = "vehicle." + parts[i].name;
    m.elements.push_back(
        std::make_unique<PaddedContact>(name, faces[i], shapes.flesh, parts[i].law));
    m.headlines.push_back({name + ".force", "peak " + parts[i].name + " force"});
  }
  m.probes.push_back(std::make_unique<BodyPositionProbe>(
      std::vector<std::pair<std::string, int>>{{"vehicle", body}}));
}

}  // namespace legsim
