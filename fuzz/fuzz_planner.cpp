// libFuzzer target: the planner in every mode under fuzzed commands and contact flags
// (planner_case.hpp); a broken invariant aborts with its description.
#include <cstdio>
#include <cstdlib>

#include "planner_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string failure = pedgait::fuzzing::run_planner_case(data, size);
  if (!failure.empty()) {
    std::fprintf(stderr, "planner invariant broken: %s\n", failure.c_str());
    std::abort();
  }
  return 0;
}
