#include "pedgait/baselines/intermittent_trot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pedgait::baselines {

namespace {
constexpr long kNever = std::numeric_limits<long>::max() / 2;  // cycles: "long ago"

long cycles_of(double t, double dt) {
  return std::max(1L, static_cast<long>(std::ceil(t / dt - 1e-9)));
}
}  // namespace

void validate(const IntermittentTrotConfig& c) {
  validate(c.robot);
  alternating_pairs(c.robot, c.gait);
  if (!std::isfinite(c.stride) || c.stride <= 0) {
    throw ConfigError("stride", "must be a finite number > 0");
  }
  if (!std::isfinite(c.min_four_leg_time) || c.min_four_leg_time < 0) {
    throw ConfigError("min_four_leg_time", "must be a finite number >= 0");
  }
  const ReturnSpec& r = c.robot.ret;
  const double t_r =
      r.lift_height / r.lift_speed + c.stride / r.swing_speed + r.lift_height / r.place_speed;
  if (!std::isfinite(c.max_half_cycle) || c.max_half_cycle < t_r + c.min_four_leg_time) {
    throw ConfigError("max_half_cycle",
                      "must be finite and at least the return time plus min_four_leg_time");
  }
  if (!std::isfinite(c.max_foot_speed)) {
    throw ConfigError("max_foot_speed", "must be a finite number");
  }
}

IntermittentTrot::IntermittentTrot(const IntermittentTrotConfig& config) : config_(config) {
  validate(config_);
  config_.gait = alternating_pairs(config_.robot, config_.gait);
  for (int i = 0; i < config_.robot.leg_count(); ++i) sectors_[i] = Sector(config_.robot.legs[i]);
  const ReturnSpec& r = config_.robot.ret;
  t_r_ =
      r.lift_height / r.lift_speed + config_.stride / r.swing_speed + r.lift_height / r.place_speed;
  // the fastest foot at which the half cycle still holds the shortest four-leg phase
  r_cap_ = config_.max_foot_speed > 0 ? config_.max_foot_speed
                                      : config_.stride / (t_r_ + 2 * config_.min_four_leg_time);
  four_leg_cycles_ = config_.min_four_leg_time > 0
                         ? cycles_of(config_.min_four_leg_time, config_.robot.cycle_time)
                         : 0;
  reset();
}

void IntermittentTrot::reset() noexcept {
  for (int i = 0; i < config_.robot.leg_count(); ++i) {
    const Vec2 c = sectors_[i].reference_point();
    legs_[i] = BaselineLeg{Phase::kSupport, c, 0.0, c};
  }
  held_ = {};
  last_direction_ = {1, 0};
  next_pair_ = 0;
  since_lift_ = kNever;
  since_touchdown_ = kNever;
  half_cycle_ = 0;
}

// Just before a lift: take the command, fix the half cycle from it and lift the next pair.
// A zero command lifts nothing, and the next cycle decides again.
bool IntermittentTrot::decide(Twist command, PlannerOutput& out) noexcept {
  Twist u = command;
  const FootMotion m = foot_motion(u);
  double fastest = 0;  // [m/s] at the reference points
  for (const Sector& s : sectors_)
    fastest = std::max(fastest, foot_speed(m, u, s.reference_point()));
  if (fastest > r_cap_) {
    const double k = r_cap_ / fastest;
    u = {u.v * k, u.w * k};
    fastest = r_cap_;
  }
  held_ = u;
  if (fastest <= 0) {
    half_cycle_ = 0;
    return false;
  }
  last_direction_ = u;
  // the fastest foot moves S per stance: stance 2 T_h - T_r = S / r
  const double dt = config_.robot.cycle_time;
  const double t_h = std::clamp((config_.stride / fastest + t_r_) / 2,
                                t_r_ + config_.min_four_leg_time, config_.max_half_cycle);
  half_cycle_ = cycles_of(t_h, dt);
  const double stance = 2 * static_cast<double>(half_cycle_) * dt - t_r_;
  for (int i = 0; i < config_.robot.leg_count(); ++i) {
    if (config_.gait.group_of_leg[i] != next_pair_) continue;
    legs_[i].phase = Phase::kLifting;
    legs_[i].target = stance_landing_point(sectors_[i].reference_point(), u, stance);
    out.legs[i].events |= kEventLift;
  }
  next_pair_ = 1 - next_pair_;
  since_lift_ = 0;
  return true;
}

