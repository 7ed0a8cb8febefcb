#include "injury/Summary.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "injury/Criteria.h"
#include "injury/ReferenceRating.h"
#include "input/Provenance.h"

namespace legsim {
namespace {

struct Peak {
  double value, time;
};

Peak largestMagnitude(const ChannelPeak& p) {
  return std::abs(p.maxValue) >= std::abs(p.minValue) ? Peak{p.maxValue, p.maxTime}
                                                      : Peak{p.minValue, p.minTime};
}

using nlohmann::json;

// Per FE bone region (channels <region>.max_von_mises etc., substructures/ShaftSubstructure.h):
// peak von Mises stress, peak plastic strain, eroded elements at the end, and the fractures
// (eroded elements, where and when).
json boneRegions(const ChannelRecorder& rec, std::map<std::string, json>& fractures) {
  json out = json::array();
  const std::string key = ".max_von_mises";
  for (int c = 0; c < rec.size(); ++c) {
    const std::string& name = rec.spec(c).name;
    if (!name.ends_with(key)) continue;
    std::string region = name.substr(0, name.size() - key.size());
    auto peakOf = [&](const std::string& suffix) { return rec.peak(rec.find(region + suffix)); };
    json f = fractures.count(region) ? fractures[region] : json::array();
    out.push_back({{"region", region},
                   {"peak_von_mises_Pa", rec.peak(c).maxValue},
                   {"peak_von_mises_time_s", rec.peak(c).maxTime},
                   {"peak_plastic_strain", peakOf(".max_plastic_strain").maxValue},
                   {"eroded_elements", peakOf(".eroded_elements").maxValue},
                   {"fractures", f}});
  }
  return out;
}

// A peak in the last step of its span (the window, or the run) is the span's edge, not a peak:
// the value was still rising when the span closed, and moves with where it closes.
struct SpanEnd {
  double end = 0.0, step = 0.0;
  bool at(double t) const { return t >= end - 1.5 * step; }
};

// The run.log line's ending: the flag of a peak at the span's end, and the newline.
std::string stillRising(const SpanEnd& span, double t) {
  return span.at(t) ? " at the window's end: still rising\n" : "\n";
}

SpanEnd windowEnd(const Simulation& sim) {
  const EvaluationWindow& w = sim.window();
  return {w.closed() ? w.end() : sim.time(), sim.model().timeStep};
}

json criteriaJson(const std::vector<Criterion>& list, const SpanEnd& span) {
  json out = json::array();
  for (const auto& c : list)
    out.push_back({{"name", c.name},
                   {"value", c.value},
                   {"unit", c.unit},
                   {"time_s", c.time},
                   {"at_window_end", span.at(c.time)},
                   {"threshold", c.threshold},
                   {"source", c.source}});
  return out;
}

json windowJson(const Simulation& sim) {
  const EvaluationWindow& w = sim.window();
  return {{"kind", w.kindName()},
          {"start_s", 0.0},
          {"end_s", w.closed() ? w.end() : sim.time()},
          {"description", w.describe(sim.time())}};
}

}  // namespace

nlohmann::json summaryJson(const Simulation& sim, const RunStatus& status,
                           const RunCriteria& criteriaLists) {
  using nlohmann::json;
  const Model& m = sim.model();
  const ChannelRecorder& rec = sim.recorder();
  json j;
  j["schema"] = "legsim.summary/1";
  j["provenance"] = provenanceJson(m.source);
  // The description is the scenario's text as written; values_used is what the overrides changed.
  j["scenario"] = {
      {"name", m.name}, {"description", m.description}, {"values_used", valuesUsedJson(m.source)}};
  j["status"] = {{"completed", status.completed},
                 {"message", status.message},
                 {"simulated_time_s", sim.time()},
                 {"steps", sim.steps()},
                 {"wall_time_s", status.wallSeconds}};
  j["evaluation_window"] = windowJson(sim);
  json headlines = json::array();
  for (const auto& h : m.headlines) {
    int c = rec.find(h.channel);
    if (c < 0) continue;
    Peak p = largestMagnitude(rec.peak(c));
    headlines.push_back({{"label", h.label},
                         {"channel", h.channel},
                         {"unit", rec.spec(c).unit},
                         {"peak", p.value},
                         {"time_s", p.time}});
  }
  j["headline"] = headlines;
  json peaks = json::object();
  const SpanEnd span = windowEnd(sim);
  for (int c = 0; c < rec.size(); ++c) {
    const auto& spec = rec.spec(c);
    const auto& p = rec.peak(c);
    const auto& run = rec.runPeak(c);
    peaks[spec.name] = {{"unit", spec.unit},
                        {"max", p.maxValue},
                        {"max_time_s", p.maxTime},
                        {"max_at_window_end", span.at(p.maxTime)},
                        {"min", p.minValue},
                        {"min_time_s", p.minTime},
                        {"min_at_window_end", span.at(p.minTime)},
                        {"whole_run",
                         {{"max", run.maxValue},
                          {"max_time_s", run.maxTime},
                          {"min", run.minValue},
                          {"min_time_s", run.minTime}}}};
  }
  j["peaks"] = peaks;
  json failures = json::array(), reflexes = json::array(), releases = json::array();
  std::map<std::string, json> fractures;
  for (const auto& e : sim.events()) {
    json entry = {{"element", e.element}, {"event", e.what}, {"time_s", e.time}};
    if (e.kind == ElementEvent::Kind::Fracture)
      fractures[e.element].push_back(entry);
    else
      (e.kind == ElementEvent::Kind::Failure  ? failures
       : e.kind == ElementEvent::Kind::Reflex ? reflexes
                                              : releases)
          .push_back(entry);
  }
  j["ligament_failures"] = failures;
  j["bone"] = boneRegions(rec, fractures);
  // Rigid-mode fractures (ADR 0022): the glued sections that broke, not FE regions.
  json rigid = json::array();
  for (const auto& [element, list] : fractures)
    if (rec.find(element + ".fractured") >= 0)
      for (const auto& e : list) rigid.push_back(e);
  j["rigid_fractures"] = rigid;
  j["reflexes"] = reflexes;
  j["activation_releases"] = releases;
  j["model_notes"] = sim.model().notes;
  j["criteria"] = criteriaJson(criteriaLists.window, span);
  j["criteria_whole_run"] = criteriaJson(criteriaLists.wholeRun, {sim.time(), m.timeStep});
  if (std::string note = criteriaNote(sim.recorder()); !note.empty()) j["criteria_note"] = note;
  j["references"] = rateReferences(m, rec);
  const EnergyBalance& e = sim.energy();
  j["energy_J"] = {{"kinetic", e.kinetic},
                   {"gravity", e.gravity},
                   {"stored", e.stored},
                   {"dissipated_viscous", e.dissipated},
                   {"dissipated_hysteresis_damage", e.dissipatedState},
                   {"input_work", e.inputWork},
                   {"constraint_work", e.constraintWork},
                   {"initial", e.initial},
                   {"balance_error", e.error()},
                   {"scale", sim.energyScale()}};
  return j;
}

void writeSummary(const Simulation& sim, const RunStatus& status, const RunCriteria& criteria,
                  const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << summaryJson(sim, status, criteria).dump(2) << "\n";
  if (!out.flush()) throw std::runtime_error(path + ": write failed");
}

std::string summaryTable(const Simulation& sim, const RunStatus& status,
                         const RunCriteria& criteriaLists) {
  const std::vector<Criterion>& criteria = criteriaLists.window;
  const Model& m = sim.model();
  const ChannelRecorder& rec = sim.recorder();
  std::ostringstream os;
  char line[256];
  os << "scenario " << m.name
     << (status.completed ? "" : "  (STOPPED EARLY: " + status.message + ")") << "\n";
  os << "  peaks and criteria over the window " << sim.window().describe(sim.time()) << "\n";
  const SpanEnd span = windowEnd(sim);
  for (const auto& h : m.headlines) {
    int c = rec.find(h.channel);
    if (c < 0) continue;
    Peak p = largestMagnitude(rec.peak(c));
    const std::string& unit = rec.spec(c).unit;
    double shown = p.value;
    std::string u = unit;
    if (unit == "rad") shown *= 1.0 / kDeg, u = "deg";
    if (unit == "m") shown *= 1e3, u = "mm";
    std::snprintf(line, sizeof line, "  %-44s %10.1f %-4s at %6.1f ms", h.label.c_str(), shown,
                  u.c_str(), p.time * 1e3);
    os << line << stillRising(span, p.time);
  }
  for (int c = 0; c < rec.size(); ++c) {
    const auto& name = rec.spec(c).name;
    if (!name.ends_with(".force") || name.find("knee.") != std::string::npos) continue;
    bool ligament = false;
    for (const char* l : {".ACL.", ".PCL.", ".MCL.", ".LCL."})
      if (name.find(l) != std::string::npos) ligament = true;
    if (!ligament) continue;
    std::snprintf(line, sizeof line, "  %-44s %10.1f N    at %6.1f ms", ("peak " + name).c_str(),
                  rec.peak(c).maxValue, rec.peak(c).maxTime * 1e3);
    os << line << stillRising(span, rec.peak(c).maxTime);
  }
  auto events = sim.events();
  for (const auto& e : events)
    if (e.kind == ElementEvent::Kind::Fracture && rec.find(e.element + ".fractured") >= 0) {
      std::snprintf(line, sizeof line, "  %-44s            at %6.1f ms\n",
                    (e.element + " fractured").c_str(), e.time * 1e3);
      os << line;
    }
  std::erase_if(events,
                [](const ElementEvent& e) { return e.kind != ElementEvent::Kind::Failure; });
  if (events.empty()) os << "  no ligament fibre failed\n";
  std::map<std::string, std::pair<int, double>> first;
  for (const auto& e : events) {
    auto& f = first[e.element];
    if (f.first == 0 || e.time < f.second) f.second = e.time;
    ++f.first;
  }
  for (const auto& [element, f] : first) {
    std::snprintf(line, sizeof line, "  %-44s %4d fibre(s), first at %6.1f ms\n",
                  (element + " failed").c_str(), f.first, f.second * 1e3);
    os << line;
  }
  for (const auto& c : criteria) {
    if (c.name.find("tibia_index_revised") == std::string::npos &&
        c.name.find("axial_compression") == std::string::npos &&
        c.name.find("femur.bending_moment_peak") == std::string::npos)
      continue;
    bool unitless = c.unit == "1";
    std::snprintf(line, sizeof line, "  %-44s %10.*f %-4s at %6.1f ms", c.name.c_str(),
                  unitless ? 2 : 0, c.value, unitless ? "" : c.unit.c_str(), c.time * 1e3);
    os << line;
    if (c.threshold > 0) {
      std::snprintf(line, sizeof line, " (limit %g)", c.threshold);
      os << line;
    }
    os << stillRising(span, c.time);
  }
  std::snprintf(line, sizeof line,
                "  energy balance error %.3g J of %.3g J; %ld steps in %.2f s wall\n",
                sim.energy().error(), sim.energyScale(), sim.steps(), status.wallSeconds);
  os << line;
  return os.str();
}

}  // namespace legsim
