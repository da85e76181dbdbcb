// Numbers as the input files write them (YAML values, CSV cells): a whole text as a finite double.
#pragma once

#include <string>
#include <string_view>

namespace pedgait {

struct ParsedNumber {
  double value = 0;
  std::string error;  // empty when the text is a number, else what is wrong with it
};

// The whole text, spaces around it aside, as a finite double in decimal (an optional sign,
// digits, a fraction, an exponent). Errors: "missing value", "not a number 'abc'", "out of range
// '1e999'", "not finite 'nan'" (inf, infinity and nan in any case).
ParsedNumber parse_number(std::string_view text);

}  // namespace pedgait
