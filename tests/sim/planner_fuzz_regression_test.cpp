// Replays the planner fuzz target's corpus and findings (fuzz/corpus/planner: seeds;
// fuzz/regressions/planner: every input that once broke an invariant) in the ordinary build, so
// that each stays a regression test (fuzz/planner_case.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../../fuzz/planner_case.hpp"

namespace pedgait {
namespace {

TEST(PlannerFuzzCorpus, EveryInputKeepsEveryInvariant) {
  const std::filesystem::path fuzz = std::filesystem::path(PEDGAIT_SOURCE_DIR) / "fuzz";
  int n = 0;
  for (const char* set : {"corpus", "regressions"}) {
    const std::filesystem::path dir = fuzz / set / "planner";
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      std::ifstream in(entry.path(), std::ios::binary);
      const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
      const std::string failure = fuzzing::run_planner_case(
          reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      EXPECT_EQ(failure, "") << entry.path();
      ++n;
    }
  }
  EXPECT_GE(n, 4);
}

}  // namespace
}  // namespace pedgait
