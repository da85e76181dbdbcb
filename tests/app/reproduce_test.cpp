// Tests of app/reproduce.cpp's derived quantities: the speed windows of the free gait's section.
#include "reproduce.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "pedgait/robot.hpp"
#include "temp_file.hpp"

namespace pedgait::cli {
namespace {

// a log of Chariot III (4 legs, 30 ms cycles) with the given legs in the air per row
RunLog log_of(const std::vector<std::pair<double, int>>& speed_and_legs_in_air) {
  RunLog log;
  log.robot = chariot3();
  double t = 0;
  for (const auto& [v, air] : speed_and_legs_in_air) {
    CycleRecord r;
    t += log.robot.cycle_time;
    r.t = t;
    r.out.limited = {v, 0};
    r.out.leg_count = 4;
    for (int i = 0; i < air; ++i) r.out.legs[i].phase = Phase::kSwinging;
    log.rows.push_back(r);
  }
  return log;
}

TEST(SpeedWindows, SharesOfLegsInTheAirAndDutyFactorPerWindow) {
  // windows of three cycles: all down at 0.1 m/s; then one, two, one leg in the air at -0.2 m/s
  const RunLog log = log_of({{0.1, 0}, {0.1, 0}, {0.1, 0}, {-0.2, 1}, {-0.2, 2}, {-0.2, 1}});
  const std::vector<SpeedWindow> w = speed_windows(log, 3 * log.robot.cycle_time);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_DOUBLE_EQ(w[0].start, 0.0);
  EXPECT_DOUBLE_EQ(w[0].speed, 0.1);
  EXPECT_EQ(w[0].cycles, 3);
  ASSERT_EQ(w[0].in_air_share.size(), 5u);  // 0 to 4 legs
  EXPECT_DOUBLE_EQ(w[0].in_air_share[0], 1.0);
  EXPECT_DOUBLE_EQ(w[0].duty_factor, 1.0);
  EXPECT_NEAR(w[1].start, 0.09, 1e-12);
  EXPECT_DOUBLE_EQ(w[1].speed, 0.2);  // |v'|
  EXPECT_DOUBLE_EQ(w[1].in_air_share[0], 0.0);
  EXPECT_DOUBLE_EQ(w[1].in_air_share[1], 2.0 / 3);
  EXPECT_DOUBLE_EQ(w[1].in_air_share[2], 1.0 / 3);
  // three, two and three legs of four in support
  EXPECT_DOUBLE_EQ(w[1].duty_factor, (0.75 + 0.5 + 0.75) / 3);
}

TEST(SpeedWindows, AnEmptyLogHasNoWindow) {
  EXPECT_TRUE(speed_windows(log_of({}), 1.5).empty());
}

// `--report DIR` failed only when the report was written, after every run (and their folders)
TEST(Reproduce, AReportPathThatIsAFolderIsRefusedBeforeTheRuns) {
  const TempDir dir;
  ReproduceOptions o;
  o.out = dir.path() / "out";
  o.report = dir.path();
  o.bench_count = 0;
  o.free_seeds = 0;
  try {
    reproduce(o);
    ADD_FAILURE() << "reproduce accepted a folder as its report";
  } catch (const std::exception& e) {
    EXPECT_EQ(std::string(e.what()), "--report: '" + dir.path().string() + "' is a folder, not a file");
  }
  EXPECT_FALSE(std::filesystem::exists(o.out));
}

}  // namespace
}  // namespace pedgait::cli
