#include "sweep/CaseRunner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/Simulation.h"
#include "injury/Criteria.h"
#include "injury/StepRefinement.h"
#include "injury/Summary.h"
#include "input/Scenario.h"
#include "rigid/PaddedContact.h"

namespace legsim {
namespace {

const std::vector<std::string> kLegs = {"right.", "left."};
const char* const kLigaments[] = {"ACL", "PCL", "MCL", "LCL"};

// Criteria (injury/Criteria.h) reported per leg: name after the leg prefix, unit.
const std::vector<std::pair<std::string, std::string>> kCriteria = {
    {"tibia.upper.tibia_index_revised", "1"},
    {"tibia.lower.tibia_index_revised", "1"},
    {"tibia.upper.tibia_index_mertz", "1"},
    {"tibia.lower.tibia_index_mertz", "1"},
    {"tibia.upper.bending_moment_peak", "N*m"},
    {"tibia.lower.bending_moment_peak", "N*m"},
    {"femur.upper.axial_compression", "N"},
    {"femur.upper.bending_moment_peak", "N*m"},
    {"femur.lower.bending_moment_peak", "N*m"},
    {"femur.bending_moment_peak", "N*m"},
    {"femur.kth_risk_ais2", "1"},
    {"knee.bending_angle_peak", "rad"},
    {"knee.shear_displacement_peak", "m"},
    {"MCL.elongation_peak", "m"},
    {"ACL.elongation_peak", "m"},
    {"PCL.elongation_peak", "m"}};

// Channel peaks per leg and ligament: the channel's suffix, the column's suffix, unit, and how
// it is read: over the window with its time and whole-run value, over the window alone, or over
// the whole run (failed fibres: an outcome, not a peak).
enum class PeakColumns { TimedWindow, Window, WholeRun };
struct LigamentPeak {
  const char *channel, *column, *unit;
  PeakColumns read;
};
const LigamentPeak kLigamentPeaks[] = {
    {"force", "force_peak", "N", PeakColumns::TimedWindow},
    {"max_strain", "strain_peak", "1", PeakColumns::Window},
    {"failed_fibres", "failed_fibres", "1", PeakColumns::WholeRun}};

// With a step check (SweepSpec::stepCheckTolerance), after the summary columns.
const char* const kStepCheckColumns[] = {"step_check.compared [1]", "step_check.flagged [1]",
                                         "step_check.largest_change [1]", "step_check.moved"};

// The glued sections of the rigid long bones: the time each fractured (ADR 0022), empty if not.
const char* const kSections[] = {"femur.upper", "femur.lower", "tibia.upper", "tibia.lower"};

// Eroded (fractured) elements of the FE shafts by the end; empty for a bone without a window.
const char* const kFeShafts[] = {"femur_shaft", "tibia_shaft"};

// A peak's three columns: over the evaluation window, its time, over the whole run (ADR 0021).
void addTimedColumns(std::vector<std::string>& out, const std::string& name,
                     const std::string& unit) {
  out.push_back(name + " [" + unit + "]");
  out.push_back(name + ".time [s]");
  out.push_back(name + ".whole_run [" + unit + "]");
}

std::vector<std::string> makeSummaryColumns() {
  std::vector<std::string> out;
  for (const auto& leg : kLegs) {
    for (const auto& [name, unit] : kCriteria) addTimedColumns(out, leg + name, unit);
    for (const char* lig : kLigaments)
      for (const auto& p : kLigamentPeaks) {
        const std::string name = leg + lig + "." + p.column;
        if (p.read == PeakColumns::TimedWindow)
          addTimedColumns(out, name, p.unit);
        else
          out.push_back(name + " [" + p.unit + "]");
      }
    for (const char* shaft : kFeShafts) out.push_back(leg + shaft + ".fe.eroded_elements [1]");
    for (const char* section : kSections) out.push_back(leg + section + ".fracture_time [s]");
  }
  out.push_back("impactor.force_peak [N]");
  out.push_back("evaluation_window.end [s]");
  out.push_back("energy.balance_error [J]");
  out.push_back("simulated_time [s]");
  return out;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", v);
  return text;
}

// The summary cells ("" for a measure the model does not have, e.g. the left leg).
std::vector<std::string> summarise(const Simulation& sim, const RunCriteria& criteria) {
  const ChannelRecorder& rec = sim.recorder();
  std::map<std::string, Criterion> window, whole;
  for (auto& c : criteria.window) window[c.name] = c;
  for (auto& c : criteria.wholeRun) whole[c.name] = c;
  const std::vector<ElementEvent> events = sim.events();
  std::vector<std::string> out;
  auto cells = [&](bool present, double value, double time, double wholeRun) {
    out.push_back(present ? number(value) : "");
    out.push_back(present ? number(time) : "");
    out.push_back(present ? number(wholeRun) : "");
  };
  for (const auto& leg : kLegs) {
    for (const auto& [name, unit] : kCriteria) {
      auto w = window.find(leg + name), r = whole.find(leg + name);
      const bool present = w != window.end() && r != whole.end();
      cells(present, present ? w->second.value : 0, present ? w->second.time : 0,
            present ? r->second.value : 0);
    }
    for (const char* lig : kLigaments)
      for (const auto& p : kLigamentPeaks) {
        const int c = rec.find(leg + lig + "." + p.channel);
        if (p.read == PeakColumns::TimedWindow)
          cells(c >= 0, c >= 0 ? rec.peak(c).maxValue : 0, c >= 0 ? rec.peak(c).maxTime : 0,
                c >= 0 ? rec.runPeak(c).maxValue : 0);
        else if (c < 0)
          out.push_back("");
        else
          out.push_back(
              number((p.read == PeakColumns::WholeRun ? rec.runPeak(c) : rec.peak(c)).maxValue));
      }
    for (const char* shaft : kFeShafts) {
      const int c = rec.find(leg + shaft + ".fe.eroded_elements");
      out.push_back(c < 0 ? "" : number(rec.runPeak(c).maxValue));
    }
    for (const char* section : kSections) {
      std::string cell;
      for (const auto& e : events)
        if (e.kind == ElementEvent::Kind::Fracture && e.element == leg + section)
          cell = number(e.time);
      out.push_back(cell);
    }
  }
  // The largest contact force of any impactor (its pad's force channel). An impactor's pad is
  // named after its body; a seat's padded surfaces are not bodies and are left out.
  double impact = -1.0;
  const auto& bodies = sim.model().bodies;
  for (const auto& e : sim.model().elements) {
    if (!dynamic_cast<const PaddedContact*>(e.get())) continue;
    const bool impactor = std::any_of(bodies.begin(), bodies.end(),
                                      [&](const BodySpec& b) { return b.name == e->name(); });
    if (int c = rec.find(e->name() + ".force"); impactor && c >= 0)
      impact = std::max(impact, rec.peak(c).maxValue);
  }
  out.push_back(impact < 0 ? "" : number(impact));
  out.push_back(number(sim.window().closed() ? sim.window().end() : sim.time()));
  out.push_back(number(sim.energy().error()));
  out.push_back(number(sim.time()));
  return out;
}

// The outputs a user reads (injury/StepRefinement.h), from a finished run.
std::map<std::string, UserOutput> outputsOf(const Simulation& sim, bool completed,
                                            const RunCriteria& criteria) {
  RunStatus status;
  status.completed = completed;
  return userOutputs(summaryJson(sim, status, criteria));
}

// The case again at half its step, against the run at its own step: how many outputs were
// compared and flagged, the largest |relative change|, and the flagged names (';'-separated), or
// why the half-step run gave nothing to compare.
std::vector<std::string> stepCheck(const SweepSpec& spec, const SweepCase& c, double h,
                                   const std::map<std::string, UserOutput>& atH) {
  std::vector<std::string> overrides = spec.overrides(c);
  char step[64];
  std::snprintf(step, sizeof step, "simulation.time_step=\"%.9g ms\"", 0.5e3 * h);
  overrides.push_back(step);
  std::string note;
  std::map<std::string, UserOutput> atHalf;
  try {
    auto model = loadScenario(spec.baseText, spec.baseFile, overrides);
    Simulation sim(*model);
    sim.recorder().keepHistory(criteriaChannels(kLegs));
    try {
      sim.run();
    } catch (const DivergenceError& e) {
      note = std::string("half-step run: ") + e.what() + "; ";
    }
    atHalf = outputsOf(sim, note.empty(), evaluateRunCriteria(sim.recorder(), kLegs));
  } catch (const std::exception& e) {
    return {"", "", "", std::string("half-step run: ") + e.what()};
  }
  int compared = 0, flagged = 0;
  double largest = 0.0;
  std::string moved = note;
  for (const OutputChange& o : compareOutputs(atH, atHalf, spec.stepCheckTolerance)) {
    compared += !std::isnan(o.valueH) && !std::isnan(o.valueHalf);
    largest = std::max(largest, std::abs(o.change));
    if (!o.flag) continue;
    ++flagged;
    moved += (moved.empty() || moved.back() == ' ' ? "" : ";") + o.name;
  }
  return {std::to_string(compared), std::to_string(flagged), number(largest), moved};
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

const std::vector<std::string>& summaryColumns() {
  static const std::vector<std::string> columns = makeSummaryColumns();
  return columns;
}

std::vector<std::string> resultsHeader(const SweepSpec& spec) {
  std::vector<std::string> h = {"case", "name"};
  h.insert(h.end(), spec.keys.begin(), spec.keys.end());
  h.push_back("status");
  h.push_back("message");
  h.insert(h.end(), summaryColumns().begin(), summaryColumns().end());
  if (spec.stepCheckTolerance > 0.0)
    h.insert(h.end(), std::begin(kStepCheckColumns), std::end(kStepCheckColumns));
  h.push_back("wall_time [s]");
  return h;
}

CaseRow runCase(const SweepSpec& spec, const SweepCase& c) {
  auto start = std::chrono::steady_clock::now();
  CaseRow row;
  row.index = c.index;
  row.fields = {std::to_string(c.index), c.name};
  for (const auto& v : c.values) row.fields.push_back(plainValue(v));
  std::string status = "completed", message;
  std::vector<std::string> summary(summaryColumns().size());
  std::vector<std::string> check(spec.stepCheckTolerance > 0.0 ? std::size(kStepCheckColumns) : 0);
  try {
    auto model = loadScenario(spec.baseText, spec.baseFile, spec.overrides(c));
    Simulation sim(*model);
    sim.recorder().keepHistory(criteriaChannels(kLegs));
    try {
      sim.run();
    } catch (const DivergenceError& e) {
      status = "diverged", message = e.what();  // the measures up to then are kept, as in `run`
    }
    const RunCriteria criteria = evaluateRunCriteria(sim.recorder(), kLegs);
    summary = summarise(sim, criteria);
    if (!check.empty())
      check = stepCheck(spec, c, model->timeStep, outputsOf(sim, status == "completed", criteria));
  } catch (const InputError& e) {
    status = "error", message = std::string("input error: ") + e.what();
  } catch (const std::exception& e) {
    status = "error", message = e.what();
  }
  row.completed = status == "completed";
  row.message = oneLine(message);
  row.fields.push_back(status);
  row.fields.push_back(oneLine(message));
  row.fields.insert(row.fields.end(), summary.begin(), summary.end());
  row.fields.insert(row.fields.end(), check.begin(), check.end());
  row.fields.push_back(
      number(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
  return row;
}

}  // namespace legsim
