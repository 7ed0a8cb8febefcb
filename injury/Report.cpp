#include "injury/Report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/Math.h"
#include "injury/CurveFile.h"
#include "input/CsvTable.h"

namespace legsim {

namespace {

struct Table {
  std::vector<std::string> names;  // "time [s]", "impactor.force [N]", ...
  std::vector<std::vector<double>> columns;
  const char* xLabel = " ms";  // the first column's label on the axis, and its display scale
  double xScale = 1e3;
};

Table readChannels(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  CsvTable csv(text.str(), path);
  Table t;
  t.names = csv.columns();
  t.columns.assign(t.names.size(), std::vector<double>(csv.rows()));
  for (size_t c = 0; c < t.names.size(); ++c)
    for (size_t r = 0; r < csv.rows(); ++r) t.columns[c][r] = csv.number(r, t.names[c]);
  return t;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

// One line plot: time in ms against the channels given (same unit), scaled by `scale` for display;
// with a reference, its corridor (grey band) or curve (dashed) drawn behind.
std::string plot(const Table& t, const std::string& title, const std::vector<std::string>& channels,
                 const std::string& unit, double scale, const ReferenceFile* ref = nullptr) {
  const double W = 640, H = 260, L = 60, R = 10, T = 25, B = 35;
  std::vector<int> cols;
  for (const auto& ch : channels)
    for (size_t c = 0; c < t.names.size(); ++c)
      if (t.names[c].rfind(ch + " [", 0) == 0) cols.push_back(static_cast<int>(c));
  if (cols.empty() || t.columns[0].size() < 2) return "";
  const auto& time = t.columns[0];
  double t0 = time.front(), t1 = time.back(), lo = 0.0, hi = 0.0;
  for (int c : cols)
    for (double v : t.columns[c]) lo = std::min(lo, v * scale), hi = std::max(hi, v * scale);
  std::vector<const Curve*> refCurves;
  if (ref)
    refCurves = ref->corridor ? std::vector{&ref->lower, &ref->upper} : std::vector{&ref->value};
  for (const Curve* c : refCurves)
    for (size_t i = 0; i < c->t.size(); ++i)
      if (c->t[i] >= t0 && c->t[i] <= t1)
        lo = std::min(lo, c->y[i] * scale), hi = std::max(hi, c->y[i] * scale);
  if (hi - lo < 1e-12) hi = lo + 1.0;
  auto x = [&](double s) { return L + (s - t0) / (t1 - t0) * (W - L - R); };
  auto y = [&](double v) { return T + (hi - v) / (hi - lo) * (H - T - B); };
  // Reference points inside the plotted time range, in order (reversed for a band's lower edge).
  auto points = [&](const Curve& c, bool reversed) {
    std::ostringstream p;
    p.precision(4);
    for (size_t k = 0; k < c.t.size(); ++k) {
      size_t i = reversed ? c.t.size() - 1 - k : k;
      if (c.t[i] >= t0 && c.t[i] <= t1) p << x(c.t[i]) << ',' << y(c.y[i] * scale) << ' ';
    }
    return p.str();
  };
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  std::ostringstream os;
  os.precision(4);
  os << "<figure><svg width='" << W << "' height='" << H << "' viewBox='0 0 " << W << ' ' << H
     << "'><rect x='" << L << "' y='" << T << "' width='" << W - L - R << "' height='" << H - T - B
     << "' fill='none' stroke='#999'/>";
  os << "<text x='" << L << "' y='15' font-size='13'>" << escape(title) << " [" << unit
     << "]</text>";
  os << "<text x='" << L << "' y='" << H - 8 << "' font-size='11'>" << t0 * t.xScale << t.xLabel
     << "</text>";
  os << "<text x='" << W - R - 80 << "' y='" << H - 8 << "' font-size='11'>" << t1 * t.xScale
     << t.xLabel << "</text>";
  os << "<text x='2' y='" << T + 10 << "' font-size='11'>" << hi << "</text>";
  os << "<text x='2' y='" << H - B << "' font-size='11'>" << lo << "</text>";
  if (ref && ref->corridor)
    os << "<polygon fill='#ddd' stroke='none' points='" << points(ref->upper, false)
       << points(ref->lower, true) << "'/>";
  else if (ref)
    os << "<polyline fill='none' stroke='#000' stroke-dasharray='5,3' points='"
       << points(ref->value, false) << "'/>";
  if (lo < 0 && hi > 0)
    os << "<line x1='" << L << "' x2='" << W - R << "' y1='" << y(0) << "' y2='" << y(0)
       << "' stroke='#ccc'/>";
  for (size_t k = 0; k < cols.size(); ++k) {
    os << "<polyline fill='none' stroke='" << colours[k % 6] << "' points='";
    for (size_t i = 0; i < time.size(); ++i)
      os << x(time[i]) << ',' << y(t.columns[cols[k]][i] * scale) << ' ';
    os << "'/><text x='" << W - R - 200 << "' y='" << T + 14 + 13.0 * static_cast<double>(k)
       << "' font-size='11' fill='" << colours[k % 6] << "'>" << escape(t.names[cols[k]])
       << "</text>";
  }
  os << "</svg></figure>\n";
  return os.str();
}

}  // namespace

// The femur bending moment along the shaft, section 1 (upper cut) to 16 (lower cut): each
// section's peak and its value at the peak femur axial force, from the summary's criteria.
std::string femurDiagram(const nlohmann::json& summary, const std::string& side) {
  Table d;
  d.names = {"section [1]", "peak [N*m]", "at the peak axial force [N*m]"};
  d.columns.assign(3, {});
  d.xLabel = "";
  d.xScale = 1.0;
  for (const auto& c : summary["criteria"]) {
    const std::string name = c["name"].get<std::string>(), prefix = side + "femur.section_";
    if (name.rfind(prefix, 0) != 0) continue;
    int k = std::stoi(name.substr(prefix.size(), 2));
    bool peak = name.find("_peak_axial") == std::string::npos;
    if (peak) d.columns[0].push_back(k);
    d.columns[peak ? 1 : 2].push_back(c["value"].get<double>());
  }
  if (d.columns[0].size() < 2 || d.columns[1].size() != d.columns[2].size()) return "";
  return plot(
      d, side + "femur bending moment along the shaft, section 1 (upper cut) to 16 (lower cut)",
      {"peak", "at the peak axial force"}, "N*m", 1.0);
}

// Each reference drawn with its channel, and its ISO/TS 18571 rating from summary.json.
void referencePlots(std::ostream& out, const Table& t, const nlohmann::json& summary,
                    const std::vector<ReferenceSpec>& refs) {
  if (refs.empty()) return;
  out << "<h2>References</h2>\n";
  for (size_t i = 0; i < refs.size(); ++i) {
    const ReferenceSpec& r = refs[i];
    ReferenceFile f = parseReference(r.text, r.file);
    std::string unit;
    for (const auto& n : t.names)
      if (n.rfind(r.channel + " [", 0) == 0)
        unit = n.substr(r.channel.size() + 2, n.size() - r.channel.size() - 3);
    out << plot(t, r.channel + " against " + (f.corridor ? "corridor " : "reference ") + r.file,
                {r.channel}, unit, 1.0, &f);
    out << "<p>" << escape(r.file) << ": " << escape(r.source);
    const auto& e = summary["references"][i];
    if (e.contains("iso18571")) {
      const auto& s = e["iso18571"];
      out << ". ISO/TS 18571: R = " << s["rating"].get<double>() << " ("
          << s["grade"].get<std::string>() << "); Z " << s["corridor"].get<double>() << ", E_P "
          << s["phase"].get<double>() << ", E_M " << s["magnitude"].get<double>() << ", E_S "
          << s["slope"].get<double>();
    } else if (e.contains("iso18571_note")) {
      out << ". " << escape(e["iso18571_note"].get<std::string>());
    }
    out << "</p>\n";
  }
}

namespace {

// The step-refinement check of `legsim run --convergence` (DIR/convergence.json), when there is
// one: each output's relative change at half the step, and whether it was flagged.
std::map<std::string, std::pair<double, bool>> stepChanges(const std::string& dir) {
  std::map<std::string, std::pair<double, bool>> out;
  std::ifstream in(dir + "/convergence.json");
  if (!in) return out;
  const nlohmann::json c = nlohmann::json::parse(in);
  for (const auto& o : c["outputs"])
    out[o["name"].get<std::string>()] = {o.value("relative_change", 0.0), o["flag"].get<bool>()};
  return out;
}

// The criteria over the evaluation window, each with its whole-run value and, after a
// step-refinement check, its change at half the step (flagged beyond the check's tolerance).
void criteriaTable(std::ostream& out, const nlohmann::json& s, const std::string& dir) {
  if (s.contains("evaluation_window"))
    out << "<p>Criteria and peaks over the evaluation window, "
        << escape(s["evaluation_window"]["description"].get<std::string>())
        << " (ADR 0021); the whole run's values beside them.</p>\n";
  std::map<std::string, double> wholeRun;
  if (s.contains("criteria_whole_run"))
    for (const auto& c : s["criteria_whole_run"])
      wholeRun[c["name"].get<std::string>()] = c["value"].get<double>();
  const auto changes = stepChanges(dir);
  out << "<h2>Criteria</h2><table><tr><th>criterion</th><th>value</th><th>unit</th><th>at</th>"
         "<th>limit</th><th>whole run</th>"
      << (changes.empty() ? "" : "<th>change at h/2</th>") << "<th>source</th></tr>\n";
  for (const auto& c : s["criteria"]) {
    const std::string name = c["name"].get<std::string>();
    out << "<tr><td>" << escape(name) << "</td><td class='n'>" << c["value"].get<double>()
        << "</td><td>" << escape(c["unit"].get<std::string>()) << "</td><td class='n'>"
        << c["time_s"].get<double>() * 1e3 << " ms</td><td class='n'>"
        << c["threshold"].get<double>() << "</td><td class='n'>";
    if (auto w = wholeRun.find(name); w != wholeRun.end()) out << w->second;
    out << "</td>";
    if (!changes.empty()) {
      auto it = changes.find(name);
      out << "<td class='n'>";
      if (it != changes.end())
        out << (it->second.second ? "<b>MOVED " : "") << 100.0 * it->second.first << " %"
            << (it->second.second ? "</b>" : "");
      out << "</td>";
    }
    out << "<td>" << escape(c["source"].get<std::string>()) << "</td></tr>\n";
  }
  out << "</table>\n";
}

// Under the title: which legsim built the report from which scenario text, then the scenario's
// description; when overrides changed it, the description is flagged as the text as written and
// the values used follow, so a reader never takes "25 km/h" for a run at 40 km/h.
void provenanceLines(std::ostream& out, const nlohmann::json& s) {
  static const nlohmann::json none = nlohmann::json::object();
  const auto& p = s.value("provenance", none);
  const auto& used = s["scenario"].value("values_used", none);
  out << "<p class='provenance'>legsim " << escape(p.value("legsim_version", "unknown")) << " ("
      << escape(p.value("build_type", "")) << "), scenario "
      << escape(p.value("scenario_file", "unknown")) << ", sha256 "
      << escape(p.value("scenario_sha256", "")) << "</p>\n<p>";
  if (!used.empty()) out << "<b>Description as written; overridden below.</b> ";
  out << escape(s["scenario"].value("description", std::string())) << "</p>\n";
  if (used.empty()) return;
  out << "<p>Overrides (value used):</p><ul>\n";
  for (const auto& [key, value] : used.items())
    out << "<li><code>" << escape(key) << " = " << escape(value.get<std::string>())
        << "</code></li>\n";
  out << "</ul>\n";
}

}  // namespace

void writeReport(const std::string& dir, const std::vector<ReferenceSpec>& references) {
  Table t = readChannels(dir + "/channels.csv");
  std::ifstream js(dir + "/summary.json");
  if (!js) throw std::runtime_error(dir + "/summary.json: cannot read");
  nlohmann::json s = nlohmann::json::parse(js);
  std::ofstream out(dir + "/report.html");
  if (!out) throw std::runtime_error(dir + "/report.html: cannot write");
  const std::string name = s["scenario"]["name"].get<std::string>();
  out << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>legsim: " << escape(name)
      << "</title><style>body{font-family:sans-serif;margin:2em;max-width:60em}"
         "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 8px;"
         "text-align:left}td.n{text-align:right}</style></head><body>\n";
  out << "<h1>" << escape(name) << "</h1>\n";
  provenanceLines(out, s);
  const auto& status = s["status"];
  out << "<p>" << (status["completed"].get<bool>() ? "completed" : "STOPPED EARLY: ")
      << escape(status.value("message", "")) << "; " << status["steps"].get<long>() << " steps, "
      << status["simulated_time_s"].get<double>() * 1e3 << " ms simulated.</p>\n";
  criteriaTable(out, s, dir);
  if (s.contains("criteria_note"))
    out << "<p>" << escape(s["criteria_note"].get<std::string>()) << "</p>\n";
  out << "<h2>Ligament failures</h2><ul>\n";
  for (const auto& f : s["ligament_failures"])
    out << "<li>" << escape(f["element"].get<std::string>()) << ": "
        << escape(f["event"].get<std::string>()) << " at " << f["time_s"].get<double>() * 1e3
        << " ms</li>\n";
  out << "</ul>\n<h2>Channels</h2>\n";
  for (const char* side : {"right.", "left."}) {
    std::string p = side;
    out << plot(t, p + "knee bending angle (valgus +)", {p + "knee.bending_angle"}, "deg",
                1.0 / kDeg);
    out << plot(t, p + "knee shear displacement (medial +)", {p + "knee.shear_displacement"}, "mm",
                1e3);
    out << plot(t, p + "knee ligament forces",
                {p + "ACL.force", p + "PCL.force", p + "MCL.force", p + "LCL.force"}, "N", 1.0);
    out << plot(t, p + "tibia section loads (axial, + tension)",
                {p + "tibia.upper.axial_force", p + "tibia.lower.axial_force"}, "N", 1.0);
    out << plot(t, p + "tibia bending moments",
                {p + "tibia.upper.bending_moment", p + "tibia.lower.bending_moment"}, "N*m", 1.0);
    out << femurDiagram(s, p);
  }
  for (size_t c = 0; c < t.names.size(); ++c)
    if (t.names[c].find(".force [N]") != std::string::npos &&
        t.names[c].find("impactor") != std::string::npos)
      out << plot(t, "impactor force", {t.names[c].substr(0, t.names[c].find(" ["))}, "N", 1.0);
  referencePlots(out, t, s, references);
  out << "<p>Plots are the channels.csv rows (unfiltered); criteria use CFC 600 on every step.</p>"
         "</body></html>\n";
}

}  // namespace legsim
