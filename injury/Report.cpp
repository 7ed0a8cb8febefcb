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
#include "input/CsvTable.h"

namespace legsim {

namespace {

struct Table {
  std::vector<std::string> names;  // "time [s]", "impactor.force [N]", ...
  std::vector<std::vector<double>> columns;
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

// One line plot: time in ms against the channels given (same unit), scaled by `scale` for display.
std::string plot(const Table& t, const std::string& title, const std::vector<std::string>& channels,
                 const std::string& unit, double scale) {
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
  if (hi - lo < 1e-12) hi = lo + 1.0;
  auto x = [&](double s) { return L + (s - t0) / (t1 - t0) * (W - L - R); };
  auto y = [&](double v) { return T + (hi - v) / (hi - lo) * (H - T - B); };
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  std::ostringstream os;
  os.precision(4);
  os << "<figure><svg width='" << W << "' height='" << H << "' viewBox='0 0 " << W << ' ' << H
     << "'><rect x='" << L << "' y='" << T << "' width='" << W - L - R << "' height='" << H - T - B
     << "' fill='none' stroke='#999'/>";
  os << "<text x='" << L << "' y='15' font-size='13'>" << escape(title) << " [" << unit
     << "]</text>";
  os << "<text x='" << L << "' y='" << H - 8 << "' font-size='11'>" << t0 * 1e3 << " ms</text>";
  os << "<text x='" << W - R - 50 << "' y='" << H - 8 << "' font-size='11'>" << t1 * 1e3
     << " ms</text>";
  os << "<text x='2' y='" << T + 10 << "' font-size='11'>" << hi << "</text>";
  os << "<text x='2' y='" << H - B << "' font-size='11'>" << lo << "</text>";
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

void writeReport(const std::string& dir) {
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
  out << "<h1>" << escape(name) << "</h1>\n<p>"
      << escape(s["scenario"].value("description", std::string())) << "</p>\n";
  const auto& status = s["status"];
  out << "<p>" << (status["completed"].get<bool>() ? "completed" : "STOPPED EARLY: ")
      << escape(status.value("message", "")) << "; " << status["steps"].get<long>() << " steps, "
      << status["simulated_time_s"].get<double>() * 1e3 << " ms simulated.</p>\n";
  out << "<h2>Criteria</h2><table><tr><th>criterion</th><th>value</th><th>unit</th><th>at</th>"
         "<th>limit</th><th>source</th></tr>\n";
  for (const auto& c : s["criteria"]) {
    out << "<tr><td>" << escape(c["name"].get<std::string>()) << "</td><td class='n'>"
        << c["value"].get<double>() << "</td><td>" << escape(c["unit"].get<std::string>())
        << "</td><td class='n'>" << c["time_s"].get<double>() * 1e3 << " ms</td><td class='n'>"
        << c["threshold"].get<double>() << "</td><td>" << escape(c["source"].get<std::string>())
        << "</td></tr>\n";
  }
  out << "</table>\n";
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
  }
  for (size_t c = 0; c < t.names.size(); ++c)
    if (t.names[c].find(".force [N]") != std::string::npos &&
        t.names[c].find("impactor") != std::string::npos)
      out << plot(t, "impactor force", {t.names[c].substr(0, t.names[c].find(" ["))}, "N", 1.0);
  out << "<p>Plots are the channels.csv rows (unfiltered); criteria use CFC 600 on every step.</p>"
         "</body></html>\n";
}

}  // namespace legsim
