// Tests of the physics simulation run in several threads at once (src/ode/world.cpp): each world
// steps on a threading implementation of its own and draws QuickStep's random constraint order
// from its own stream, so that a run gives the same bits alone, after other runs in the same
// thread, or beside other runs in other threads (bench-gaits --sim ode --threads N).
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "pedgait/sim_ode/ode_sim.hpp"

namespace pedgait::ode {
namespace {

struct Case {
  std::string gait;
  TerrainKind terrain;
  std::uint64_t seed;
};

std::string run_csv(const Case& c) {
  Scenario s =
      load_scenario((std::filesystem::path(PEDGAIT_SOURCE_DIR) / "scenarios/paper-fig12.yaml"));
  s.duration = 4.0;
  Planner planner(physics_planner_config(chariot3(), *gait_by_name(c.gait)));
  OdeOptions options;
  options.terrain.kind = c.terrain;
  options.terrain.seed = c.seed;
  const RunLog log = run_ode(planner, s, c.gait, options);
  std::ostringstream out;
  write_log_csv(out, log);
  return out.str();
}

const std::vector<Case>& cases() {
  static const std::vector<Case> list = {{"trot", TerrainKind::kFlat, 1},
                                         {"pace", TerrainKind::kRough, 2},
                                         {"creep", TerrainKind::kRough, 3},
                                         {"trot", TerrainKind::kRough, 4}};
  return list;
}

// "" when equal, else the first line where the logs differ (a log is too long to print whole)
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(sa, la));
    const bool more_b = static_cast<bool>(std::getline(sb, lb));
    if (!more_a && !more_b) return {};
    if (la != lb || more_a != more_b) {
      return "line " + std::to_string(line) + ": " + la.substr(0, 80) + " ... against " +
             lb.substr(0, 80) + " ...";
    }
  }
}

// each case alone, in a thread of its own that has run nothing else
std::vector<std::string> alone() {
  std::vector<std::string> out(cases().size());
  for (std::size_t i = 0; i < cases().size(); ++i) {
    std::thread t([&, i] { out[i] = run_csv(cases()[i]); });
    t.join();
  }
  return out;
}

TEST(OdeThreads, RunsBesideEachOtherGiveTheSameBitsAsAlone) {
  const std::vector<std::string> expected = alone();
  // all at once, one thread each
  std::vector<std::string> together(cases().size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < cases().size(); ++i) {
    threads.emplace_back([&, i] { together[i] = run_csv(cases()[i]); });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < cases().size(); ++i) {
    EXPECT_FALSE(expected[i].empty());
    EXPECT_EQ(first_difference(together[i], expected[i]), "")
        << "case " << i << " (" << cases()[i].gait << ")";
  }
}

TEST(OdeThreads, ARunAfterOthersInTheSameThreadGivesTheSameBits) {
  const std::vector<std::string> expected = alone();
  // in reverse order in this one thread, after something else moved the thread's stream
  dRandSetSeed(12345);
  for (std::size_t i = cases().size(); i-- > 0;) {
    EXPECT_EQ(first_difference(run_csv(cases()[i]), expected[i]), "") << "case " << i;
  }
}

TEST(OdeThreads, TheStreamIsOdesGeneratorAndMapping) {
  // ODE's linear congruential generator: seed' = 1664525 seed + 1013904223 (mod 2^32); the values
  // below are those ODE's own dTestRand checks from seed 0
  dRandSetSeed(0);
  EXPECT_EQ(dRand(), 0x3c6ef35fUL);
  EXPECT_EQ(dRand(), 0x47502932UL);
  EXPECT_EQ(dRand(), 0xd1ccf6e9UL);
  EXPECT_EQ(dRand(), 0xaaf95334UL);
  EXPECT_EQ(dRand(), 0x6252e503UL);
  // dRandInt(n) maps a draw into 0 .. n - 1, for every range of n
  for (int n : {1, 2, 3, 4, 5, 16, 17, 200, 256, 257, 40000, 65536, 65537, 1 << 30}) {
    for (int k = 0; k < 2000; ++k) {
      const int r = dRandInt(n);
      ASSERT_GE(r, 0) << n;
      ASSERT_LT(r, n) << n;
    }
  }
  // the same numbers as ODE's own dRandInt, which draws from the stream through dRand: the
  // library's definition, found in the library itself
  Dl_info info{};
  ASSERT_NE(dladdr(reinterpret_cast<void*>(&dWorldCreate), &info), 0);
  void* library = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
  ASSERT_NE(library, nullptr) << info.dli_fname;
  using RandInt = int (*)(int);
  const auto odes = reinterpret_cast<RandInt>(dlsym(library, "dRandInt"));
  ASSERT_NE(odes, nullptr);
  ASSERT_NE(odes, &dRandInt) << "dlsym found this program's definition, not the library's";
  for (int n : {1, 2, 3, 4, 5, 9, 16, 17, 100, 256, 257, 1000, 65536, 65537, 1 << 20, 1 << 30}) {
    for (unsigned long seed : {0UL, 1UL, 99UL, 123456789UL, 4294967295UL}) {
      dRandSetSeed(seed);
      const int theirs = odes(n);
      dRandSetSeed(seed);
      EXPECT_EQ(dRandInt(n), theirs) << "n " << n << ", seed " << seed;
    }
  }
  dlclose(library);
  // another thread's stream is its own: drawing there leaves this one where it was
  dRandSetSeed(7);
  std::thread([] {
    for (int k = 0; k < 100; ++k) dRand();
  }).join();
  EXPECT_EQ(dRandGetSeed(), 7UL);
}

}  // namespace
}  // namespace pedgait::ode
