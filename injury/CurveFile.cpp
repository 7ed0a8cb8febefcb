#include "injury/CurveFile.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/Error.h"
#include "input/CsvTable.h"
#include "input/InputFile.h"

namespace legsim {

namespace {

CsvTable readTable(const std::string& path) {
  const auto text = readInputFile(path, "curve file", kMaxChannelsFileBytes);
  if (!text) throw InputError(path + ": cannot read: no such file");
  return CsvTable(*text, path);
}

struct Column {
  std::string header, unit;
};

// The header "name [unit]" of `name`; absent: header is empty.
Column findColumn(const CsvTable& csv, const std::string& name) {
  for (const auto& h : csv.columns())
    if (h.rfind(name + " [", 0) == 0 && h.back() == ']')
      return {h, h.substr(name.size() + 2, h.size() - name.size() - 3)};
  return {};
}

Unit unitOf(const std::string& path, const Column& c) {
  try {
    return parseUnit(c.unit);
  } catch (const std::invalid_argument& e) {
    throw InputError(path + ": column '" + c.header + "': " + e.what());
  }
}

Curve column(const CsvTable& csv, const std::string& path, const std::string& name,
             Dimension* dimension, std::string* unitText = nullptr) {
  Column time = findColumn(csv, "time"), value = findColumn(csv, name);
  if (time.header.empty())
    throw InputError(path + ": no column 'time [<unit>]' (expected a header like 'time [ms]')");
  if (value.header.empty()) throw InputError(path + ": no column '" + name + " [<unit>]'");
  Unit tu = unitOf(path, time), vu = unitOf(path, value);
  if (!(tu.dimension == dim::time))
    throw InputError(path + ": column '" + time.header + "': expected a time unit (s, ms, us)");
  if (dimension) *dimension = vu.dimension;
  if (unitText) *unitText = value.unit;
  Curve c;
  c.name = path + ": column '" + value.header + "'";
  for (size_t r = 0; r < csv.rows(); ++r) {
    c.t.push_back(csv.number(r, time.header) * tu.toSI);
    c.y.push_back(csv.number(r, value.header) * vu.toSI);
  }
  try {
    checkCurve(c);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  return c;
}

}  // namespace

ReferenceFile parseReference(const CsvTable& csv, const std::string& path);

Curve readCurve(const std::string& path, const std::string& name, Dimension* dimension) {
  return column(readTable(path), path, name, dimension);
}

Curve parseCurve(const std::string& text, const std::string& path, const std::string& name,
                 Dimension* dimension) {
  return column(CsvTable(text, path), path, name, dimension);
}

ReferenceFile readReference(const std::string& path) {
  return parseReference(readTable(path), path);
}

ReferenceFile parseReference(const std::string& text, const std::string& path) {
  return parseReference(CsvTable(text, path), path);
}

ReferenceFile parseReference(const CsvTable& csv, const std::string& path) {
  ReferenceFile f;
  bool value = !findColumn(csv, "value").header.empty();
  bool band = !findColumn(csv, "lower").header.empty() || !findColumn(csv, "upper").header.empty();
  if (value == band)
    throw InputError(path + ": expected either a 'value [<unit>]' column or 'lower [<unit>]' and " +
                     "'upper [<unit>]' columns beside 'time [<unit>]'");
  if (value) {
    f.value = column(csv, path, "value", &f.dimension, &f.unit);
    return f;
  }
  f.corridor = true;
  Dimension upper;
  f.lower = column(csv, path, "lower", &f.dimension, &f.unit);
  f.upper = column(csv, path, "upper", &upper);
  if (!(upper == f.dimension))
    throw InputError(path + ": columns 'lower' and 'upper' have different dimensions");
  for (size_t i = 0; i < f.lower.y.size(); ++i)
    if (f.lower.y[i] > f.upper.y[i])
      throw InputError(path + ": row " + std::to_string(i + 1) + ": lower is above upper");
  return f;
}

Iso18571Rating rateChannel(const std::string& channelsPath, const std::string& channel,
                           const std::string& referencePath, double from, double to) {
  Dimension d;
  Curve c = readCurve(channelsPath, channel, &d);
  ReferenceFile ref = readReference(referencePath);
  if (ref.corridor)
    throw InputError(referencePath + ": a corridor (lower, upper) cannot be rated; ISO/TS 18571 " +
                     "needs a single reference curve (a 'value' column)");
  if (!(ref.dimension == d))
    throw InputError(referencePath + ": the reference is " + ref.dimension.describe() + ", " +
                     c.name + " is " + d.describe());
  try {
    return rateIso18571(ref.value, c, from, to);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

nlohmann::json ratingJson(const Iso18571Rating& r) {
  return {{"corridor", r.corridor},
          {"phase", r.phase},
          {"magnitude", r.magnitude},
          {"slope", r.slope},
          {"rating", r.overall},
          {"grade", r.grade},
          {"phase_shift_s", r.shift},
          {"magnitude_error", r.magnitudeError},
          {"slope_error", r.slopeError},
          {"from_s", r.from},
          {"to_s", r.to},
          {"samples", r.samples}};
}

}  // namespace legsim
