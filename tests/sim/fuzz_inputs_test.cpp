// The fuzz corpora and the inputs fuzzing found (fuzz/corpus/*, fuzz/regressions/*): each file
// through its reader must load or give an InputError, never crash, hang or throw anything else.
// The fuzz targets (fuzz/) run the same readers under libFuzzer; this keeps their findings. A
// gait file is read against each robot of fuzz/robots.hpp (fuzz/gait_case.hpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "../../fuzz/fuzz_input.hpp"
#include "../../fuzz/gait_case.hpp"
#include "pedgait/planner.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/run_log.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = fs::path(PEDGAIT_SOURCE_DIR) / "fuzz";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// a clean error: one line naming the file
void expect_clean_error(const InputError& e, const fs::path& p) {
  const std::string what = e.what();
  EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  EXPECT_EQ(what.rfind(p.string(), 0), 0u) << what;
}

// each reader of outside input, by the name of its folder
const std::map<std::string, std::function<void(const fs::path&)>>& readers() {
  static const std::map<std::string, std::function<void(const fs::path&)>> m = {
      {"robot_yaml", [](const fs::path& p) { parse_robot_yaml(read(p), p.string()); }},
      {"robot_run",
       [](const fs::path& p) {
         // as fuzz_robot_run, shorter: 100 cycles of a curve in a stable gait (none: not driven);
         // every output finite
         const Robot robot = parse_robot_yaml(read(p), p.string());
         const auto gait = fuzz::drivable_gait(robot);
         if (!gait) return;
         Planner planner({robot, *gait});
         KinematicSimulator kinematic(planner.robot());
         RunLoop sim(planner, kinematic);
         for (int k = 0; k < 100; ++k) {
           const PlannerOutput& out = sim.step({0.4, 0.3}).out;
           EXPECT_TRUE(std::isfinite(out.limited.v) && std::isfinite(out.limited.w)) << p;
           for (const LegOutput& leg : out.legs) {
             for (double q : leg.joints) EXPECT_TRUE(std::isfinite(q)) << p;
           }
         }
       }},
      {"scenario_yaml",
       [](const fs::path& p) {
         const Scenario s = parse_scenario_yaml(read(p), p.string());
         for (int k = 0; k <= 16; ++k) {
           const Twist c = command_at(s, s.duration * k / 16);
           EXPECT_TRUE(std::isfinite(c.v) && std::isfinite(c.w)) << p;
         }
       }},
      {"command_table",
       [](const fs::path& p) {
         std::istringstream in(read(p));
         const Scenario s = parse_command_table(in, p.string());
         for (int k = 0; k <= 16; ++k) {
           const Twist c = command_at(s, s.duration * k / 16);
           EXPECT_TRUE(std::isfinite(c.v) && std::isfinite(c.w)) << p;
         }
       }},
      {"run_log", [](const fs::path& p) { read_log_csv(p.string()); }},
      {"gait_yaml",
       [](const fs::path& p) {
         // against each robot: a gait that keeps the planner's invariants, or an InputError
         for (int k = 0; k < fuzzing::kFuzzRobots; ++k) {
           try {
             EXPECT_EQ(fuzzing::run_gait_case(read(p), p.string(), k), "")
                 << p << " on " << fuzzing::fuzz_robot(k).name;
           } catch (const InputError& e) {
             expect_clean_error(e, p);
           }
         }
       }},
  };
  return m;
}

// every file of fuzz/<set>/<reader>/ through its reader; the number of files read
int read_all(const std::string& set) {
  int files = 0;
  for (const auto& [name, reader] : readers()) {
    const fs::path dir = kFuzzDir / set / name;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      ++files;
      try {
        reader(entry.path());
      } catch (const InputError& e) {
        expect_clean_error(e, entry.path());
      } catch (const std::exception& e) {
        ADD_FAILURE() << entry.path() << ": not an InputError: " << e.what();
      }
    }
  }
  return files;
}

TEST(FuzzInputs, EveryCorpusFileLoadsOrIsAnInputError) {
  EXPECT_GE(read_all("corpus"), 4);
}

TEST(FuzzInputs, EveryInputFuzzingFoundLoadsOrIsAnInputError) {
  EXPECT_GE(read_all("regressions"), 1);
}

// the gait corpus gives each robot gaits that load, so that the gait cases reach the planner
TEST(FuzzInputs, TheGaitCorpusHasGaitsOfEachRobot) {
  for (int k = 0; k < fuzzing::kFuzzRobots; ++k) {
    const Robot& robot = fuzzing::fuzz_robot(k);
    int loaded = 0;
    for (const auto& entry : fs::directory_iterator(kFuzzDir / "corpus" / "gait_yaml")) {
      try {
        parse_gait_yaml(read(entry.path()), entry.path().string(), robot);
        ++loaded;
      } catch (const InputError&) {
      }
    }
    EXPECT_GE(loaded, 2) << robot.name;
  }
}

}  // namespace
}  // namespace pedgait
