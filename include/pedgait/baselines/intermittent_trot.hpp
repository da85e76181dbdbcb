// The intermittent trot (Yoneda, Iiyama, Hirose, JRSJ 14(6), 1996; algorithm.md §8): the diagonal
// pairs return one after the other with a four-leg support phase between their returns, and a new
// command is taken only just before a pair lifts; the body keeps that twist until the next lift.
#pragma once

#include <array>

#include "pedgait/baselines/baseline_geometry.hpp"
#include "pedgait/gait.hpp"
#include "pedgait/gait_planner.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait::baselines {

// Default stride, chosen by the sweep of docs/baselines.md (`pedgait bench-gaits --sweep`).
inline constexpr double kIntermittentStride = 0.45;  // [m]

struct IntermittentTrotConfig {
  Robot robot;
  // the two groups that alternate; unset (no legs): the robot's trot or tripod
  // (alternating_pairs)
  GaitSpec gait;
  // nominal stroke S of the fastest support foot per stance [m]; with the nominal return time
  // T_r = T_up + S / v_r + T_down it fixes the half cycle T_h = (S / r + T_r) / 2 at foot speed r
  double stride = kIntermittentStride;
  double min_four_leg_time = 0.06;  // shortest four-leg support phase [s] (default T_cr)
  double max_half_cycle = 4.0;      // longest time from one lift to the next [s]
  // static cap on the fastest foot's speed at the reference points [m/s]; <= 0: the largest for
  // which T_h >= T_r + min_four_leg_time, S / (T_r + 2 min_four_leg_time)
  double max_foot_speed = 0;
};

// Throws ConfigError naming the field.
void validate(const IntermittentTrotConfig& config);

class IntermittentTrot final : public GaitPlanner {
 public:
  explicit IntermittentTrot(const IntermittentTrotConfig& config);

  Result update(const PlannerInput& in, PlannerOutput& out) noexcept override;
  void reset() noexcept override;
  const Robot& robot() const noexcept override { return config_.robot; }
  double cycle_time() const noexcept override { return config_.robot.cycle_time; }
  std::string_view gait_name() const noexcept override { return "intermittent-trot"; }
  const IntermittentTrotConfig& config() const noexcept { return config_; }
  double return_time() const noexcept { return t_r_; }       // nominal T_r [s]
  double max_foot_speed() const noexcept { return r_cap_; }  // the cap in use [m/s]
  Twist held_command() const noexcept { return held_; }      // twist taken at the last lift

 private:
  bool decide(Twist command, PlannerOutput& out) noexcept;
  void advance_air(double dt, PlannerOutput& out) noexcept;

  IntermittentTrotConfig config_;
  LegArray<Sector> sectors_;
  LegArray<BaselineLeg> legs_;
  Twist held_;                  // the twist taken just before the last lift
  Twist last_direction_{1, 0};  // last non-zero held twist
  int next_pair_ = 0;           // the pair that lifts next
  long since_lift_ = 0;         // cycles since the last lift
  long since_touchdown_ = 0;    // cycles since the last pair touched down
  long half_cycle_ = 0;         // cycles from the last lift to the next decision
  long four_leg_cycles_ = 0;    // shortest four-leg support phase [cycles]
  double t_r_ = 0, r_cap_ = 0;  // T_r [s], cap on the fastest foot speed [m/s]
};

}  // namespace pedgait::baselines