// The return of Fig. 6, event by event: lift at v_up, swing at v_r to the reachable landing
// point, put down at v_down; each foot places and touches down on its own.
void IntermittentTrot::advance_air(double dt, PlannerOutput& out) noexcept {
  const ReturnSpec& r = config_.robot.ret;
  for (int i = 0; i < config_.robot.leg_count(); ++i) {
    BaselineLeg& b = legs_[i];
    double tau = dt;
    for (int iter = 0; iter < 4 && tau > 0 && b.phase != Phase::kSupport; ++iter) {
      if (b.phase == Phase::kLifting) {
        const double need = (r.lift_height - b.z) / r.lift_speed;
        if (need > tau) {
          b.z += r.lift_speed * tau;
          tau = 0;
        } else {
          b.z = r.lift_height;
          b.phase = Phase::kSwinging;
          out.legs[i].events |= kEventSwing;
          tau -= need;
        }
      } else if (b.phase == Phase::kSwinging) {
        const Vec2 reach = nearest_point_in_sector(sectors_[i], b.target);
        const Vec2 d = reach - b.p;
        const double need = norm(d) / r.swing_speed;
        if (need > tau) {
          // a straight swing may cut through the inner arc of the fan: the foot slides along it
          b.p = nearest_point_in_sector(sectors_[i], b.p + d * (tau / need));
          tau = 0;
        } else {
          b.p = reach;
          b.phase = Phase::kPlacing;
          out.legs[i].events |= kEventPlace;
          tau -= need;
        }
      } else {
        const double need = b.z / r.place_speed;
        if (need > tau) {
          b.z -= r.place_speed * tau;
          tau = 0;
        } else {
          b.z = 0;
          b.phase = Phase::kSupport;
          out.legs[i].events |= kEventTouchdown;
        }
      }
    }
  }
}

Result IntermittentTrot::update(const PlannerInput& in, PlannerOutput& out) noexcept {
  // reject non-finite commands, keep the state as it is
  if (reject_non_finite(in, config_.robot, sectors_, legs_, last_direction_, out)) {
    return out.result;
  }
  Twist command = in.command;
  cap_twist(command, config_.robot.max_speed, config_.robot.max_yaw_rate);

  // the command is read only at a decision: all legs down, the half cycle over, and the
  // four-leg support phase at least min_four_leg_time long
  bool in_air = false;
  for (const BaselineLeg& b : legs_) in_air = in_air || b.phase != Phase::kSupport;
  const double dt = config_.robot.cycle_time;
  if (!in_air && since_lift_ >= half_cycle_ && since_touchdown_ >= four_leg_cycles_) {
    decide(command, out);
  }

  // stop at the edge under the held twist
  const EdgeStop stop = edge_stop(sectors_, legs_, config_.robot.leg_count(), held_, dt);
  const Twist ul{held_.v * stop.scale, held_.w * stop.scale};
  out.limited = ul;
  out.scale = stop.scale;
  out.limiting_leg = stop.leg;
  const bool below =
      std::abs(held_.v) < std::abs(command.v) || std::abs(held_.w) < std::abs(command.w);
  out.limit_reason = stop.scale < 1 ? LimitReason::kWorkspace
                     : below        ? LimitReason::kAbsoluteBound
                                    : LimitReason::kNone;

  // advance one cycle: support feet fixed in the world, returning feet along their rectangle
  for (BaselineLeg& b : legs_) {
    if (b.phase == Phase::kSupport) b.p = world_fixed_point_after(b.p, ul, dt);
  }
  advance_air(dt, out);

  // the clocks of the decision rule
  bool touchdown = false, still_in_air = false;
  out.returning_group = -1;
  for (int i = 0; i < config_.robot.leg_count(); ++i) {
    touchdown = touchdown || (out.legs[i].events & kEventTouchdown);
    if (legs_[i].phase != Phase::kSupport) {
      still_in_air = true;
      out.returning_group = config_.gait.group_of_leg[i];
    }
  }
  if (since_lift_ < kNever) ++since_lift_;
  if (touchdown && !still_in_air) {
    since_touchdown_ = 0;
  } else if (!still_in_air && since_touchdown_ < kNever) {
    ++since_touchdown_;
  }

  write_leg_outputs(config_.robot, sectors_, legs_, last_direction_, held_, out);
  out.result = Result::kOk;
  return out.result;
}

}  // namespace pedgait::baselines
