#include "injury/IsoMme.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/Error.h"
#include "input/CsvTable.h"
#include "input/InputFile.h"

namespace legsim {

namespace {

struct Quantity {
  const char* dimension;  // ISO-MME physical dimension
  char direction;         // X, Y, Z, R (resultant) or 0
};

// Load-cell and section quantities in the bone's axes (docs/notation.md): z along the long axis
// (+ tension, so compression is negative Fz as in SAE J211), x anterior, y medial-lateral.
const std::map<std::string, Quantity> kLoadCell = {{"axial_force", {"FO", 'Z'}},
                                                   {"shear_ap", {"FO", 'X'}},
                                                   {"shear_ml", {"FO", 'Y'}},
                                                   {"bending_moment", {"MO", 'R'}},
                                                   {"torsion", {"MO", 'Z'}}};
const std::map<std::string, Quantity> kKnee = {{"shear_displacement", {"DS", 'Y'}},
                                               {"shear_ap", {"DS", 'X'}},
                                               {"bending_angle", {"AN", 'X'}},
                                               {"flexion", {"AN", 'Y'}},
                                               {"rotation", {"AN", 'Z'}}};
const std::map<std::string, std::string> kLigaments = {
    {"ACL", "AC"}, {"PCL", "PC"}, {"MCL", "MC"}, {"LCL", "LC"}};
const std::map<std::string, Quantity> kLigament = {
    {"force", {"FO", '0'}}, {"max_strain", {"ST", '0'}}, {"max_elongation", {"DS", '0'}}};

std::string code(char object, const std::string& main, const std::string& fine1,
                 const std::string& fine2, const std::string& fine3, const Quantity& q) {
  return std::string(1, object) + "0" + main + fine1 + fine2 + fine3 + q.dimension + q.direction +
         "0";
}

// "a.b.c" -> {"a", "b", "c"}
std::vector<std::string> parts(const std::string& name) {
  std::vector<std::string> out;
  std::stringstream ss(name);
  for (std::string p; std::getline(ss, p, '.');) out.push_back(p);
  return out;
}

std::string legCode(const std::string& side, const std::vector<std::string>& p) {
  // p: what follows the side, e.g. {"femur", "upper", "axial_force"}.
  if (p.size() == 3 && (p[0] == "femur" || p[0] == "tibia")) {
    auto q = kLoadCell.find(p[2]);
    if (q == kLoadCell.end() ||
        (p[1] != "upper" && p[1] != "lower" && (p[0] != "femur" || p[1].rfind("section_", 0) != 0)))
      return "";
    std::string fine2 = p[1] == "upper" ? "UP" : p[1] == "lower" ? "LO" : p[1].substr(8);
    if (fine2.size() != 2) return "";
    return code('D', p[0] == "femur" ? "FEMR" : "TIBI", side, fine2, "VH", q->second);
  }
  if (p.size() == 2 && p[0] == "knee") {
    auto q = kKnee.find(p[1]);
    return q == kKnee.end() ? "" : code('D', "KNEE", side, "00", "VH", q->second);
  }
  if (p.size() == 2) {
    auto l = kLigaments.find(p[0]);
    auto q = kLigament.find(p[1]);
    if (l != kLigaments.end() && q != kLigament.end())
      return code('D', "KNEE", l->second, side, "VH", q->second);
  }
  return "";
}

}  // namespace

std::string isoMmeCode(const std::string& channel) {
  auto p = parts(channel);
  if (p.size() >= 3 && (p[0] == "right" || p[0] == "left"))
    return legCode(p[0] == "right" ? "RI" : "LE", {p.begin() + 1, p.end()});
  if (channel == "impactor.force") return code('H', "IMPA", "00", "00", "00", {"FO", 'R'});
  if (channel == "impactor.deflection") return code('H', "IMPA", "00", "00", "00", {"DS", '0'});
  return "";
}

namespace {

// "Name<pad to 28>:value", the line format of ISO-MME files.
void line(std::ostream& out, const std::string& name, const std::string& value) {
  std::string key = name;
  key.resize(std::max<size_t>(28, name.size()), ' ');
  out << key << ':' << value << "\n";
}

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.9g", v);
  return s;
}

std::string mmeUnit(const std::string& unit) { return unit == "N*m" ? "Nm" : unit; }

}  // namespace

