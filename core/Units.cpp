#include "core/Units.h"

#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

#include "core/Math.h"

namespace legsim {
namespace {

// gn: the standard acceleration of gravity (3rd CGPM 1901), for crash pulses given in "g" (g is
// the gram).
const std::map<std::string, Unit, std::less<>>& unitTable() {
  static const std::map<std::string, Unit, std::less<>> table = {
      {"m", {1.0, dim::length}},     {"mm", {1e-3, dim::length}},
      {"cm", {1e-2, dim::length}},   {"km", {1e3, dim::length}},
      {"kg", {1.0, dim::mass}},      {"g", {1e-3, dim::mass}},
      {"s", {1.0, dim::time}},       {"ms", {1e-3, dim::time}},
      {"us", {1e-6, dim::time}},     {"h", {3600.0, dim::time}},
      {"N", {1.0, dim::force}},      {"kN", {1e3, dim::force}},
      {"J", {1.0, dim::energy}},     {"Pa", {1.0, dim::pressure}},
      {"kPa", {1e3, dim::pressure}}, {"MPa", {1e6, dim::pressure}},
      {"GPa", {1e9, dim::pressure}}, {"rad", {1.0, dim::angle}},
      {"deg", {kDeg, dim::angle}},   {"strain", {1.0, dim::none}},
      {"1", {1.0, dim::none}},       {"gn", {9.80665, dim::acceleration}},
  };
  return table;
}

Dimension combine(const Dimension& a, const Dimension& b, int power) {
  Dimension d = a;
  for (int i = 0; i < 4; ++i) d.exp[i] += power * b.exp[i];
  return d;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string Dimension::describe() const {
  static const std::map<std::array<int, 4>, std::string> names = {
      {dim::none.exp, "a dimensionless number"},
      {dim::length.exp, "a length (m, mm)"},
      {dim::mass.exp, "a mass (kg, g)"},
      {dim::time.exp, "a time (s, ms)"},
      {dim::angle.exp, "an angle (deg, rad)"},
      {dim::velocity.exp, "a speed (m/s, km/h)"},
      {dim::acceleration.exp, "an acceleration (m/s^2)"},
      {dim::angularVelocity.exp, "an angular velocity (deg/s, rad/s)"},
      {dim::force.exp, "a force (N, kN)"},
      {dim::moment.exp, "a moment (N*m)"},
      {dim::stiffness.exp, "a stiffness (N/m, N/mm)"},
      {dim::damping.exp, "a damping coefficient (N*s/m)"},
      {dim::rotStiffness.exp, "a rotational stiffness (N*m/deg, N*m/rad)"},
      {dim::rotDamping.exp, "a rotational damping (N*m*s/deg)"},
      {dim::pressure.exp, "a pressure (Pa, MPa)"},
      {dim::energy.exp, "an energy (J)"},
      {dim::inertia.exp, "a moment of inertia (kg*m^2)"},
  };
  auto it = names.find(exp);
  if (it != names.end()) return it->second;
  return "a quantity of dimension L^" + std::to_string(exp[0]) + " M^" + std::to_string(exp[1]) +
         " T^" + std::to_string(exp[2]) + " angle^" + std::to_string(exp[3]);
}

Unit parseUnit(std::string_view text) {
  text = trim(text);
  if (text.empty()) throw std::invalid_argument("no unit given");
  Unit result;
  int sign = +1;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t next = text.find_first_of("*/", pos);
    std::string_view token =
        trim(text.substr(pos, next == std::string_view::npos ? text.npos : next - pos));
    int power = 1;
    if (auto caret = token.find('^'); caret != std::string_view::npos) {
      std::string_view p = token.substr(caret + 1);
      auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), power);
      if (ec != std::errc() || ptr != p.data() + p.size())
        throw std::invalid_argument("bad power in unit '" + std::string(text) + "'");
      token = token.substr(0, caret);
    }
    auto it = unitTable().find(token);
    if (it == unitTable().end())
      throw std::invalid_argument("unknown unit '" + std::string(token) + "' in '" +
                                  std::string(text) + "' (known: " + knownUnitSymbols() + ")");
    result.toSI *= std::pow(it->second.toSI, sign * power);
    result.dimension = combine(result.dimension, it->second.dimension, sign * power);
    if (next == std::string_view::npos) break;
    sign = text[next] == '/' ? -1 : +1;
    pos = next + 1;
  }
  return result;
}

double finiteQuantity(double si, const Dimension& expected) {
  if (!std::isfinite(si))
    throw std::invalid_argument("not a finite number: expected " + expected.describe() +
                                " written as \"<number> <unit>\" with a finite number");
  return si;
}

double parseQuantity(std::string_view text, const Dimension& expected) {
  std::string_view s = trim(text);
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc())
    throw std::invalid_argument("expected " + expected.describe() +
                                " written as \"<number> <unit>\"");
  finiteQuantity(value, expected);  // from_chars reads "nan" and "inf"
  std::string_view unitText = trim(std::string_view(ptr, s.data() + s.size() - ptr));
  if (unitText.empty()) {
    if (expected == dim::none) return value;
    throw std::invalid_argument("missing unit: expected " + expected.describe());
  }
  Unit u = parseUnit(unitText);
  if (!(u.dimension == expected))
    throw std::invalid_argument("wrong unit '" + std::string(unitText) + "': expected " +
                                expected.describe());
  return finiteQuantity(value * u.toSI, expected);  // "1e308 km" overflows
}

std::string knownUnitSymbols() {
  std::string out;
  for (const auto& [name, unit] : unitTable()) {
    if (!out.empty()) out += ' ';
    out += name;
  }
  return out;
}

}  // namespace legsim
