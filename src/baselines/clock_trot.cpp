#include "pedgait/baselines/clock_trot.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace pedgait::baselines {

namespace {
constexpr double kTimeTol = 1e-9;  // [s] phase boundaries this close count as reached

}  // namespace

void validate(const ClockTrotConfig& c) {
  validate(c.robot);
  alternating_pairs(c.robot, c.gait);
  const double t_up = c.robot.ret.lift_height / c.robot.ret.lift_speed;
  const double t_down = c.robot.ret.lift_height / c.robot.ret.place_speed;
  if (!std::isfinite(c.swing_time) || c.swing_time < t_up + t_down) {
    throw ConfigError("swing_time", "must be finite and at least T_up + T_down");
  }
  if (!std::isfinite(c.stance_time) || c.stance_time < c.swing_time) {
    throw ConfigError("stance_time", "must be finite and at least swing_time (duty factor >= 0.5)");
  }
  if (!std::isfinite(c.max_speed) || c.max_speed < 0) {
    throw ConfigError("max_speed", "must be a finite number >= 0");
  }
  if (!std::isfinite(c.max_yaw_rate) || c.max_yaw_rate < 0) {
    throw ConfigError("max_yaw_rate", "must be a finite number >= 0");
  }
}

Twist derived_caps(const Robot& robot, double stance_time, double swing_time) {
  const double t_horizontal = swing_time - robot.ret.lift_height / robot.ret.lift_speed -
                              robot.ret.lift_height / robot.ret.place_speed;
  const double horizontal = std::max(t_horizontal, 1e-9);
  return {stance_fit_scale(robot, {1, 0}, stance_time, horizontal, robot.max_speed),
          stance_fit_scale(robot, {0, 1}, stance_time, horizontal, robot.max_yaw_rate)};
}

ClockTrotConfig simple_trot_config(const Robot& robot, double period) {
  ClockTrotConfig c;
  c.robot = robot;
  c.name = "simple-trot";
  c.stance_time = c.swing_time = period / 2;
  c.max_speed = derived_caps(robot, c.stance_time, c.swing_time).v;
  c.max_yaw_rate = robot.max_yaw_rate;
  c.retarget_every_cycle = false;
  return c;
}

ClockTrotConfig fixed_period_config(const Robot& robot, double stance_time, double swing_time) {
  ClockTrotConfig c;
  c.robot = robot;
  c.name = "fixed-period";
  c.stance_time = stance_time;
  c.swing_time = swing_time;
  const Twist caps = derived_caps(robot, stance_time, swing_time);
  c.max_speed = caps.v;
  c.max_yaw_rate = caps.w;
  c.retarget_every_cycle = true;
  return c;
}

ClockTrot::ClockTrot(const ClockTrotConfig& config) : config_(config) {
  validate(config_);
  config_.gait = alternating_pairs(config_.robot, config_.gait);
  for (int i = 0; i < config_.robot.leg_count(); ++i) sectors_[i] = Sector(config_.robot.legs[i]);
  // the clock in whole cycles: half a period between lifts, the air time within it
  const double dt = config_.robot.cycle_time;
  half_cycles_ = std::max(1L, std::lround((config_.stance_time + config_.swing_time) / (2 * dt)));
  air_cycles_ = std::clamp(std::lround(config_.swing_time / dt), 1L, half_cycles_);
  air_ = static_cast<double>(air_cycles_) * dt;
  stance_ = static_cast<double>(2 * half_cycles_ - air_cycles_) * dt;
  reset();
}

void ClockTrot::reset() noexcept {
  for (int i = 0; i < config_.robot.leg_count(); ++i) {
    const Vec2 c = sectors_[i].reference_point();
    legs_[i] = BaselineLeg{Phase::kSupport, c, 0.0, c};
    lift_cycle_[i] = -1;
  }
  cycle_ = 0;
  last_direction_ = {1, 0};
}

// Raibert's rule: land where the body's motion brings the foot to c in half the stance
Vec2 ClockTrot::landing_point(int leg, Twist u) const noexcept {
  return stance_landing_point(sectors_[leg].reference_point(), u, stance_);
}

