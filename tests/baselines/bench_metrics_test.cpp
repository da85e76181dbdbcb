// The table's own metrics on small hand-made logs with known answers: response delay, stride
// use, pooling of runs.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pedgait/baselines/bench.hpp"

namespace pedgait::baselines {
namespace {

constexpr double kDt = 0.03;

// a log of commands and executed twists, one row per cycle, all legs in support
RunLog twist_log(const std::vector<Twist>& commands, const std::vector<Twist>& executed) {
  RunLog log;
  log.robot = chariot3();  // weights: max_speed 1 m/s, max_yaw_rate 1.5 rad/s
  for (std::size_t k = 0; k < commands.size(); ++k) {
    CycleRecord r;
    r.t = static_cast<double>(k + 1) * kDt;
    r.command = commands[k];
    r.out.limited = executed[k];
    log.rows.push_back(r);
  }
  return log;
}

std::vector<Twist> steps(std::initializer_list<std::pair<int, Twist>> runs) {
  std::vector<Twist> v;
  for (const auto& [n, u] : runs) v.insert(v.end(), static_cast<std::size_t>(n), u);
  return v;
}

TEST(ResponseDelay, AStepAnsweredTwoCyclesLate) {
  const auto cmd = steps({{10, {0, 0}}, {20, {0.2, 0}}});
  const auto exe = steps({{12, {0, 0}}, {18, {0.2, 0}}});
  const ResponseStats st = response_delays(twist_log(cmd, exe));
  EXPECT_EQ(st.changes, 1);
  EXPECT_EQ(st.answered, 1);
  // rows 10, 11 keep the old twist, row 12 answers: three cycles from the change
  EXPECT_NEAR(st.mean_delay(), 3 * kDt, 1e-12);
  EXPECT_NEAR(st.max_delay, 3 * kDt, 1e-12);
}

TEST(ResponseDelay, AnAnswerInTheSameCycleIsOneCycle) {
  const auto cmd = steps({{10, {0.3, 0}}, {10, {0.1, 0}}, {10, {0.1, -0.5}}});
  const ResponseStats st = response_delays(twist_log(cmd, cmd));
  EXPECT_EQ(st.changes, 2);
  EXPECT_EQ(st.answered, 2);
  EXPECT_NEAR(st.mean_delay(), kDt, 1e-12);
}

TEST(ResponseDelay, AChangeNeverAnsweredIsCountedButHasNoDelay) {
  const auto cmd = steps({{10, {0.3, 0}}, {10, {-0.3, 0}}});
  const auto exe = steps({{20, {0.3, 0}}});
  const ResponseStats st = response_delays(twist_log(cmd, exe));
  EXPECT_EQ(st.changes, 1);
  EXPECT_EQ(st.answered, 0);
  EXPECT_EQ(st.max_delay, 0.0);
}

TEST(ResponseDelay, MoreOfWhatTheTwistFallsShortOfAsksForNothing) {
  // limited at 0.3 m/s under 0.5, then 0.6 in the same direction
  const auto cmd = steps({{10, {0.5, 0}}, {10, {0.6, 0}}});
  const auto exe = steps({{20, {0.3, 0}}});
  EXPECT_EQ(response_delays(twist_log(cmd, exe)).changes, 0);
}

TEST(ResponseDelay, ANewDirectionAtALowerScaleIsAnAnswer) {
  // the twist takes the new command's direction at once, scaled down by a limiter: it is
  // farther from the command than before, but it moves toward it
  const auto cmd = steps({{10, {0.5, 0}}, {10, {0.8, 0.3}}});
  const auto exe = steps({{10, {0.3, 0}}, {10, {0.24, 0.09}}});
  const ResponseStats st = response_delays(twist_log(cmd, exe));
  EXPECT_EQ(st.changes, 1);
  EXPECT_EQ(st.answered, 1);
  EXPECT_NEAR(st.mean_delay(), kDt, 1e-12);
}

TEST(ResponseDelay, ARampIsOneChange) {
  std::vector<Twist> cmd = steps({{10, {0.1, 0}}});
  for (int k = 1; k <= 30; ++k) cmd.push_back({0.1 + 0.01 * k, 0});
  std::vector<Twist> exe = cmd;
  // the twist follows the ramp five cycles late
  for (std::size_t k = 10; k < cmd.size(); ++k) exe[k] = cmd[k < 15 ? 9 : k - 5];
  const ResponseStats st = response_delays(twist_log(cmd, exe));
  EXPECT_EQ(st.changes, 1);
  EXPECT_EQ(st.answered, 1);
  EXPECT_NEAR(st.mean_delay(), 6 * kDt, 1e-12);
}

TEST(StrideUse, HalfTheStrokeIsUsed) {
  RunLog log;
  log.robot = chariot3();
  // leg FL: placing, then a stance from x = 0.2 to x = -0.1 in 10 cycles, then a lift; its
  // full stroke l_max is 0.6 m throughout; the other legs stand still without a touchdown
  const auto row = [&](Phase phase, double x) {
    CycleRecord r;
    r.t = static_cast<double>(log.rows.size() + 1) * kDt;
    for (LegOutput& leg : r.out.legs) leg.time_to_limit = INFINITY;
    LegOutput& fl = r.out.legs[0];
    fl.phase = phase;
    fl.foot = {x, 0.6, phase == Phase::kSupport ? 0.0 : 0.05};
    fl.l_max = phase == Phase::kSupport ? 0.6 : 0.0;
    fl.time_to_limit = phase == Phase::kSupport ? 1.0 : INFINITY;
    log.rows.push_back(r);
  };
  row(Phase::kPlacing, 0.2);
  for (int k = 0; k <= 10; ++k) row(Phase::kSupport, 0.2 - 0.03 * k);
  row(Phase::kLifting, -0.1);
  const StrideUse su = stride_use(log);
  EXPECT_EQ(su.stances, 1);
  EXPECT_NEAR(su.stride_sum, 0.3, 1e-12);
  EXPECT_NEAR(su.stroke_sum, 0.6, 1e-12);
  EXPECT_NEAR(su.use(), 0.5, 1e-12);
}

TEST(PoolRuns, FractionsArePooledOverTheRuns) {
  RunSummary a, b;
  a.duration = b.duration = 60;
  a.cmd_speed = 10;
  a.speed = 5;
  a.distance = 5;
  b.cmd_speed = 30;
  b.speed = 27;
  b.distance = 27;
  a.lifts = 40;
  b.lifts = 88;
  a.response = {2, 1, 0.03, 0.03};
  b.response = {3, 3, 0.9, 0.6};
  a.min_stability_margin = 0.08;
  b.min_stability_margin = 0.05;
  a.stall_time = 1.5;
  a.stops = 2;
  a.stop_time = 0.9;
  a.spikes = 1;
  b.stops = 1;
  b.stop_time = 0.45;
  b.spikes = 3;
  a.stride = {3, 6, 4};
  b.stride = {5, 6, 4};
  const BenchRow row = pool_runs("g", {a, b});
  EXPECT_EQ(row.runs, 2);
  EXPECT_NEAR(row.speed_fraction, 32.0 / 40.0, 1e-12);
  EXPECT_NEAR(row.lifts_per_metre, 128.0 / 32.0, 1e-12);
  EXPECT_EQ(row.changes, 5);
  EXPECT_EQ(row.unanswered, 1);
  EXPECT_NEAR(row.mean_delay, 0.93 / 4, 1e-12);
  EXPECT_NEAR(row.max_delay, 0.6, 1e-12);
  EXPECT_NEAR(row.min_stability_margin, 0.05, 1e-12);
  EXPECT_NEAR(row.stall_time, 1.5, 1e-12);
  EXPECT_EQ(row.stops, 3);
  EXPECT_NEAR(row.stop_time, 1.35, 1e-12);
  EXPECT_EQ(row.spikes, 4);
  EXPECT_NEAR(row.stride_use, 8.0 / 12.0, 1e-12);
}

}  // namespace
}  // namespace pedgait::baselines
