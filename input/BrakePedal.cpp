#include "input/BrakePedal.h"

#include <algorithm>

#include "input/Compartment.h"
#include "rigid/BrakePedal.h"

namespace legsim {

namespace {

// The metatarsal-head spheres of the leg: the ball of the foot presses the pedal, the heel rests
// on the floor (a [[plates]] or [ground]).
std::vector<CollisionShape> forefootSoles(const TomlReader& t, const LowerLimbShapes& shapes,
                                          const std::string& side) {
  std::vector<CollisionShape> out;
  for (const auto& s : shapes.soles)
    if (s.name == side + ".mt1" || s.name == side + ".mt5") out.push_back(s);
  if (out.empty()) t.fail("leg", "the " + side + " leg has no foot in the model");
  return out;
}

}  // namespace

void readPedal(const TomlReader& t, Model& m, const LowerLimbShapes& shapes, double onset) {
  BrakePedalSpec s;
  s.name = t.string("name", "pedal");
  if (m.findBody(s.name) != -2) t.fail("name", "\"" + s.name + "\" is already a body's name");
  const std::string side = t.choice("leg", {"right", "left"}, "right");
  const auto soles = forefootSoles(t, shapes, side);
  const Vec3 n = t.direction("normal");
  s.travel_W = -n;
  s.stiffness = t.quantity("stiffness", dim::stiffness);
  if (s.stiffness <= 0) t.fail("stiffness", "must be positive");
  s.damping = t.quantity("damping", dim::damping, 0.0);
  if (s.damping < 0) t.fail("damping", "must be >= 0");
  const double mass = t.quantity("mass", dim::mass, 1.0);
  // 0.1-100 kg [U: a pad and its arm weigh about 1 kg]. 1e-308 kg passed `mass <= 0`, and its
  // inverse mass overflowed ODE's step (dxNormalize4; a fuzz finding, docs/fuzzing.md).
  if (!(mass >= 0.1 && mass <= 100.0))
    t.fail("mass", "must be positive: expected between 0.1 kg and 100 kg");
  const double mu = t.number("friction");
  if (mu < 0) t.fail("friction", "must be >= 0");
  // Defaults as a sole on a plate (input/Scenario.cpp, readSurfaces): a shoe sole on a hard face.
  const double k = t.quantity("contact_stiffness", dim::stiffness, 2e5);
  const double c = t.quantity("contact_damping", dim::damping, 2e3);
  if (k <= 0) t.fail("contact_stiffness", "must be positive");
  if (c < 0) t.fail("contact_damping", "must be >= 0");

  // The face passes through the forefoot sole point farthest along -normal: it just touches.
  double reach = -1e9;
  Vec3 touch = Vec3::Zero();
  for (const auto& sole : soles) {
    const BodySpec& b = m.bodies[sole.body];
    Vec3 p = b.p_WB + b.R_WB * sole.p_BS - sole.boundingRadius * n;
    if (-n.dot(p) > reach) {
      reach = -n.dot(p);
      touch = p;
    }
  }
  BodySpec b;
  b.name = s.name;
  b.inertia.mass = mass;
  // A pad about 100 mm across: the inertia hardly matters, the slider holds the orientation.
  b.inertia.I_Com = Mat3::Identity() * mass * 0.05 * 0.05 / 6.0;
  b.p_WB = touch;
  b.gravity = false;  // the pedal's return spring carries its weight
  s.body = static_cast<int>(m.bodies.size());
  s.p0_W = touch;
  m.bodies.push_back(b);
  if (t.has("intrusion")) {
    // The pedal's mounting intrudes: a prescribed base where the pad rests, moved by the table,
    // carries the slider and the brake-system spring.
    s.base = addIntrudingBody(t, m, s.name + "_base", "name", touch, onset);
    s.base0_W = touch;
  }

  FixtureSpec guide;
  guide.name = "slider:" + s.name;
  guide.kind = FixtureSpec::Kind::Slider;
  guide.body = s.body;
  guide.other = s.base;
  guide.p_W = touch;
  guide.axis_W = s.travel_W;
  m.fixtures.push_back(guide);

  // Solid where n.x < 0 in the pedal frame: the face is the plane through the frame origin.
  CollisionShape face = makeHalfSpace(s.name, s.body, n, 0.0);
  for (const auto& sole : soles)
    m.frictionContacts.push_back({sole.name + "-" + s.name, sole, face, mu, k, c});
  m.elements.push_back(std::make_unique<BrakePedalSpring>(s));
}

}  // namespace legsim
