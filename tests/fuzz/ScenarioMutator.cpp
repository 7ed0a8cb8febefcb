#include "ScenarioMutator.h"

#include <cctype>
#include <utility>
#include <vector>

namespace legsim::fuzz {

uint64_t SeededRandom::next() {
  uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {

using Span = std::pair<size_t, size_t>;  // begin, length

bool numberStart(const std::string& t, size_t i) {
  if (!std::isdigit(static_cast<unsigned char>(t[i]))) return false;
  return i == 0 || !(std::isalnum(static_cast<unsigned char>(t[i - 1])) || t[i - 1] == '_' ||
                     t[i - 1] == '.');
}

// Numbers as written in the scenario: bare TOML values and the numbers inside quantity strings
// ("25 km/h", "0 -1 0"), with sign, decimals and exponent. Digits inside names are skipped.
std::vector<Span> numbers(const std::string& t) {
  std::vector<Span> out;
  for (size_t i = 0; i < t.size(); ++i) {
    if (!numberStart(t, i)) continue;
    size_t b = (i > 0 && t[i - 1] == '-') ? i - 1 : i, e = i;
    while (e < t.size() && (std::isdigit(static_cast<unsigned char>(t[e])) || t[e] == '.')) ++e;
    if (e < t.size() && (t[e] == 'e' || t[e] == 'E')) {
      size_t x = e + 1;
      if (x < t.size() && (t[x] == '-' || t[x] == '+')) ++x;
      if (x < t.size() && std::isdigit(static_cast<unsigned char>(t[x]))) {
        e = x;
        while (e < t.size() && std::isdigit(static_cast<unsigned char>(t[e]))) ++e;
      }
    }
    out.push_back({b, e - b});
    i = e;
  }
  return out;
}

// Values a range check written as `x <= 0` lets through (NaN), that overflow in SI (1e308 km),
// that break a count (huge integers) or sit on a boundary (0, -1).
void extremeNumber(std::string& t, SeededRandom& r) {
  static const char* const kValues[] = {"nan",    "inf",     "-inf",       "1e308",
                                        "-1e308", "1e-308",  "-1",         "0",
                                        "-0",     "1000000", "2147483648", "9223372036854775807",
                                        "1e9"};
  const auto spans = numbers(t);
  if (spans.empty()) return;
  const auto [b, n] = spans[r.below(spans.size())];
  t.replace(b, n, kValues[r.below(std::size(kValues))]);
}

// A unit slip: a number scaled by a factor of a thousand either way.
void scaleNumber(std::string& t, SeededRandom& r) {
  const auto spans = numbers(t);
  if (spans.empty()) return;
  const auto [b, n] = spans[r.below(spans.size())];
  t.insert(b + n, r.below(2) ? "e3" : "e-3");
}

std::vector<Span> lines(const std::string& t) {
  std::vector<Span> out;
  for (size_t b = 0; b < t.size();) {
    size_t e = t.find('\n', b);
    e = e == std::string::npos ? t.size() : e + 1;
    out.push_back({b, e - b});
    b = e;
  }
  return out;
}

void deleteLine(std::string& t, SeededRandom& r) {
  const auto ls = lines(t);
  if (ls.empty()) return;
  const auto [b, n] = ls[r.below(ls.size())];
  t.erase(b, n);
}

// A [table] or [[array]] block, header to the next header, inserted again after itself: a second
// impactor, muscle set or substructure on the same bone, or a TOML redefinition error.
void duplicateTable(std::string& t, SeededRandom& r) {
  std::vector<size_t> headers;
  for (const auto& [b, n] : lines(t))
    if (t[b] == '[') headers.push_back(b);
  if (headers.empty()) return;
  const size_t k = r.below(headers.size());
  const size_t b = headers[k], e = k + 1 < headers.size() ? headers[k + 1] : t.size();
  t.insert(e, t.substr(b, e - b));
}

// A unit replaced by another, of the same dimension or not: "ms" for "s", "mm" for "m", "deg" for
// "km/h". Units stand after a number and a space inside a quantity string.
void swapUnit(std::string& t, SeededRandom& r) {
  static const char* const kUnits[] = {"s",   "ms",  "m",   "mm", "km",    "km/h", "m/s",
                                       "deg", "rad", "kg",  "g",  "N",     "kN",   "N*m",
                                       "N/m", "Pa",  "MPa", "J",  "N*s/m", "1/s",  "m/s^2"};
  std::vector<Span> found;
  for (const auto& [b, n] : numbers(t)) {
    size_t u = b + n;
    if (u + 1 >= t.size() || t[u] != ' ') continue;
    size_t e = ++u;
    while (e < t.size() && t[e] != '"' && t[e] != '\n') ++e;
    if (e < t.size() && t[e] == '"' && e > u) found.push_back({u, e - u});
  }
  if (found.empty()) return;
  const auto [b, n] = found[r.below(found.size())];
  t.replace(b, n, kUnits[r.below(std::size(kUnits))]);
}

void truncate(std::string& t, SeededRandom& r) { t.resize(r.below(t.size() + 1)); }

void flipByte(std::string& t, SeededRandom& r) {
  if (t.empty()) return;
  t[r.below(t.size())] ^= static_cast<char>(1u << r.below(8));
}

}  // namespace

std::string mutateScenario(std::string text, SeededRandom& random) {
  // Weights: the number edits are what reaches the model build and the run; the structural ones
  // mostly exercise the reader.
  using Mutation = void (*)(std::string&, SeededRandom&);
  static const Mutation kMutations[] = {extremeNumber,  extremeNumber, extremeNumber, scaleNumber,
                                        scaleNumber,    swapUnit,      swapUnit,      deleteLine,
                                        duplicateTable, truncate,      flipByte};
  const size_t count = 1 + random.below(3);
  for (size_t i = 0; i < count; ++i) kMutations[random.below(std::size(kMutations))](text, random);
  return text;
}

}  // namespace legsim::fuzz
