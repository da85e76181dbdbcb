// libFuzzer target: a gait file (parse_gait_yaml) against each robot of robots.hpp (Chariot III,
// the hexapod with wheels, the walker). It loads as a valid gait of that robot or gives an
// InputError; a gait that loads must pass validate(), start a planner and be accepted by a running
// one (request_gait), and keep the planner's invariants for 300 cycles of a curve with a change to
// it (gait_case.hpp).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_input.hpp"
#include "gait_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (int k = 0; k < pedgait::fuzzing::kFuzzRobots; ++k) {
    pedgait::fuzz::accept_or_input_error([&] {
      const std::string failure = pedgait::fuzzing::run_gait_case(text, "fuzz.yaml", k);
      if (!failure.empty()) {
        std::fprintf(stderr, "gait file on robot %d: %s\n", k, failure.c_str());
        std::abort();
      }
    });
  }
  return 0;
}
