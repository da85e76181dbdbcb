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
  pedgait::fuzz::accept_or_input_error([&] {
    const pedgait::Scenario s = pedgait::parse_command_table(in, "fuzz.csv");
    for (int k = 0; k <= 64; ++k) {
      const pedgait::Twist c = pedgait::command_at(s, s.duration * k / 64);
      pedgait::fuzz::require_finite(c.v, "command v");
      pedgait::fuzz::require_finite(c.w, "command w");
    }
    pedgait::run_cycles(s, 0.03);
  });
  return 0;
}
