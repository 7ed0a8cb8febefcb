#include "input/Restraint.h"

#include <fcl/geometry/shape/capsule.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "input/PadLaw.h"
#include "rigid/Belt.h"
#include "rigid/PaddedContact.h"

namespace legsim {
namespace {

// Seat foam with the occupant's flesh over it, per contact (buttocks, each thigh, back):
// representative [U], no published force-deflection of a seat cushion under a body form was found.
// About 35 mm of sink under the 400 N or so that the buttocks carry, 10 mm under a thigh's 60 N,
// stiffening as the foam compacts; from 50 mm on the foam densifies and bottoms on the seat pan
// (10 kN at 80 mm: about 100 mm of cushion foam, whose flexible polyurethane densifies at about
// 60-80 % strain [U]), so a belted pelvis under 10-20 kN cannot sink through the seat. Unloading at
// 1000 N/mm (steeper than every loading slope) keeps most of the loading work as foam hysteresis;
// 1500 N*s/m (about 80 % of critical for the 46 kg of pelvis and upper body on 20 N/mm) ramped in
// over 5 mm.
ContactLaw seatFoam() {
  ContactLaw law;
  law.kind = ContactLaw::Kind::Table;
  law.deflection = {0.0, 0.010, 0.020, 0.030, 0.040, 0.050, 0.060, 0.070, 0.080};
  law.force = {0.0, 60.0, 150.0, 280.0, 480.0, 900.0, 1500.0, 3000.0, 10000.0};
  law.unloadStiffness = 1e6;
  law.damping = 1500.0;
  law.dampingDepth = 5e-3;
  return law;
}

// The shape of the model named `name`, or an error naming what the seat needs.
const CollisionShape& seatingShape(const TomlReader& t, const LowerLimbShapes& shapes,
                                   const std::string& name, const std::string& needs) {
  const CollisionShape* s = shapes.findShape(name);
  if (!s) t.fail("shape", "the seat needs the " + name + " surface: " + needs);
  return *s;
}

// The lowest point of a sphere or capsule along the direction n (its least n . x), world, for the
// body poses of the model at t = 0.
double reachAlong(const Model& m, const CollisionShape& s, const Vec3& n) {
  const BodySpec& b = m.bodies[s.body];
  const Mat3 R = b.R_WB * s.R_BS;
  const Vec3 c = b.p_WB + b.R_WB * s.p_BS;
  double half = 0.0, radius = s.boundingRadius;
  if (s.kind == CollisionShape::Kind::Capsule) {
    // boundingRadius = half length + radius (makeCapsule); the radius is the geometry's.
    radius = static_cast<const fcl::Capsuled&>(*s.geometry).radius;
    half = s.boundingRadius - radius;
  }
  const Vec3 axis = R.col(2) * half;
  return std::min(n.dot(c + axis), n.dot(c - axis)) - radius;
}

// One seat surface ("cushion" or "back"): a box whose +y face is the seating face, or a
// half-space, both fixed in the world; with touch = true moved along the face normal until the
// face just touches the nearest of the shapes.
void addSeatSurface(const TomlReader& t, const std::string& name, Model& m,
                    const std::vector<CollisionShape>& contacts) {
  const std::string kind = t.choice("shape", {"box", "half_space"});
  const bool touch = t.boolean("touch", false);
  // With touch, the face is then moved into the body by `sink`: the foam starts compressed on its
  // loading curve, near its static deflection, so that the body does not drop into the seat.
  const double sink = touch ? t.quantity("sink", dim::length, 0.0) : 0.0;
  if (sink < 0) t.fail("sink", "must be >= 0");
  double target = 1e9;  // the face's offset along its normal that touches the shapes
  auto touchingOffset = [&](const Vec3& n) {
    for (const auto& s : contacts) target = std::min(target, reachAlong(m, s, n));
    return target + sink;
  };
  CollisionShape face;
  if (kind == "box") {
    const Vec3 size = t.vector("size", dim::length);
    if (size.minCoeff() <= 0) t.fail("size", "all three edges must be positive");
    const Mat3 R = rotationZXY(t.vector("orientation", dim::angle, Vec3::Zero()));
    Vec3 centre = t.vector("centre", dim::length);
    const Vec3 n = R.col(1);
    if (touch) centre += n * (touchingOffset(n) - (n.dot(centre) + 0.5 * size.y()));
    face = makeBox(name, kGround, centre, R, size);
  } else {
    const Vec3 n = t.direction("normal");
    const double offset = touch ? touchingOffset(n) : n.dot(t.vector("point", dim::length));
    face = makeHalfSpace(name, kGround, n, offset);
  }
  const ContactLaw foam = seatFoam();
  // Seat fabric on clothing: mu 0.5, representative [U]. The 50 mm/s regularisation keeps the
  // explicit 0.1 ms step stable (mu F_n / v_s ~ 6.5 kN*s/m on the pelvis; at 10 mm/s the seated
  // case diverged) and the creep small (0.5 mm sideways over 400 ms in seated_driver_sled_rest).
  ContactFriction friction{t.number("friction", 0.5),
                           t.quantity("slip_speed", dim::velocity, 0.05)};
  if (friction.coefficient < 0) t.fail("friction", "must be >= 0");
  if (friction.slipSpeed <= 0) t.fail("slip_speed", "must be a positive speed, e.g. \"10 mm/s\"");
  m.elements.push_back(
      std::make_unique<PaddedContact>(name, face, contacts, readPadLaw(t, &foam), friction));
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The belt's path: the two world anchors with the via landmarks between them.
FibrePath beltPath(const TomlReader& t, const LowerLimbShapes& shapes) {
  std::vector<PathPoint> points{{kGround, t.vector("anchor", dim::length)}};
  const auto via = words(t.string("via"));
  if (via.empty()) t.fail("via", "expected landmark names, e.g. \"pelvis.left_asis\"");
  for (const auto& name : via) {
    const Landmark* l = shapes.findLandmark(name);
    if (!l)
      t.fail("via", "unknown landmark \"" + name + "\"; the model has: " + shapes.landmarkNames());
    points.push_back({l->body, l->p_B});
  }
  points.push_back({kGround, t.vector("end", dim::length)});
  return FibrePath(std::move(points));
}

void readBelt(const TomlReader& t, Model& m, const LowerLimbShapes& shapes) {
  BeltSpec s;
  s.name = t.string("name");
  for (const auto& e : m.elements)
    if (e->name() == s.name) t.fail("name", "\"" + s.name + "\" names another element");
  s.path = beltPath(t, shapes);
  const size_t segments = s.path.points().size() - 1;
  s.segments = words(t.string("segment_names", ""));
  if (s.segments.empty())
    for (size_t i = 1; i <= segments; ++i) s.segments.push_back("segment" + std::to_string(i));
  if (s.segments.size() != segments)
    t.fail("segment_names",
           "expected " + std::to_string(segments) + " names, one per segment from anchor to end");
  // Webbing: typical belt webbing stretches 6-8 % at about 10 kN (representative [U]).
  const double elongation = t.number("elongation", 0.07);
  const double load = t.quantity("reference_load", dim::force, 10e3);
  if (elongation <= 0 || elongation > 0.5)
    t.fail("elongation", "expected a strain in (0, 0.5], e.g. 0.07 (7 % at reference_load)");
  if (load <= 0) t.fail("reference_load", "must be a positive force, e.g. \"10 kN\"");
  s.axialStiffness = load / elongation;
  s.damping = t.quantity("damping", dim::damping, 0.0);
  if (s.damping < 0) t.fail("damping", "must be >= 0");
  if (t.has("load_limit")) {
    s.loadLimit = t.quantity("load_limit", dim::force);
    if (s.loadLimit <= 0) t.fail("load_limit", "must be a positive force, e.g. \"4 kN\"");
  }
  const double pretension = t.quantity("pretension", dim::force, 0.0);
  const double slack = t.quantity("slack", dim::length, 0.0);
  if (pretension < 0) t.fail("pretension", "must be >= 0");
  if (slack < 0) t.fail("slack", "must be >= 0");
  if (pretension > 0 && slack > 0) t.fail("slack", "give pretension or slack, not both");
  if (pretension >= s.loadLimit) t.fail("pretension", "must be below load_limit");
  s.retractorForce = t.quantity("retractor_force", dim::force, 0.0);
  if (s.retractorForce < 0) t.fail("retractor_force", "must be >= 0");
  if (s.retractorForce > 0) {
    if (pretension > 0 || slack > 0)
      t.fail("retractor_force", "an unlocked retractor takes up the slack: no pretension or slack");
    s.lockTime = t.quantity("lock_time", dim::time);
    if (s.lockTime < 0) t.fail("lock_time", "must be >= 0");
    if (s.retractorForce >= s.loadLimit) t.fail("retractor_force", "must be below load_limit");
  }
  auto sys = makeInitialSystem(m);
  const double length = s.path.length(*sys);
  // Pretension T0: k (L - L_r) = T0 with k = EA / L_r gives L_r = L / (1 + T0 / EA).
  s.restLength = length / (1.0 + pretension / s.axialStiffness) + slack;
  m.elements.push_back(std::make_unique<Belt>(std::move(s)));
}

}  // namespace

void readSeat(const TomlReader& t, Model& m, const LowerLimbShapes& shapes) {
  const std::string name = t.string("name", "seat");
  const TomlReader cushionTable = t.table("cushion");
  const CollisionShape& buttocks =
      seatingShape(cushionTable, shapes, "pelvis.buttocks", "model.pelvis = true");
  std::vector<CollisionShape> cushion{buttocks};
  for (const auto& f : shapes.flesh)
    if (f.name.ends_with(".thigh")) cushion.push_back(f);
  addSeatSurface(cushionTable, name + ".cushion", m, cushion);
  if (auto back = t.optionalTable("back")) {
    const CollisionShape& upper =
        seatingShape(*back, shapes, "upper_body.back", "model.upper_body = true");
    addSeatSurface(*back, name + ".back", m, {upper, buttocks});
  }
}

void readBelts(const TomlReader& root, Model& m, const LowerLimbShapes& shapes) {
  for (const auto& t : root.arrayOfTables("belts")) readBelt(t, m, shapes);
}

}  // namespace legsim
