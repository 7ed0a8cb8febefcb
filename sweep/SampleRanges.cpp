#include "sweep/SampleRanges.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/Units.h"
#include "sweep/LatinHypercube.h"

namespace legsim {
namespace {

constexpr long kMaxSample = 10'000'000;  // a guard against a mistyped count

// A range end: numbers, then at most one unit ("20 km/h", "0 -45 0 mm"), or a bare number.
struct RangeEnd {
  std::vector<double> numbers;
  std::string unit;
};

RangeEnd rangeEnd(const SweepReader& r, const toml::node& n, const std::string& key) {
  RangeEnd e;
  if (auto v = n.value<double>(); v && !n.is_string() && std::isfinite(*v)) {
    e.numbers.push_back(*v);
    return e;
  }
  const std::string expected =
      "a number, or numbers followed by one unit as a string, e.g. \"20 km/h\" or \"0 -45 0 mm\"";
  if (!n.is_string()) r.fail(&n, key, "expected " + expected + ", got " + describe(n));
  std::istringstream in(n.as_string()->get());
  for (std::string token; in >> token;) {
    size_t used = 0;
    try {
      double v = std::stod(token, &used);
      if (used == token.size() && e.unit.empty() && std::isfinite(v)) {
        e.numbers.push_back(v);
        continue;
      }
    } catch (const std::exception&) {
    }
    if (!e.unit.empty() || e.numbers.empty())
      r.fail(&n, key, "expected " + expected + ", got " + describe(n));
    e.unit = token;
  }
  if (e.numbers.empty()) r.fail(&n, key, "expected " + expected + ", got " + describe(n));
  if (!e.unit.empty()) try {
      parseUnit(e.unit);
    } catch (const std::invalid_argument& ex) {
      r.fail(&n, key, std::string(ex.what()) + ", got " + describe(n));
    }
  return e;
}

// The value at x in [0, 1) of the range [lo, hi], component by component, as override text.
std::string interpolate(const RangeEnd& lo, const RangeEnd& hi, double x, bool string) {
  std::string text;
  for (size_t i = 0; i < lo.numbers.size(); ++i) {
    char v[32];
    std::snprintf(v, sizeof v, "%.10g", lo.numbers[i] + (hi.numbers[i] - lo.numbers[i]) * x);
    if (i) text += ' ';
    text += v;
  }
  if (!string) return text.find_first_of(".eEn") == std::string::npos ? text + ".0" : text;
  return quoted(text + (lo.unit.empty() ? "" : " " + lo.unit));
}

}  // namespace

void readSample(const SweepReader& r, const toml::table& t, SweepSpec& s) {
  r.onlyKeys(t, "latin_hypercube", {"count", "seed", "ranges"});
  const toml::node* count = t.get("count");
  const toml::node* seed = t.get("seed");
  const toml::node* ranges = t.get("ranges");
  if (!count || !count->is_integer() || count->as_integer()->get() < 1 ||
      count->as_integer()->get() > kMaxSample)
    r.fail(count ? count : &t, "latin_hypercube.count",
           "expected the number of cases, an integer from 1, got " +
               (count ? describe(*count) : std::string("nothing")));
  if (!seed || !seed->is_integer() || seed->as_integer()->get() < 0)
    r.fail(seed ? seed : &t, "latin_hypercube.seed",
           "expected a non-negative integer seed, got " +
               (seed ? describe(*seed) : std::string("nothing")));
  if (!ranges || !ranges->is_table() || ranges->as_table()->empty())
    r.fail(ranges ? ranges : &t, "latin_hypercube.ranges",
           "expected a table of key = [low, high], e.g. \"impactors[0].speed\" = [\"20 km/h\", "
           "\"40 km/h\"]");
  std::vector<std::pair<RangeEnd, RangeEnd>> ends;
  std::vector<bool> strings;
  for (const auto& [key, node] : inFileOrder(*ranges->as_table())) {
    const toml::node& v = *node;
    std::string path = "latin_hypercube.ranges.\"" + key + "\"";
    checkKey(r, v, key);
    const auto& arr = nonEmptyArray(r, v, path, "[low, high], e.g. [\"20 km/h\", \"40 km/h\"]");
    if (arr.size() != 2)
      r.fail(&v, path, "expected [low, high], two values, got " + std::to_string(arr.size()));
    RangeEnd lo = rangeEnd(r, arr[0], path), hi = rangeEnd(r, arr[1], path);
    if (lo.numbers.size() != hi.numbers.size() || lo.unit != hi.unit ||
        arr[0].is_string() != arr[1].is_string())
      r.fail(&v, path,
             "expected both ends in the same form and unit, got " + describe(arr[0]) + " and " +
                 describe(arr[1]));
    s.keys.push_back(key);
    ends.emplace_back(lo, hi);
    strings.push_back(arr[0].is_string());
  }
  int n = static_cast<int>(count->as_integer()->get());
  auto points = latinHypercube(n, static_cast<int>(ends.size()),
                               static_cast<std::uint64_t>(seed->as_integer()->get()));
  for (int c = 0; c < n; ++c) {
    SweepCase sc;
    sc.index = c;
    for (size_t d = 0; d < ends.size(); ++d)
      sc.values.push_back(interpolate(ends[d].first, ends[d].second, points[c][d], strings[d]));
    s.cases.push_back(sc);
  }
}

}  // namespace legsim
