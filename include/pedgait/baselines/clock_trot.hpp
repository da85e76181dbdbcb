// Fixed-period trots driven by a phase clock: the simple trot of the paper (algorithm.md §8) and
// the scheme of common open-source quadruped controllers (fixed stance and swing times, landing
// point from Raibert's rule, static caps on speed and yaw rate).
#pragma once

#include <array>
#include <string>

#include "pedgait/baselines/baseline_geometry.hpp"
#include "pedgait/gait.hpp"
#include "pedgait/gait_planner.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait::baselines {

// Default parameters, chosen by the sweep of docs/baselines.md (`pedgait bench-gaits --sweep`).
inline constexpr double kSimpleTrotPeriod = 2.8;   // [s]
inline constexpr double kFixedPeriodStance = 1.5;  // [s]
inline constexpr double kFixedPeriodSwing = 1.5;   // [s]

struct ClockTrotConfig {
  Robot robot;
  // the two groups that alternate; unset (no legs): the robot's trot or tripod
  // (alternating_pairs)
  GaitSpec gait;
  std::string name = "fixed-period";
  // each diagonal pair (A = {FL, HR}, B = {FR, HL}) lifts once per period T = stance + swing;
  // B half a period after A; both are rounded to whole planner cycles (T to an even number)
  double stance_time = kFixedPeriodStance;  // T_st: touchdown to lift-off [s]
  double swing_time =
      kFixedPeriodSwing;      // T_sw: lift-off to touchdown [s]; T_up + T_down <= T_sw <= T_st
  double max_speed = 0.3;     // static cap on |v| [m/s]
  double max_yaw_rate = 0.3;  // static cap on |w| [rad/s]
  // true: the landing point follows the command every cycle (fixed-period); false: it is fixed
  // at lift-off from the command of that cycle (simple trot)
  bool retarget_every_cycle = true;
};

// Throws ConfigError naming the field.
void validate(const ClockTrotConfig& config);

// The caps that a designer of a clock gait would derive for the robot: the largest |v| and |w|
// for which a stance centred on the reference points fits the workspace and the swing fits its
// time (stance_fit_scale), within the robot's absolute bounds.
Twist derived_caps(const Robot& robot, double stance_time, double swing_time);

// Simple trot (algorithm.md §8): duty factor 0.5 with the given period, landing point fixed at
// lift-off, a static cap on |v| only (|w| is bounded only by the robot).
ClockTrotConfig simple_trot_config(const Robot& robot, double period = kSimpleTrotPeriod);
// Fixed-period open-source scheme: the given stance and swing times, landing point recomputed
// every cycle, static caps on |v| and |w|.
ClockTrotConfig fixed_period_config(const Robot& robot, double stance_time = kFixedPeriodStance,
                                    double swing_time = kFixedPeriodSwing);

class ClockTrot final : public GaitPlanner {
 public:
  explicit ClockTrot(const ClockTrotConfig& config);

  Result update(const PlannerInput& in, PlannerOutput& out) noexcept override;
  void reset() noexcept override;
  const Robot& robot() const noexcept override { return config_.robot; }
  double cycle_time() const noexcept override { return config_.robot.cycle_time; }
  std::string_view gait_name() const noexcept override { return config_.name; }
  const ClockTrotConfig& config() const noexcept { return config_; }
  // the clock in planner cycles: period, half period (lift to lift), air time
  long period_cycles() const noexcept { return 2 * half_cycles_; }
  long air_cycles() const noexcept { return air_cycles_; }

 private:
  Vec2 landing_point(int leg, Twist u) const noexcept;
  void advance_air_leg(int leg, Twist u, PlannerOutput& out) noexcept;

  ClockTrotConfig config_;
  LegArray<Sector> sectors_;
  LegArray<BaselineLeg> legs_;
  LegArray<long> lift_cycle_{};  // cycle of the last lift-off per leg
  long cycle_ = 0;                            // planner cycles since reset
  long half_cycles_ = 1, air_cycles_ = 1;
  double stance_ = 0, air_ = 0;  // the rounded times [s]
  Twist last_direction_{1, 0};   // last non-zero capped command
};

}  // namespace pedgait::baselines
