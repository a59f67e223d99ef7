// Quantities with units at the input boundary, converted to SI.
#include "cs/deck/deck_reader.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using cs::deck::Dimension;
using cs::deck::parse_quantity;

TEST(Quantities, UnitsConvertToSi) {
  EXPECT_DOUBLE_EQ(parse_quantity("25 um", Dimension::length), 25e-6);
  EXPECT_DOUBLE_EQ(parse_quantity("25µm", Dimension::length), 25e-6);
  EXPECT_DOUBLE_EQ(parse_quantity("780 m/s", Dimension::velocity), 780.0);
  EXPECT_DOUBLE_EQ(parse_quantity("0.78 km/s", Dimension::velocity), 780.0);
  EXPECT_DOUBLE_EQ(parse_quantity("148.4 MPa", Dimension::stress), 148.4e6);
  EXPECT_DOUBLE_EQ(parse_quantity("150 ns", Dimension::time), 150e-9);
  EXPECT_DOUBLE_EQ(parse_quantity("3e-3 N", Dimension::force), 3e-3);
  EXPECT_DOUBLE_EQ(parse_quantity("2.71 g/cm^3", Dimension::density), 2710.0);
  EXPECT_DOUBLE_EQ(parse_quantity("300 K", Dimension::temperature), 300.0);
}

TEST(Quantities, PlainNumbersAreSi) {
  EXPECT_DOUBLE_EQ(parse_quantity("2.5e-5", Dimension::length), 2.5e-5);
  EXPECT_DOUBLE_EQ(parse_quantity(" 780 ", Dimension::velocity), 780.0);
}

TEST(Quantities, WrongDimensionIsRejected) {
  EXPECT_THROW(parse_quantity("25 m/s", Dimension::length), std::invalid_argument);
  EXPECT_THROW(parse_quantity("fast", Dimension::velocity), std::invalid_argument);
  EXPECT_THROW(parse_quantity("3 furlongs", Dimension::length), std::invalid_argument);
}

// A unit is a power of ten, applied to the written decimal before the one
// conversion to double: "25 um" has the bits of 2.5e-05, as the SI spelling
// of the same deck does (25 * 1e-6 is one ulp off).
TEST(Quantities, UnitsGiveTheCorrectlyRoundedDecimal) {
  EXPECT_NE(25.0 * 1e-6, 2.5e-05);  // why: the product of the two roundings
  EXPECT_EQ(parse_quantity("25 um", Dimension::length), 2.5e-05);
  EXPECT_EQ(parse_quantity("0.25 um", Dimension::length), 2.5e-07);
  EXPECT_EQ(parse_quantity("2.5e1 um", Dimension::length), 2.5e-05);
  EXPECT_EQ(parse_quantity("-1.5E-3 mm", Dimension::length), -1.5e-06);
  EXPECT_EQ(parse_quantity("148.4 MPa", Dimension::stress), 148.4e6);
  EXPECT_EQ(parse_quantity("6.1 MPa", Dimension::stress), 6.1e6);
  EXPECT_EQ(parse_quantity("150 ns", Dimension::time), 1.5e-07);
  EXPECT_EQ(parse_quantity("0.78 km/s", Dimension::velocity), 780.0);
  EXPECT_EQ(parse_quantity(".5 ps", Dimension::time), 5e-13);
  EXPECT_THROW(parse_quantity("1e308 km/s", Dimension::velocity), std::invalid_argument);
}
