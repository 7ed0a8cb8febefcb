// The SimmSpline-compatible cubic (core/Spline.h) against values of the same algorithm evaluated
// independently (tools/make_muscle_sets.py SimmSpline, ported from OpenSim's SimmSpline.cpp) on
// Rajagopal 2016's walker-knee rotation3 knots.
#include <gtest/gtest.h>

#include "core/Spline.h"

using namespace legsim;

TEST(Spline, MatchesOpenSimSimmSplineOnTheWalkerKneeKnots) {
  Spline s({0, 0.1745, 0.3491, 0.5236, 0.6981, 0.8727, 1.0472, 1.2217, 1.3963, 1.5708, 1.7453,
            1.9199, 2.0944},
           {0, 0.05946, 0.1094, 0.15062, 0.18392, 0.21011, 0.22998, 0.24435, 0.25401, 0.25977,
            0.26243, 0.26279, 0.26165});
  EXPECT_NEAR(s(0.0), 0.0, 1e-15);
  EXPECT_NEAR(s(0.05), 0.018063569178743997, 1e-14);
  EXPECT_NEAR(s(0.3), 0.09627104509485108, 1e-14);
  EXPECT_NEAR(s(1.0), 0.2251810888888262, 1e-14);
  EXPECT_NEAR(s(2.0), 0.26240457843466203, 1e-14);
  EXPECT_NEAR(s(2.5), 0.2578774152046107, 1e-14);      // linear beyond the last knot
  EXPECT_NEAR(s(-0.1), -0.036974939655989324, 1e-14);  // and before the first
  EXPECT_NEAR(s(0.6981), 0.18392, 1e-12);              // through the knots
}

TEST(Spline, TwoKnotsAreALine) {
  Spline s({0.0, 2.0}, {1.0, 5.0});
  EXPECT_DOUBLE_EQ(s(1.0), 3.0);
  EXPECT_DOUBLE_EQ(s(3.0), 7.0);
}
