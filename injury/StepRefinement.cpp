#include "injury/StepRefinement.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace legsim {
namespace {

using nlohmann::json;

json readSummary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not a summary (" + e.what() + ")");
  }
}

}  // namespace

std::map<std::string, UserOutput> userOutputs(const json& s) {
  std::map<std::string, UserOutput> out;
  for (const auto& c : s.value("criteria", json::array()))
    out[c.at("name").get<std::string>()] = {c.at("value").get<double>(),
                                            c.at("unit").get<std::string>()};
  for (const auto& h : s.value("headline", json::array()))
    out[h.at("channel").get<std::string>()] = {h.at("peak").get<double>(),
                                               h.at("unit").get<std::string>()};
  const json peaks = s.value("peaks", json::object());  // items() of a temporary would dangle
  for (const auto& [name, p] : peaks.items()) {
    const std::string tail = name.size() > 10 ? name.substr(name.size() - 10) : name;
    if (tail == ".ACL.force" || tail == ".PCL.force" || tail == ".MCL.force" ||
        tail == ".LCL.force")
      out[name] = {p.at("max").get<double>(), p.at("unit").get<std::string>()};
  }
  double first = -1.0;
  for (const auto& f : s.value("ligament_failures", json::array())) {
    double t = f.at("time_s").get<double>();
    if (first < 0.0 || t < first) first = t;
  }
  if (first >= 0.0) out["first ligament failure"] = {first, "s"};
  return out;
}

std::vector<OutputChange> compareOutputs(const std::map<std::string, UserOutput>& va,
                                         const std::map<std::string, UserOutput>& vb,
                                         double tolerance) {
  std::vector<OutputChange> out;
  const double nan = std::nan("");
  for (const auto& [name, x] : va) {
    auto it = vb.find(name);
    if (it == vb.end()) {
      out.push_back({name, x.unit, x.value, nan, 0.0, true});
      continue;
    }
    const double y = it->second.value;
    // Relative change against the finer run; outputs near zero are read against the larger one.
    const double scale = std::max(std::abs(y), std::abs(x.value));
    const double change = scale > 0.0 ? (x.value - y) / scale : 0.0;
    out.push_back({name, x.unit, x.value, y, change, std::abs(change) > tolerance});
  }
  for (const auto& [name, y] : vb)
    if (!va.count(name)) out.push_back({name, y.unit, nan, y.value, 0.0, true});
  return out;
}

StepCheckResult compareStepRuns(const std::string& outDir, const std::string& halfDir,
                                double tolerance, std::string& table) {
  const json a = readSummary(outDir + "/summary.json"), b = readSummary(halfDir + "/summary.json");
  StepCheckResult r;
  json rows = json::array();
  char line[256];
  std::snprintf(line, sizeof line, "step refinement (h against h/2, tolerance %.1f %%)\n",
                100 * tolerance);
  table = line;
  for (const OutputChange& c : compareOutputs(userOutputs(a), userOutputs(b), tolerance)) {
    r.flagged += c.flag;
    if (std::isnan(c.valueHalf) || std::isnan(c.valueH)) {
      const bool shipped = std::isnan(c.valueHalf);
      table +=
          "  " + c.name + (shipped ? ": only at the shipped step\n" : ": only at the half step\n");
      rows.push_back({{"name", c.name},
                      {shipped ? "value_h" : "value_half_h", shipped ? c.valueH : c.valueHalf},
                      {"flag", true}});
      continue;
    }
    ++r.compared;
    rows.push_back({{"name", c.name},
                    {"unit", c.unit},
                    {"value_h", c.valueH},
                    {"value_half_h", c.valueHalf},
                    {"relative_change", c.change},
                    {"flag", c.flag}});
    std::snprintf(line, sizeof line, "  %-46s %12.5g %12.5g %s %+7.2f %%%s\n", c.name.c_str(),
                  c.valueH, c.valueHalf, c.unit.c_str(), 100 * c.change,
                  c.flag ? "  <- moved" : "");
    table += line;
  }
  std::snprintf(line, sizeof line, "  %d of %d outputs moved by more than %.1f %%\n", r.flagged,
                r.compared, 100 * tolerance);
  table += line;
  const std::string path = outDir + "/convergence.json";
  std::ofstream out(path);
  out << json{{"schema", "legsim.convergence/1"},
              {"tolerance", tolerance},
              {"half_step_outputs", halfDir},
              {"compared", r.compared},
              {"flagged", r.flagged},
              {"outputs", rows}}
             .dump(2)
      << "\n";
  if (!out) throw std::runtime_error(path + ": cannot be written");
  return r;
}

}  // namespace legsim
