// Tests of the run loop (src/sim/simulator.cpp) with a fake planner and a fake simulator that
// record what they were given and answer with chosen values: the contacts the simulator senses
// reach the planner in the next cycle, the planner's output reaches the simulator, the log rows
// carry the simulator's clock, pose and extra columns, named and in order.
#include "pedgait/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace pedgait {
namespace {

// A planner that records its inputs and halves the command; FL is always placing.
class FakePlanner final : public GaitPlanner {
 public:
  Result update(const PlannerInput& in, PlannerOutput& out) noexcept override {
    inputs.push_back(in);
    out.result = Result::kOk;
    out.limited = {in.command.v / 2, in.command.w / 2};
    out.legs[0].phase = Phase::kPlacing;
    return out.result;
  }
  void reset() noexcept override { inputs.clear(); }
  const Robot& robot() const noexcept override { return robot_; }
  double cycle_time() const noexcept override { return robot_.cycle_time; }  // 0.03 s
  std::string_view gait_name() const noexcept override { return "fake"; }

  std::vector<PlannerInput> inputs;  // one per cycle

 private:
  Robot robot_ = chariot3();
};

// Pose2 has no ==: the same numbers, exactly
::testing::AssertionResult same_pose(const Pose2& p, Pose2 want) {
  if (p.x == want.x && p.y == want.y && p.yaw == want.yaw) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "pose (" << p.x << ", " << p.y << ", " << p.yaw << "), expected (" << want.x << ", "
         << want.y << ", " << want.yaw << ")";
}

ContactFlags flags(bool fl, bool fr, bool hl, bool hr) {
  ContactFlags c{};
  c[0] = fl, c[1] = fr, c[2] = hl, c[3] = hr;
  return c;
}

// A simulator that reports the contacts and poses of its script, one per step, on a clock of
// its own (0.25 s a step, not the planner's 0.03 s), and records what it was stepped with.
class FakeSimulator final : public Simulator {
 public:
  FakeSimulator(std::vector<ContactFlags> contacts_after, std::vector<Pose2> poses)
      : contacts_after_(std::move(contacts_after)), poses_(std::move(poses)) {}

  std::string name() const override { return "fake"; }
  std::vector<std::string> extra_columns() const override { return {"fake_step", "fake_v"}; }
  Pose2 start_pose() const override { return {1, 2, 0.5}; }
  ContactFlags contacts() const override {
    return steps_ == 0 ? ContactFlags{} : contacts_after_[steps_ - 1];
  }
  void step(const PlannerOutput& out, CycleRecord& at_end) override {
    stepped_with.push_back(out.limited);
    commands.push_back(at_end.command);
    placing_fl.push_back(out.legs[0].phase == Phase::kPlacing);
    ++steps_;
    at_end.t = 0.25 * steps_;
    at_end.pose = poses_[steps_ - 1];
    at_end.foot_world[3] = {10.0 * steps_, -1};
    at_end.extra = {static_cast<double>(steps_), out.limited.v};
  }
  void check_run(RunLog& log) const override {
    log.simulator_checks = {{"rows", static_cast<double>(log.rows.size())}};
    log.problems = {"a fake problem"};
  }

  std::vector<Twist> stepped_with;  // the limited twist of each step
  std::vector<Twist> commands;      // the record's command when it was stepped
  std::vector<bool> placing_fl;     // the planner's legs reached the simulator

