#include "input/Compartment.h"

#include "input/TimeTableInput.h"
#include "rigid/CrashPulse.h"
#include "rigid/PrescribedMotion.h"

namespace legsim {

namespace {

Vec3 unitVector(const TomlReader& t, const std::string& key, const Vec3& fallback) {
  return fallback.norm() > 0.0 ? t.direction(key, fallback) : t.direction(key);
}

}  // namespace

void readPulse(const TomlReader& root, Model& m) {
  auto t = root.optionalTable("pulse");
  if (!t) return;
  CrashPulseSpec s;
  s.direction_W = unitVector(*t, "direction", Vec3::UnitX());
  s.deceleration =
      readTimeTable(*t, "deceleration", dim::acceleration, TimeTable::Outside::Zero, 0.0);
  for (const auto& e : m.elements)  // a [[loads]] entry may have taken the name
    if (e->name() == s.name)
      t->fail("deceleration", "\"" + s.name + "\" already names a load: its channels would clash");
  m.elements.push_back(std::make_unique<CrashPulse>(std::move(s)));
  m.headlines.push_back({"pulse.delta_v", "vehicle delta-v"});
}

double intrusionOnset(const TomlReader& root) {
  auto t = root.optionalTable("pulse");
  return t ? t->quantity("onset", dim::time, 0.0) : 0.0;
}

void addIntrusion(const TomlReader& t, Model& m, int body, const std::string& name,
                  const Vec3& defaultDirection, double onset) {
  PrescribedMotionSpec s;
  s.name = name;
  s.body = body;
  s.p0_WB = m.bodies[body].p_WB;
  s.R_WB = m.bodies[body].R_WB;
  s.direction_W = unitVector(t, "direction", defaultDirection);
  s.displacement = readTimeTable(t, "displacement", dim::length, TimeTable::Outside::Hold, onset);
  if (s.displacement.values().front() != 0.0)
    t.fail(t.has("file") ? "file" : "displacement",
           "the first displacement must be 0: the part starts where the scenario places it");
  m.bodies[body].kinematic = true;
  m.bodies[body].gravity = false;
  m.elements.push_back(std::make_unique<PrescribedMotion>(std::move(s)));
  m.headlines.push_back({name + ".intrusion", name + " intrusion"});
}

int addIntrudingBody(const TomlReader& t, Model& m, const std::string& name,
                     const std::string& nameKey, const Vec3& p_W, double onset) {
  if (m.findBody(name) != -2) t.fail(nameKey, "\"" + name + "\" is already a body of the model");
  BodySpec b;
  b.name = name;
  b.inertia.mass = 1.0;  // prescribed: the mass is never used
  b.inertia.I_Com = Mat3::Identity();
  b.p_WB = p_W;
  m.bodies.push_back(b);
  const int body = static_cast<int>(m.bodies.size()) - 1;
  addIntrusion(t.table("intrusion"), m, body, name, Vec3::Zero(), onset);
  return body;
}

}  // namespace legsim
