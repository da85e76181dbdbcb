// Tests of src/ode/checks.cpp on hand-made logs: each limit of a trusted physics run, broken on
// purpose, is found and named; a run within all of them has no problem.
#include "pedgait/sim_ode/checks.hpp"

#include <gtest/gtest.h>

#include <string>

#include "pedgait/sim_ode/ode_sim.hpp"

namespace pedgait::ode {
namespace {

// 200 cycles (6 s) of a straight plan at 0.2 m/s, the body following it exactly, all feet in
// support at their reference points; `edit` changes a row.
template <class Edit>
RunLog make_log(Edit edit) {
  RunLog log;
  log.simulator = "ode";
  log.robot = chariot3();
  log.extra_columns = OdeSimulator::columns(log.robot);
  const auto col = [&](const std::string& n) {
    for (std::size_t c = 0; c < log.extra_columns.size(); ++c) {
      if (log.extra_columns[c] == n) return static_cast<int>(c);
    }
    return -1;
  };
  for (int k = 0; k < 200; ++k) {
    CycleRecord r;
    r.t = 0.03 * (k + 1);
    r.extra.assign(log.extra_columns.size(), 0.0);
    r.extra[col("plan_x")] = 0.2 * r.t;
    r.pose = {0.2 * r.t, 0, 0};
    for (int i = 0; i < log.robot.leg_count(); ++i) {
      r.out.legs[i].phase = Phase::kSupport;
      const Vec2 c = Sector(log.robot.legs[i]).reference_point();
      r.extra[col(log.robot.legs[i].name + "_mx")] = c.x;
      r.extra[col(log.robot.legs[i].name + "_my")] = c.y;
    }
    edit(k, r, col);
    log.rows.push_back(r);
  }
  return log;
}

TEST(PhysicsChecks, ARunWithinEveryLimitHasNoProblem) {
  const PhysicsChecks c = check_physics_run(make_log([](int, CycleRecord&, auto) {}));
  EXPECT_NEAR(c.path_length, 0.2 * 0.03 * 199, 1e-9);
  EXPECT_LT(c.stuck_at, 0);
  EXPECT_TRUE(physics_problems(c).empty());
}

TEST(PhysicsChecks, EachBrokenLimitIsNamed) {
  // the body stops at 3.03 s (x = 0.606 m) while the plan goes on at 0.2 m/s: stuck, and
  // 0.59 m from the plan at the end. The first 2 s window in which the body moves less than a
  // quarter of the plan's 0.4 m starts at a with 0.2 (3.03 - a) < 0.1, a > 2.53: the row of 2.55 s
  const PhysicsChecks stuck = check_physics_run(make_log([](int k, CycleRecord& r, auto) {
    if (k >= 100) r.pose.x = 0.2 * 3.03;
  }));
  EXPECT_NEAR(stuck.stuck_at, 2.55, 1e-9);
  EXPECT_NEAR(stuck.end_error, 0.2 * (6.0 - 3.03), 1e-9);
  const auto p = physics_problems(stuck);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NE(p[0].find("ended 0.59 m from its planned position"), std::string::npos) << p[0];
  EXPECT_NE(p[1].find("got stuck: from 2.55 s to 4.55 s it moved 0.10 m of a planned 0.40 m"),
            std::string::npos)
      << p[1];
  // a foot 3 cm deep, a stance that slid 5 cm, a tilt of 0.2 rad (11.5 deg)
  const PhysicsChecks bad = check_physics_run(make_log([](int k, CycleRecord& r, auto col) {
    if (k == 50) r.extra[col("HL_pen")] = 0.03;
    if (k == 60) r.extra[col("FR_slip")] = 0.05;
    if (k == 70) r.extra[col("pitch")] = -0.2;
  }));
  EXPECT_NEAR(bad.max_penetration, 0.03, 1e-12);
  EXPECT_NEAR(bad.max_slip, 0.05, 1e-12);
  const auto q = physics_problems(bad);
  ASSERT_EQ(q.size(), 3u);
  EXPECT_NE(q[0].find("tilted 11.5 deg"), std::string::npos) << q[0];
  EXPECT_NE(q[1].find("slid 0.050 m"), std::string::npos) << q[1];
  EXPECT_NE(q[1].find("in 1 of 4 stances"), std::string::npos) << q[1];
  EXPECT_NE(q[2].find("0.030 m into the ground"), std::string::npos) << q[2];
}

}  // namespace
}  // namespace pedgait::ode
