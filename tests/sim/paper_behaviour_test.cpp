// The behaviour the paper reports (algorithm.md §7), checked on the scenario files: Fig. 12 with
// creep, trot and pace; Table 1 (creep about a third of trot); Fig. 11 (beta falls to 0.5, then the
// speed stays constant); steady trot against the speed bound derived by hand from geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "chariot_legs.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/metrics.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

RunLog run(const std::string& gait, const std::string& scenario) {
  Planner p(PlannerConfig{chariot3(), *gait_by_name(gait), PlannerRules::kPaper});
  return run_kinematic(p, load_scenario(std::string(PEDGAIT_SOURCE_DIR) + "/scenarios/" + scenario),
                       gait);
}

double mean_speed(const RunLog& log, double from, double to) {
  return integral_speed(log, from, to, false) / (to - from);
}

TEST(PaperFig12, NoViolationNoLimitHitAndTrotPaceThreeTimesCreep) {
  const RunLog creep = run("creep", "paper-fig12.yaml");
  const RunLog trot = run("trot", "paper-fig12.yaml");
  const RunLog pace = run("pace", "paper-fig12.yaml");
  for (const RunLog* log : {&creep, &trot, &pace}) {
    const RunMetrics m = compute_metrics(*log);
    EXPECT_EQ(m.workspace_violations, 0) << log->gait;
    EXPECT_EQ(m.limit_hits, 0) << log->gait;
    EXPECT_LT(m.max_support_slip, 1e-9) << log->gait;
    EXPECT_GT(m.min_stability_margin, 0.0) << log->gait;
  }
  // creep never stops
  EXPECT_EQ(compute_metrics(creep).stall_time, 0.0);
  // eqs. (23), (24): about three times as fast
  for (const RunLog* fast : {&trot, &pace}) {
    const Comparison c = compare_runs(*fast, creep);
    EXPECT_GT(c.k_s, 2.5) << fast->gait;
    EXPECT_LT(c.k_s, 3.6) << fast->gait;
    EXPECT_GT(c.k_r, 2.3) << fast->gait;
    EXPECT_LT(c.k_r, 3.6) << fast->gait;
  }
  // pace turns a little faster than trot (its pairs take their own limits)
  EXPECT_GT(compare_runs(pace, trot).k_r, 1.0);
}

// Where trot or pace stop, the metrics say when and why
TEST(PaperFig12, StopsAreReportedWithAReason) {
  const RunMetrics m = compute_metrics(run("trot", "paper-fig12.yaml"));
  for (const StallInterval& s : m.slowdowns) {
    EXPECT_LT(s.start, s.end);
    EXPECT_FALSE(s.reason.empty());
  }
  for (const StallInterval& s : m.stalls) EXPECT_FALSE(s.reason.empty());
  double total = 0;
  for (const StallInterval& s : m.stalls) total += s.end - s.start;
  EXPECT_NEAR(total, m.stall_time, 1e-9);
}

// The straight stroke through the reference point, by hand (algorithm.md §1.2): the line at lateral
// distance d = 0.45 cos 20 from the hip enters through the outer circle at sqrt(0.6^2 - d^2)
// ahead of the hip and leaves through the phi_min edge at d tan 20 behind it (mirrored for
// every leg, so the four strokes are equal).
double hand_stroke() {
  const double d = 0.45 * std::cos(20 * std::numbers::pi / 180);
  return std::sqrt(0.36 - d * d) + d * std::tan(20 * std::numbers::pi / 180);
}

TEST(SteadyTrot, LimitedSpeedWithinTwoPercentOfTheGeometricBound) {
  const double L = hand_stroke();  // 0.5796 m
  // one return of the other pair: T_up + L/v_r + T_down + T_cr
  const double bound = L / (0.15 / 0.5 + L / 0.5 + 0.15 / 0.5 + 0.06);  // 0.3186 m/s
  const RunLog log = run("trot", "straight-fast.yaml");
  const double v = mean_speed(log, 10, 30);
  EXPECT_NEAR(v / bound, 1.0, 0.02) << "v = " << v << ", bound = " << bound;
}

// Table 1: one creep return moves the body L/3, a trot return L
TEST(SteadyCreep, RunsAtAboutAThirdOfTrot) {
  const double creep = mean_speed(run("creep", "straight-fast.yaml"), 10, 30);
  const double trot = mean_speed(run("trot", "straight-fast.yaml"), 10, 30);
  EXPECT_NEAR(creep / trot, 1.0 / 3.0, 0.04) << creep << " vs " << trot;
}

// Fig. 11: beta falls with speed until 0.5, then the limited speed is constant while the
// command rises; returns reach l/l_max = 0, supports 1
TEST(PaperFig11, DutyFactorFallsToOneHalfThenSpeedIsConstant) {
  const RunLog log = run("trot", "paper-fig11.yaml");
  // duty factor of FL per gait cycle (lift-off to lift-off)
  std::vector<std::pair<double, double>> cycles;  // (mean speed, beta)
  int last_lift = -1;
  double support = 0;
  for (std::size_t k = 1; k < log.rows.size(); ++k) {
    const Phase before = log.rows[k - 1].out.legs[0].phase, now = log.rows[k].out.legs[0].phase;
    if (now == Phase::kSupport) support += 0.03;
    if (before == Phase::kSupport && now == Phase::kLifting) {
      if (last_lift >= 0) {
        const double t0 = log.rows[last_lift].t - 0.03, t1 = log.rows[k].t - 0.03;
        cycles.emplace_back(mean_speed(log, t0, t1), support / (t1 - t0));
      }
      last_lift = static_cast<int>(k);
      support = 0;
    }
  }
  ASSERT_GE(cycles.size(), 6u);
  EXPECT_GT(cycles.front().second, 0.6);  // intermittent at low speed
  for (std::size_t n = 1; n < cycles.size(); ++n) {
    // beta does not rise while the speed rises
    if (cycles[n].first > cycles[n - 1].first) {
      EXPECT_LE(cycles[n].second, cycles[n - 1].second + 0.01) << "cycle " << n;
    }
  }
  EXPECT_NEAR(cycles.back().second, 0.5, 0.02);
  // the limited speed stays constant over the last 8 s while the command rises 0.44 -> 0.6
  const double a = mean_speed(log, 32, 36), b = mean_speed(log, 36, 40);
  EXPECT_NEAR(a, b, 0.01 * b);
  EXPECT_LT(b, 0.4);
  // the workspace is fully used: supports reach 1 before lifting, returns land near 0
  double top = 0, bottom = 1;
  for (std::size_t k = 1; k < log.rows.size(); ++k) {
    if (log.rows[k].t < 30) continue;
    for (int i = 0; i < kChariotLegs; ++i) {
      const LegOutput& prev = log.rows[k - 1].out.legs[i];
      const LegOutput& now = log.rows[k].out.legs[i];
      if (prev.phase == Phase::kSupport && now.phase == Phase::kLifting) {
        top = std::max(top, prev.normalized_position);
      }
      if (prev.phase == Phase::kPlacing && now.phase == Phase::kSupport) {
        bottom = std::min(bottom, now.normalized_position);
      }
    }
  }
  EXPECT_GT(top, 0.95);
  EXPECT_LT(bottom, 0.05);
}

}  // namespace
}  // namespace pedgait
