#include "input/CriteriaInput.h"

#include "core/Model.h"
#include "rigid/Ligament.h"

namespace legsim {
namespace {

// The failures that end the impact phase: a knee ligament of either leg whose every fibre has
// failed (its `.failed_fibres` channel, which the FE knee fibres supersede while active), the first
// eroded element of an FE bone region, and a rigid long bone's glued section that broke (ADR 0022).
std::vector<EvaluationWindowSpec::Failure> structuralFailures(const Model& m) {
  std::vector<EvaluationWindowSpec::Failure> out;
  for (const auto& e : m.elements) {
    if (const auto* lig = dynamic_cast<const Ligament*>(e.get())) {
      bool knee = false;
      for (const char* name : {".ACL", ".PCL", ".MCL", ".LCL"})
        knee = knee || lig->name().ends_with(name);
      if (!knee) continue;
      const size_t n = lig->fibres().size();
      out.push_back({lig->name() + ".failed_fibres", static_cast<double>(n),
                     lig->name() + " ruptured (all " + std::to_string(n) + " fibres failed)"});
      continue;
    }
    std::vector<ChannelSpec> channels;
    e->listChannels(channels);
    for (const auto& c : channels)
      if (c.name == e->name() + ".eroded_elements")
        out.push_back({c.name, 1.0, e->name() + " fractured (its first element eroded)"});
  }
  for (const auto& f : m.fixtures)
    if (f.kind == FixtureSpec::Kind::Glue && f.fracture.bendingMoment > 0.0)
      out.push_back({f.name + ".fractured", 1.0, f.name + " fractured (rigid bone)"});
  return out;
}

}  // namespace

void readCriteria(const TomlReader& root, Model& m) {
  EvaluationWindowSpec& w = m.window;
  if (auto t = root.optionalTable("criteria")) {
    const std::string kind = t->choice("window", {"impact", "fixed", "run"}, "impact");
    w.kind = kind == "impact"  ? EvaluationWindowSpec::Kind::Impact
             : kind == "fixed" ? EvaluationWindowSpec::Kind::Fixed
                               : EvaluationWindowSpec::Kind::Run;
    if (w.kind == EvaluationWindowSpec::Kind::Fixed) {
      w.end = t->quantity("end", dim::time);
      if (!(w.end > 0.0 && w.end <= m.endTime))
        t->fail("end", "must be a time within the run, above 0 and at most simulation.end_time");
    } else if (t->has("end")) {
      t->fail("end", "is read only with window = \"fixed\"");
    }
    if (w.kind == EvaluationWindowSpec::Kind::Impact) {
      w.margin = t->quantity("margin", dim::time, w.margin);
      if (!(w.margin >= 0.0 && w.margin <= m.endTime))
        t->fail("margin", "must be a time from 0 to simulation.end_time");
    } else if (t->has("margin")) {
      t->fail("margin", "is read only with window = \"impact\"");
    }
  }
  if (w.kind == EvaluationWindowSpec::Kind::Impact) w.failures = structuralFailures(m);
}

}  // namespace legsim
