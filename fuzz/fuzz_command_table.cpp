// libFuzzer target: a CSV command table (parse_command_table), with the same checks as a YAML
// scenario: a finite command at every time, a run length counted or refused.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_input.hpp"
#include "pedgait/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  pedgait::fuzz::accept_or_input_error(
      [&] { pedgait::fuzz::check_scenario(pedgait::parse_command_table(in, "fuzz.csv")); });
  return 0;
}
