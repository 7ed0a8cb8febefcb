#include "muscles/MuscleSet.h"

#include <sstream>

#include "core/Error.h"
#include "input/CsvTable.h"
#include "input/Embedded.h"

namespace legsim {

namespace {

std::string fileOf(const std::string& set) { return "data/muscles/" + set + ".csv"; }

CsvTable table(const std::string& set) {
  auto names = muscleSetNames();
  if (std::find(names.begin(), names.end(), set) == names.end())
    throw InputError("unknown muscle set \"" + set + "\"; shipped: soni2006_set_a, mo2018_set_b");
  return CsvTable(embeddedFile(fileOf(set)), fileOf(set));
}

// "femur:0.01 -0.2 0.03;patella:..." -> path points on one leg.
FibrePath parsePath(const CsvTable& t, size_t row, const LegFrames& leg) {
  std::vector<PathPoint> points;
  std::stringstream ss(t.text(row, "path"));
  for (std::string item; std::getline(ss, item, ';');) {
    auto colon = item.find(':');
    if (colon == std::string::npos)
      t.fail(row, "path", "expected body:x y z, found '" + item + "'");
    std::istringstream xyz(item.substr(colon + 1));
    Vec3 p;
    if (!(xyz >> p.x() >> p.y() >> p.z())) t.fail(row, "path", "bad point '" + item + "'");
    try {
      points.push_back(leg.point(item.substr(0, colon), p));
    } catch (const InputError& e) {
      t.fail(row, "path", e.what());
    }
  }
  if (points.size() < 2) t.fail(row, "path", "a path needs an origin and an insertion");
  return FibrePath(std::move(points));
}

// Quiet-standing activation of a set-B muscle: its set-A namesake's N_a (Soni 2006), or the common
// N_a of the set-A parts it stands for ("adductor_magnus" -> adductor_magnus_1..3).
double standingActivation(const std::string& muscle, const CsvTable& setA) {
  double found = -1.0;
  for (size_t r = 0; r < setA.rows(); ++r) {
    const std::string& n = setA.text(r, "name");
    if (n != muscle && n.rfind(muscle + "_", 0) != 0) continue;
    double a = setA.number(r, "standing_activation");
    if (found >= 0.0 && a != found)
      throw InputError("muscle " + muscle + ": its set-A parts have different standing levels");
    found = a;
  }
  if (found < 0.0)
    throw InputError("muscle " + muscle + ": no standing activation (not in soni2006_set_a)");
  return found;
}

}  // namespace

std::vector<std::string> muscleSetNames() { return {"soni2006_set_a", "mo2018_set_b"}; }

std::vector<std::string> musclesOf(const std::string& set) {
  CsvTable t = table(set);
  std::vector<std::string> names;
  for (size_t r = 0; r < t.rows(); ++r) names.push_back(t.text(r, "name"));
  return names;
}

void addMuscleSet(const MuscleSetOptions& o, const LowerLimbShapes& shapes, Model& model) {
  CsvTable t = table(o.set);
  CsvTable setA = table("soni2006_set_a");
  bool bars = !t.hasColumn("l_tendon_slack_m");  // set A: Hill bars without tendon
  for (const auto& [name, profile] : o.profiles) {
    bool known = false;
    for (size_t r = 0; r < t.rows(); ++r) known = known || t.text(r, "name") == name;
    if (!known) throw InputError("no muscle \"" + name + "\" in the set " + o.set);
  }
  for (const LegFrames& leg : shapes.legs) {
    for (size_t r = 0; r < t.rows(); ++r) {
      const std::string name = t.text(r, "name");
      HillMuscleParams p;
      p.name = leg.prefix + name;
      p.path = parsePath(t, r, leg);
      p.maxForce = t.number(r, "f_max_N");
      // Lengths scale with the leg (the thigh's scale for thigh and hip muscles would do as
      // well; the knee's is the mean of thigh and shank).
      p.optimalLength = t.number(r, "l_opt_m") * leg.sKnee;
      if (!bars) {
        p.tendonSlackLength = t.number(r, "l_tendon_slack_m") * leg.sKnee;
        p.pennation = t.number(r, "pennation_deg") * kDeg;
      }
      p.maxVelocity = wintersMaxVelocity(p.optimalLength, o.fastFibreFraction);
      switch (o.state) {
        case MuscleState::Unaware:
          p.initialActivation =
              bars ? t.number(r, "standing_activation") : standingActivation(name, setA);
          p.reflex = {true, o.reflexThresholdStrain, o.reflexDelay, o.reflexExcitation};
          break;
        case MuscleState::Bracing:
          p.initialActivation = 1.0;
          break;
        case MuscleState::Cadaver:
          p.initialActivation = 0.005;
          break;
      }
      if (auto it = o.profiles.find(name); it != o.profiles.end()) {
        p.profile = it->second;
        p.initialActivation = it->second.at(0.0);
      }
      model.elements.push_back(std::make_unique<HillMuscle>(p));
    }
  }
}

}  // namespace legsim
