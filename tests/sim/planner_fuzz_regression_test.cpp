// Replays the planner fuzz target's corpus and findings (fuzz/corpus/planner: seeds;
// fuzz/regressions/planner: every input that once broke an invariant) in the ordinary build, so
// that each stays a regression test (fuzz/planner_case.hpp). The seeds drive every robot of
// fuzz/robots.hpp, walk, and change gait on request.
#include <gtest/gtest.h>

#include <cstdio>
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
  fuzzing::PlannerCaseCounts seen;
  for (const char* set : {"corpus", "regressions"}) {
    const std::filesystem::path dir = fuzz / set / "planner";
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      std::ifstream in(entry.path(), std::ios::binary);
      const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
      const std::string failure = fuzzing::run_planner_case(
          reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), &seen);
      EXPECT_EQ(failure, "") << entry.path();
      ++n;
    }
  }
  EXPECT_GE(n, 9);
  // every robot walked (a few returns each), and the gait changed on request
  for (int k = 0; k < fuzzing::kFuzzRobots; ++k) {
    EXPECT_GE(seen.cycles_by_robot[static_cast<std::size_t>(k)], 500)
        << fuzzing::fuzz_robot(k).name;
  }
  EXPECT_GE(seen.lifts, 50);
  EXPECT_GE(seen.gait_changes, 6);
  std::printf(
      "%d inputs: %ld, %ld, %ld cycles (Chariot III, hexapod wheeled, walker), %ld lifts, "
      "%ld gait requests, %ld changes\n",
      n, seen.cycles_by_robot[0], seen.cycles_by_robot[1], seen.cycles_by_robot[2], seen.lifts,
      seen.gait_requests, seen.gait_changes);
}

}  // namespace
}  // namespace pedgait