 private:
  std::vector<ContactFlags> contacts_after_;
  std::vector<Pose2> poses_;
  int steps_ = 0;
};

TEST(RunLoop, ContactsGoToThePlannerAndTheOutputToTheSimulator) {
  FakePlanner planner;
  FakeSimulator sim({flags(true, false, false, true), flags(false, true, false, false),
                     flags(true, true, true, true), flags(false, false, false, false)},
                    {{3, -1, 0.25}, {4, -2, 0.5}, {5, -3, 0.75}, {6, -4, 1}});
  RunLoop loop(planner, sim);
  // before the first cycle: the simulator's start, at t = 0
  EXPECT_EQ(loop.last().t, 0.0);
  EXPECT_TRUE(same_pose(loop.last().pose, {1, 2, 0.5}));

  const CycleRecord& r1 = loop.step({0.2, 0.4});
  EXPECT_EQ(r1.command, (Twist{0.2, 0.4}));
  EXPECT_EQ(r1.out.limited, (Twist{0.1, 0.2}));  // the fake planner halves the command
  EXPECT_EQ(r1.t, 0.25);                         // the simulator's clock
  EXPECT_TRUE(same_pose(r1.pose, {3, -1, 0.25}));
  EXPECT_EQ(r1.foot_world[3], (Vec2{10, -1}));
  EXPECT_EQ(r1.extra, (std::vector<double>{1, 0.1}));

  loop.step({-0.6, 0.8});
  // the caller's sensor model instead of the simulator's {FR}
  loop.step({0, 0}, flags(false, true, true, false));
  const CycleRecord& r4 = loop.step({1, -1});
  EXPECT_EQ(r4.t, 1.0);
  EXPECT_TRUE(same_pose(r4.pose, {6, -4, 1}));
  EXPECT_EQ(r4.extra, (std::vector<double>{4, 0.5}));

  // the planner got: nothing before the first step, then what the simulator sensed at the end
  // of the step before, except where the caller gave the flags
  ASSERT_EQ(planner.inputs.size(), 4u);
  EXPECT_EQ(planner.inputs[0].contact, flags(false, false, false, false));
  EXPECT_EQ(planner.inputs[1].contact, flags(true, false, false, true));
  EXPECT_EQ(planner.inputs[2].contact, flags(false, true, true, false));
  EXPECT_EQ(planner.inputs[3].contact, flags(true, true, true, true));
  EXPECT_EQ(planner.inputs[1].command, (Twist{-0.6, 0.8}));
  // the simulator was stepped with the limited twist, after the command was recorded
  EXPECT_EQ(sim.stepped_with, (std::vector<Twist>{{0.1, 0.2}, {-0.3, 0.4}, {0, 0}, {0.5, -0.5}}));
  EXPECT_EQ(sim.commands, (std::vector<Twist>{{0.2, 0.4}, {-0.6, 0.8}, {0, 0}, {1, -1}}));
  EXPECT_EQ(sim.placing_fl, (std::vector<bool>{true, true, true, true}));
}

TEST(RunSimulation, RowsCarryThePoseAndTheExtraColumnsNamedAndInOrder) {
  // 0.09 s at 0.03 s: three cycles; the command steps at 0.05 s, so the third cycle (from
  // 0.06 s) has the second value
  Scenario s;
  s.name = "fake-steps";
  s.duration = 0.09;
  s.table = {{0, 0.2, 0.4}, {0.05, 0.2, 0.4}, {0.05, -0.6, 0.8}};
  FakePlanner planner;
  FakeSimulator sim(
      {flags(true, false, false, false), flags(false, false, true, false), ContactFlags{}},
      {{3, -1, 0.25}, {4, -2, 0.5}, {5, -3, 0.75}});
  std::vector<double> progress;
  const RunLog log =
      run_simulation(planner, sim, s, "fake-gait", [&](double f) { progress.push_back(f); });

  EXPECT_EQ(log.gait, "fake-gait");
  EXPECT_EQ(log.scenario, "fake-steps");
  EXPECT_EQ(log.simulator, "fake");
  EXPECT_EQ(log.robot.name, chariot3().name);
  EXPECT_EQ(log.extra_columns, (std::vector<std::string>{"fake_step", "fake_v"}));
  ASSERT_EQ(log.rows.size(), 3u);
  EXPECT_EQ(sim.commands, (std::vector<Twist>{{0.2, 0.4}, {0.2, 0.4}, {-0.6, 0.8}}));
  EXPECT_EQ(planner.inputs[1].contact, flags(true, false, false, false));
  EXPECT_EQ(planner.inputs[2].contact, flags(false, false, true, false));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(log.rows[k].t, 0.25 * (k + 1));
    EXPECT_TRUE(same_pose(log.rows[k].pose, {3.0 + k, -1.0 - k, 0.25 * (k + 1)}));
  }
  EXPECT_EQ(log.rows[2].extra, (std::vector<double>{3, -0.3}));
  // the simulator's checks of the whole run
  ASSERT_EQ(log.simulator_checks.size(), 1u);
  EXPECT_EQ(log.simulator_checks[0], (std::pair<std::string, double>{"rows", 3}));
  EXPECT_EQ(log.problems, (std::vector<std::string>{"a fake problem"}));
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back(), 1.0);

  // log.csv: the extra columns last in the header; each row starts with t, the command, the
  // limited twist and the pose, and ends with the extra values, then the planner's gait
  std::ostringstream csv;
  write_log_csv(csv, log);
  std::istringstream lines(csv.str());
  std::string header, row1, row2, row3;
  std::getline(lines, header);
  std::getline(lines, row1);
  std::getline(lines, row2);
  std::getline(lines, row3);
  const std::string tail = ",fake_step,fake_v,gait";
  ASSERT_GT(header.size(), tail.size());
  EXPECT_EQ(header.substr(header.size() - tail.size()), tail);
  EXPECT_EQ(row1.rfind("0.25,0.2,0.4,0.1,0.2,3,-1,0.25,placing,", 0), 0u) << row1;
  EXPECT_EQ(row3.rfind("0.75,-0.6,0.8,-0.3,0.4,5,-3,0.75,placing,", 0), 0u) << row3;
  EXPECT_EQ(row1.substr(row1.size() - 11), ",1,0.1,fake") << row1;
  EXPECT_EQ(row3.substr(row3.size() - 12), ",3,-0.3,fake") << row3;
}

}  // namespace
}  // namespace pedgait
