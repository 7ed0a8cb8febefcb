#include <gtest/gtest.h>

#include <stdexcept>

#include "core/Units.h"

using namespace legsim;

TEST(Units, ConvertsToSI) {
  EXPECT_DOUBLE_EQ(parseQuantity("20 km/h", dim::velocity), 20.0 / 3.6);
  EXPECT_DOUBLE_EQ(parseQuantity("0.1 ms", dim::time), 1e-4);
  EXPECT_DOUBLE_EQ(parseQuantity("400 N", dim::force), 400.0);
  EXPECT_DOUBLE_EQ(parseQuantity("200 kN/m", dim::stiffness), 2e5);
  EXPECT_NEAR(parseQuantity("90 deg", dim::angle), 1.5707963267948966, 1e-15);
  EXPECT_DOUBLE_EQ(parseQuantity("-9.81 m/s^2", dim::acceleration), -9.81);
  EXPECT_NEAR(parseQuantity("20 N*m/deg", dim::rotStiffness), 20 * 180 / 3.14159265358979, 1e-9);
}

TEST(Units, RejectsWrongOrMissingUnits) {
  EXPECT_THROW(parseQuantity("6.25 m", dim::mass), std::invalid_argument);
  EXPECT_THROW(parseQuantity("6.25", dim::mass), std::invalid_argument);
  EXPECT_THROW(parseQuantity("6.25 furlong", dim::length), std::invalid_argument);
  EXPECT_THROW(parseQuantity("fast", dim::velocity), std::invalid_argument);
  EXPECT_DOUBLE_EQ(parseQuantity("0.3", dim::none), 0.3);
}
