#pragma once
// TOML values as text, the way a user writes them on `--set` or in a sweep file: strings in double
// quotes, floats in their shortest exact form. For cases.csv, results.csv and the values a run
// used (summary.json `scenario.values_used`).
#include <toml++/toml.h>

#include <string>

namespace legsim {

std::string quoted(const std::string& s);  // a TOML basic string: "40 km/h"
// The shortest text that reads back as the same double, kept a TOML float ("1.0", not "1").
std::string formatFloat(double v);
// Any TOML value as text: a string quoted, a float by formatFloat, an array or a table inline.
std::string tomlText(const toml::node& n);

}  // namespace legsim
