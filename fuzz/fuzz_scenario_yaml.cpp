// libFuzzer target: a YAML scenario (parse_scenario_yaml). A scenario that loads must give a
// finite command at every time and a run length that is counted or refused.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "pedgait/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  pedgait::fuzz::accept_or_input_error([&] {
    // the file's folder holds no tables: a `table:` key names a file that is not there
    pedgait::fuzz::check_scenario(pedgait::parse_scenario_yaml(text, "/nonexistent/fuzz.yaml"));
  });
  return 0;
}
