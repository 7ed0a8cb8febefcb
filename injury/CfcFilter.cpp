#include "injury/CfcFilter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/Math.h"

namespace legsim {

namespace {
void pass(std::vector<double>& y, double a0, double a1, double a2, double b1, double b2) {
  std::vector<double> x = y;
  for (size_t i = 2; i < y.size(); ++i)
    y[i] = a0 * x[i] + a1 * x[i - 1] + a2 * x[i - 2] + b1 * y[i - 1] + b2 * y[i - 2];
}
}  // namespace

std::vector<double> cfcFilter(const std::vector<double>& x, double sampleRate, double cfc) {
  if (sampleRate < 10.0 * cfc)
    throw std::invalid_argument("CFC " + std::to_string(cfc) + " needs at least " +
                                std::to_string(10.0 * cfc) + " samples per second, got " +
                                std::to_string(sampleRate));
  if (x.size() < 3) return x;
  const double T = 1.0 / sampleRate;
  const double wd = 2.0 * kPi * cfc * 2.0775, wa = std::tan(wd * T / 2.0);
  const double den = 1.0 + std::sqrt(2.0) * wa + wa * wa;
  const double a0 = wa * wa / den, a1 = 2.0 * a0, a2 = a0;
  const double b1 = -2.0 * (wa * wa - 1.0) / den, b2 = (-1.0 + std::sqrt(2.0) * wa - wa * wa) / den;
  // Point reflection at both ends.
  size_t pad = std::max<size_t>(10, static_cast<size_t>(std::ceil(0.010 * sampleRate)));
  pad = std::min(pad, x.size() - 1);
  std::vector<double> y;
  y.reserve(x.size() + 2 * pad);
  for (size_t i = pad; i >= 1; --i) y.push_back(2.0 * x.front() - x[i]);
  y.insert(y.end(), x.begin(), x.end());
  for (size_t i = 1; i <= pad; ++i) y.push_back(2.0 * x.back() - x[x.size() - 1 - i]);
  pass(y, a0, a1, a2, b1, b2);
  std::reverse(y.begin(), y.end());
  pass(y, a0, a1, a2, b1, b2);
  std::reverse(y.begin(), y.end());
  return std::vector<double>(y.begin() + static_cast<long>(pad), y.end() - static_cast<long>(pad));
}

}  // namespace legsim
