// The SAE J211 / ISO 6487 channel frequency class filter: unit gain at rest, a flat pass band up to
// the class (J211's channel amplitude corridor allows +0.5/-1 dB there), about -3 dB near 1.65 CFC
// (the class is about 60 % of the bidirectional filter's -3 dB point), strong attenuation above,
// and no phase shift.
#include <gtest/gtest.h>

#include <cmath>

#include "core/Math.h"
#include "injury/CfcFilter.h"

using namespace legsim;

namespace {
// Gain in dB of the filter for a sine of frequency f, measured in the middle of a long record.
double gainDb(double f, double cfc, double rate = 20000.0) {
  const int n = 20000;
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = std::sin(2 * kPi * f * i / rate);
  auto y = cfcFilter(x, rate, cfc);
  double inPeak = 0.0, outPeak = 0.0;
  for (int i = n / 4; i < 3 * n / 4; ++i) {
    inPeak = std::max(inPeak, std::abs(x[i]));
    outPeak = std::max(outPeak, std::abs(y[i]));
  }
  return 20.0 * std::log10(outPeak / inPeak);
}
}  // namespace

TEST(CfcFilter, PassesASteadySignalUnchanged) {
  std::vector<double> x(500, 3.5);
  for (double v : cfcFilter(x, 10000.0, 600.0)) EXPECT_NEAR(v, 3.5, 1e-12);
  std::vector<double> ramp(500);
  for (int i = 0; i < 500; ++i) ramp[i] = 0.01 * i;
  auto y = cfcFilter(ramp, 10000.0, 600.0);
  for (int i = 0; i < 500; ++i) EXPECT_NEAR(y[i], ramp[i], 1e-9);  // the padding keeps slopes
}

TEST(CfcFilter, FlatToTheClassAndMinusThreeDecibelsNearOnePointSixFive) {
  for (double cfc : {60.0, 180.0, 600.0, 1000.0}) {
    EXPECT_NEAR(gainDb(0.1 * cfc, cfc), 0.0, 0.05) << cfc;
    double atClass = gainDb(cfc, cfc);
    EXPECT_LE(atClass, 0.5) << cfc;
    EXPECT_GE(atClass, -1.0) << cfc;
    EXPECT_NEAR(gainDb(1.65 * cfc, cfc), -3.0, 0.4) << cfc;
  }
}

TEST(CfcFilter, MatchesTheDigitalButterworthResponse) {
  // Each pass is the bilinear transform of a 2-pole Butterworth: |H|^2 = 1 / (1 + (tan(pi f T) /
  // w_a)^4), w_a = tan(pi 2.0775 CFC T); two passes square it.
  const double rate = 20000.0, T = 1.0 / rate;
  for (double cfc : {60.0, 180.0, 600.0, 1000.0})
    for (double ratio : {0.5, 1.0, 2.0, 3.0, 5.0}) {
      double f = ratio * cfc, wa = std::tan(kPi * 2.0775 * cfc * T);
      double expected =
          2.0 * 10.0 * std::log10(1.0 / (1.0 + std::pow(std::tan(kPi * f * T) / wa, 4)));
      EXPECT_NEAR(gainDb(f, cfc, rate), expected, 0.05) << cfc << " Hz class at " << f << " Hz";
    }
}

TEST(CfcFilter, HasNoPhaseShift) {
  // A symmetric half-sine pulse keeps its peak at the same sample.
  const double rate = 10000.0;
  std::vector<double> x(1000, 0.0);
  for (int i = 400; i <= 600; ++i) x[i] = std::sin(kPi * (i - 400) / 200.0);
  auto y = cfcFilter(x, rate, 180.0);
  auto peak = std::max_element(y.begin(), y.end()) - y.begin();
  EXPECT_EQ(peak, 500);
}

TEST(CfcFilter, RefusesTooLowASampleRate) {
  EXPECT_THROW(cfcFilter(std::vector<double>(100, 0.0), 5000.0, 600.0), std::invalid_argument);
}
