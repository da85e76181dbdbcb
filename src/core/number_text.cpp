// Numbers as the input files write them (number_text.hpp).
#include "pedgait/number_text.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace pedgait {

ParsedNumber parse_number(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {0, "missing value"};
  const std::string_view s = text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
  // from_chars takes no leading '+'; a sign followed by another sign stays an error
  std::string_view digits = s;
  if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-' && digits[1] != '+') {
    digits.remove_prefix(1);
  }
  double value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) return {0, "out of range '" + std::string(s) + "'"};
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    return {0, "not a number '" + std::string(s) + "'"};
  }
  if (!std::isfinite(value)) return {0, "not finite '" + std::string(s) + "'"};
  return {value, {}};
}

}  // namespace pedgait