// The rectangle of a return in fixed time (Fig. 6): lift at v_up, swing at v_r toward the
// reachable landing point, put down at v_down so that the foot touches down at the air time.
void ClockTrot::advance_air_leg(int leg, Twist u, PlannerOutput& out) noexcept {
  const ReturnSpec& r = config_.robot.ret;
  const double dt = config_.robot.cycle_time;
  BaselineLeg& b = legs_[leg];
  if (config_.retarget_every_cycle) b.target = landing_point(leg, u);
  const double tau0 = static_cast<double>(cycle_ - lift_cycle_[leg]) * dt;
  const double tau1 = tau0 + dt;
  const double t_up = r.lift_height / r.lift_speed;
  const double swing_end = air_ - r.lift_height / r.place_speed;
  // horizontal motion only within the swing window [T_up, T_sw - T_down]
  const double moving = std::max(0.0, std::min(tau1, swing_end) - std::max(tau0, t_up));
  const Vec2 reach = nearest_point_in_sector(sectors_[leg], b.target);
  const Vec2 d = reach - b.p;
  const double dist = norm(d);
  const double step = r.swing_speed * moving;
  // a straight swing may cut through the inner arc of the fan: the foot slides along it
  b.p = step >= dist ? reach : nearest_point_in_sector(sectors_[leg], b.p + d * (step / dist));
  b.z = std::clamp(std::min({r.lift_speed * tau1, r.lift_height, r.place_speed * (air_ - tau1)}),
                   0.0, r.lift_height);
  // phase at the end of the cycle
  const Phase before = b.phase;
  if (tau1 >= air_ - kTimeTol) {
    b.phase = Phase::kSupport;
    b.z = 0;
    out.legs[leg].events |= kEventTouchdown;
  } else if (tau1 >= swing_end - kTimeTol) {
    b.phase = Phase::kPlacing;
  } else if (tau1 >= t_up - kTimeTol) {
    b.phase = Phase::kSwinging;
  }
  if (before == Phase::kLifting && b.phase != Phase::kLifting) out.legs[leg].events |= kEventSwing;
  if (before != Phase::kPlacing && (b.phase == Phase::kPlacing || b.phase == Phase::kSupport)) {
    out.legs[leg].events |= kEventPlace;
  }
}

Result ClockTrot::update(const PlannerInput& in, PlannerOutput& out) noexcept {
  // read the command every cycle: reject non-finite values, keep the state as it is
  if (reject_non_finite(in, config_.robot, sectors_, legs_, last_direction_, out)) {
    return out.result;
  }
  // the robot's absolute bounds, then the static caps, each scaling uniformly
  Twist u = in.command;
  const double s_abs = cap_twist(u, config_.robot.max_speed, config_.robot.max_yaw_rate);
  const double s_cap = cap_twist(u, config_.max_speed, config_.max_yaw_rate);
  if (u.v != 0 || u.w != 0) last_direction_ = u;

  // the phase clock: a pair lifts every half period, alternately A and B, whatever the command
  if (cycle_ % half_cycles_ == 0) {
    const int pair = static_cast<int>((cycle_ / half_cycles_) % 2);
    for (int i = 0; i < config_.robot.leg_count(); ++i) {
      if (config_.gait.group_of_leg[i] != pair || legs_[i].phase != Phase::kSupport) continue;
      legs_[i].phase = Phase::kLifting;
      legs_[i].target = landing_point(i, u);
      lift_cycle_[i] = cycle_;
      out.legs[i].events |= kEventLift;
    }
  }

  // stop at the edge: the body moves only as far as the support feet can go
  const double dt = config_.robot.cycle_time;
  const EdgeStop stop = edge_stop(sectors_, legs_, config_.robot.leg_count(), u, dt);
  const Twist ul{u.v * stop.scale, u.w * stop.scale};
  out.limited = ul;
  out.scale = s_cap * stop.scale;
  out.limiting_leg = stop.leg;
  out.limit_reason = stop.scale < 1             ? LimitReason::kWorkspace
                     : (s_cap < 1 || s_abs < 1) ? LimitReason::kAbsoluteBound
                                                : LimitReason::kNone;

  // advance one cycle: support feet fixed in the world, the others along their return
  for (int i = 0; i < config_.robot.leg_count(); ++i) {
    if (legs_[i].phase == Phase::kSupport) {
      legs_[i].p = world_fixed_point_after(legs_[i].p, ul, dt);
      legs_[i].target = landing_point(i, u);
    } else {
      advance_air_leg(i, u, out);
    }
  }
  ++cycle_;

  write_leg_outputs(config_.robot, sectors_, legs_, last_direction_, u, out);
  out.returning_group = -1;
  for (int i = 0; i < config_.robot.leg_count(); ++i) {
    if (legs_[i].phase != Phase::kSupport) out.returning_group = config_.gait.group_of_leg[i];
  }
  out.result = Result::kOk;
  return out.result;
}

}  // namespace pedgait::baselines
