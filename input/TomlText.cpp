#include "input/TomlText.h"

#include <charconv>
#include <sstream>

namespace legsim {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string formatFloat(double v) {
  char text[40];
  auto end = std::to_chars(text, text + sizeof text, v).ptr;
  std::string s(text, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stays a TOML float
  return s;
}

std::string tomlText(const toml::node& n) {
  if (auto s = n.as_string()) return quoted(s->get());
  if (auto f = n.as_floating_point()) return formatFloat(f->get());
  // Integers, booleans, dates as toml++ writes them; arrays and tables inline.
  std::ostringstream os;
  n.visit([&os](const auto& v) { os << v; });
  return os.str();
}

}  // namespace legsim