int writeIsoMme(const std::string& path, const std::string& dir, const std::string& test) {
  checkFileNameComponent(test, "--test");  // the files' stem: <dir>/<test>.mme
  const auto text = readInputFile(path, "channels file", kMaxChannelsFileBytes);
  if (!text) throw InputError(path + ": cannot read: no such file");
  CsvTable csv(*text, path);
  if (csv.rows() < 2 || !csv.hasColumn("time [s]"))
    throw InputError(path + ": expected a channels.csv with a 'time [s]' column and two rows");
  // ISO-MME channels are evenly sampled: keep the rows at the output interval (a last row at the
  // end time that falls between two intervals is left out).
  const double dt = csv.number(1, "time [s]") - csv.number(0, "time [s]");
  size_t rows = 1;
  while (rows < csv.rows() && std::abs(csv.number(rows, "time [s]") - csv.number(0, "time [s]") -
                                       static_cast<double>(rows) * dt) < 1e-6 * dt)
    ++rows;
  if (rows + 1 < csv.rows())
    throw InputError(path + ": the time column is not evenly spaced (row " +
                     std::to_string(rows + 1) + ")");
  std::filesystem::create_directories(std::filesystem::path(dir) / "Channel");
  auto open = [&](const std::string& file) {
    std::ofstream f(std::filesystem::path(dir) / file);
    if (!f) throw std::runtime_error(dir + "/" + file + ": cannot write");
    return f;
  };
  std::ofstream mme = open(test + ".mme");
  line(mme, "Data format edition number", "1.6");
  line(mme, "Laboratory name", "legsim (simulation)");
  line(mme, "Laboratory test ref. number", test);
  line(mme, "Title", "legsim run exported from " + path);
  line(mme, "Type of the test", "simulation");
  line(mme, "Comments", "subset of ISO/TS 13499 written by legsim export-mme (docs/iso-mme.md)");
  std::vector<std::pair<std::string, std::string>> written;  // code, legsim name
  for (const auto& header : csv.columns()) {
    size_t bracket = header.find(" [");
    if (bracket == std::string::npos) continue;
    std::string name = header.substr(0, bracket), unit = header.substr(bracket + 2);
    unit.pop_back();
    std::string c = isoMmeCode(name);
    if (c.empty()) continue;
    if (written.size() == 999)  // the three-digit file extension of ISO-MME channel files
      throw std::runtime_error(dir + ": more than 999 channels for one ISO-MME test");
    char ext[16];
    std::snprintf(ext, sizeof ext, ".%03d", static_cast<int>(written.size()) + 1);
    std::ofstream ch = open("Channel/" + test + ext);
    line(ch, "Name of the channel", name);
    line(ch, "Channel code", c);
    line(ch, "Unit", mmeUnit(unit));
    line(ch, "Reference channel", "implicit");
    line(ch, "Time of first sample", number(csv.number(0, "time [s]")));
    line(ch, "Sampling interval", number(dt));
    line(ch, "Number of samples", std::to_string(rows));
    line(ch, "Channel frequency class", "NOVALUE");
    for (size_t r = 0; r < rows; ++r) ch << number(csv.number(r, header)) << "\n";
    written.emplace_back(c, name);
  }
  std::ofstream chn = open("Channel/" + test + ".chn");
  line(chn, "Instrumentation standard", "ISO/TS 13499 (subset)");
  line(chn, "Number of channels", std::to_string(written.size()));
  for (size_t i = 0; i < written.size(); ++i) {
    char key[32];
    std::snprintf(key, sizeof key, "Name of channel %03d", static_cast<int>(i) + 1);
    line(chn, key, written[i].first + " / " + written[i].second);
  }
  line(mme, "Number of channels", std::to_string(written.size()));
  return static_cast<int>(written.size());
}

}  // namespace legsim
