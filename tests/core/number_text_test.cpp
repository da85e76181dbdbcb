// Tests of src/core/number_text.cpp: the numbers of YAML values and CSV cells.
#include "pedgait/number_text.hpp"

#include <gtest/gtest.h>

namespace pedgait {
namespace {

TEST(ParseNumber, ReadsDecimalNumbersWithSpacesAround) {
  EXPECT_EQ(parse_number("0.75").value, 0.75);
  EXPECT_EQ(parse_number(" -1e-3\t").value, -1e-3);
  EXPECT_EQ(parse_number("+2").value, 2);
  EXPECT_EQ(parse_number("1E3\r\n").value, 1000);
  EXPECT_EQ(parse_number("-0").value, 0);
  EXPECT_TRUE(parse_number("5e-324").error.empty());
  EXPECT_TRUE(parse_number("1.7976931348623157e308").error.empty());
}

TEST(ParseNumber, SaysWhatIsWrong) {
  EXPECT_EQ(parse_number("").error, "missing value");
  EXPECT_EQ(parse_number("  ").error, "missing value");
  EXPECT_EQ(parse_number("abc").error, "not a number 'abc'");
  EXPECT_EQ(parse_number(" 1 2 ").error, "not a number '1 2'");
  EXPECT_EQ(parse_number("0x10").error, "not a number '0x10'");
  EXPECT_EQ(parse_number("+-1").error, "not a number '+-1'");
  EXPECT_EQ(parse_number("++1").error, "not a number '++1'");
  EXPECT_EQ(parse_number("1e999").error, "out of range '1e999'");
  EXPECT_EQ(parse_number("nan").error, "not finite 'nan'");
  EXPECT_EQ(parse_number("-Infinity").error, "not finite '-Infinity'");
  EXPECT_EQ(parse_number("abc").value, 0);
}

}  // namespace
}  // namespace pedgait
