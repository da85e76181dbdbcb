// Planner::update and the phase machine of a return (Fig. 6; Table 2, rules 2 and 3).
#include <algorithm>
#include <cmath>
#include <limits>

#include "pedgait/planner.hpp"

namespace pedgait {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kReached = 1e-12;  // [m] a swing this close to its target has arrived
}  // namespace

Result Planner::update(const PlannerInput& in, PlannerOutput& out) noexcept {
  for (auto& leg : out.legs) leg.events = 0;
  out.limiting_leg = -1;

  // 1. read the command: reject non-finite values, keep the state as it is
  if (!std::isfinite(in.command.v) || !std::isfinite(in.command.w)) {
    out.result = Result::kNonFiniteCommand;
    out.limited = {};
    out.scale = 0;
    out.limit_reason = LimitReason::kNone;
    executed_ = {};  // the robot holds still in this cycle: a ramp starts again from rest
    write_outputs({}, out);
    return out.result;
  }
  // clamp to the robot's absolute bounds, scaling uniformly to keep the turning centre
  Twist u = in.command;
  double s_abs = 1.0;
  if (std::abs(u.v) > config_.robot.max_speed) s_abs = config_.robot.max_speed / std::abs(u.v);
  if (std::abs(u.w) > config_.robot.max_yaw_rate) {
    s_abs = std::min(s_abs, config_.robot.max_yaw_rate / std::abs(u.w));
  }
  u = {u.v * s_abs, u.w * s_abs};
  // a contact reported by the robot ends the placing phase before anything is planned, so that
  // the limiter of this cycle holds the foot like every other support foot (docs/algorithm.md,
  // "The guarantee in every mode")
  const bool landed = config_.touchdown_from_contact && touchdown_from_contact(in, out);
  const Twist wanted = u;
  if (config_.max_acceleration > 0 || config_.max_yaw_acceleration > 0) u = slew_command(u);
  const bool slewed = u.v != wanted.v || u.w != wanted.w;
  const bool commanded = u.v != 0 || u.w != 0;
  if (commanded) last_direction_ = u;

  // 2. trajectories, l, l_max and x_d for the command's direction
  update_geometry(u, commanded);

  // 3. velocity limitation -> u'
  double s = 1.0;
  Twist ul = u;
  const auto limit = [&] {
    int limiting = -1;
    s = commanded ? limit_scale(u, limiting) : 1.0;
    ul = {u.v * s, u.w * s};
    out.limited = ul;
    out.scale = s;
    out.limiting_leg = s < 1.0 ? limiting : -1;
    out.limit_reason = s < 1.0     ? LimitReason::kWorkspace
                       : slewed    ? LimitReason::kAcceleration
                       : s_abs < 1 ? LimitReason::kAbsoluteBound
                                   : LimitReason::kNone;
  };
  limit();

  // 4.-5. predictions at u' and the lift rule; a group put down early is followed at once by
  // the group first in line once it has touched down (eq. (7), Table 2 rule 4)
  // a foot that touched down from contact stands for the cycle at least: no lift in this one
  bool lifted = false;
  if (landed) {
    // the lift decision waits for the next cycle, when the new support is established
  } else if (commanded && returning_group_ < 0 && lift_pending_) {
    // the group first in line now (the command may have changed since the decision)
    std::array<int, kLegCount> order{};
    order_support_groups(order);
    lift_group(order[0], out);
    lifted = true;
  } else if (commanded && lift_condition(ul, s)) {
    lifted = apply_lift_rule(out);
  }
  lift_pending_ = lift_pending_ && returning_group_ >= 0;
  // the body moves on the remaining support legs in this cycle: the limit is theirs (eq. (19)),
  // no longer that of the legs just lifted
  if (lifted) limit();

  // 6. advance one cycle
  advance(config_.robot.cycle_time, ul, out);
  executed_ = ul;

  // 7. outputs
  write_outputs(ul, out);
  out.result = Result::kOk;
  return out.result;
}

// Touchdown from contact: a placing foot reported on the ground stands from the start of the
// cycle where it is (placing is vertical, so where it was put down). A report while lifting or
// swinging is not a touchdown: the foot is on its way up or across at lift height.
bool Planner::touchdown_from_contact(const PlannerInput& in, PlannerOutput& out) noexcept {
  bool any = false;
  for (int i = 0; i < kLegCount; ++i) {
    if (legs_[i].phase != Phase::kPlacing || !in.contact[i]) continue;
    legs_[i].phase = Phase::kSupport;
    legs_[i].z = 0;
    geo_[i].valid = false;
    out.legs[i].events |= kEventTouchdown;
    any = true;
  }
  if (returning_group_ >= 0 && group_on_ground(returning_group_)) returning_group_ = -1;
  return any;
}

void Planner::lift_group(int group, PlannerOutput& out) noexcept {
  returning_group_ = group;
  lift_pending_ = false;
  for (int i = 0; i < kLegCount; ++i) {
    if (config_.gait.group_of_leg[i] != group) continue;
    legs_[i].phase = Phase::kLifting;
    legs_[i].z = 0;
    legs_[i].swing_factor = 1.0;
    geo_[i].valid = false;
    out.legs[i].events |= kEventLift;
  }
}

bool Planner::apply_lift_rule(PlannerOutput& out) noexcept {
  std::array<int, kLegCount> order{};
  order_support_groups(order);
  if (returning_group_ < 0) {
    // all legs in support: group 1 (the one holding the smallest t_m) lifts
    lift_group(order[0], out);
    return true;
  }
  // a group is returning: it is put down where it is first, then group 1 lifts
  lift_pending_ = true;
  for (int i = 0; i < kLegCount; ++i) {
    if (config_.gait.group_of_leg[i] != returning_group_) continue;
    if (legs_[i].phase == Phase::kLifting || legs_[i].phase == Phase::kSwinging) {
      legs_[i].phase = Phase::kPlacing;
      out.legs[i].events |= kEventForcedPlacing;
    }
  }
  return false;
}

// Lifting -> swinging together; eq. (14): the leg with the longer way swings at v_r, the
// others at C_rt v_r with C_rt = l_r / l_r,max, so that they arrive together.
void Planner::start_swing(int group, PlannerOutput& out) noexcept {
  double longest = 0;
  for (int i = 0; i < kLegCount; ++i) {
    if (config_.gait.group_of_leg[i] == group && legs_[i].phase == Phase::kLifting) {
      longest = std::max(longest, norm(geo_[i].target - legs_[i].p));
    }
  }
  for (int i = 0; i < kLegCount; ++i) {
    if (config_.gait.group_of_leg[i] != group || legs_[i].phase != Phase::kLifting) continue;
    legs_[i].phase = Phase::kSwinging;
    legs_[i].z = config_.robot.ret.lift_height;
    legs_[i].swing_factor = longest > 0 ? norm(geo_[i].target - legs_[i].p) / longest : 1.0;
    out.legs[i].events |= kEventSwing;
  }
  swing_elapsed_ = 0;
}

void Planner::advance(double dt, Twist u, PlannerOutput& out) noexcept {
  const ReturnSpec& r = config_.robot.ret;
  const bool contact_mode = config_.touchdown_from_contact;
  const double floor_z = contact_mode ? -config_.touchdown_depth : 0.0;
  // time within the cycle from which each foot stands on the ground (-1: in the air)
  std::array<double, kLegCount> since{};
  for (int i = 0; i < kLegCount; ++i) since[i] = legs_[i].phase == Phase::kSupport ? 0.0 : -1.0;

  const int g = returning_group_;
  double tau = 0;
  for (int iter = 0; g >= 0 && tau < dt && iter < 16; ++iter) {
    // time to the next event of the group's feet in the air: a phase ends, or the swing reaches
    // its time bound
    double step = dt - tau;
    bool swinging = false;
    for (int i = 0; i < kLegCount; ++i) {
      swinging =
          swinging || (config_.gait.group_of_leg[i] == g && legs_[i].phase == Phase::kSwinging);
    }
    if (swinging) step = std::min(step, std::max(0.0, swing_bound_ - swing_elapsed_));
    for (int i = 0; i < kLegCount; ++i) {
      if (config_.gait.group_of_leg[i] != g) continue;
      const LegState& leg = legs_[i];
      double e = kInf;
      if (leg.phase == Phase::kLifting) {
        e = (r.lift_height - leg.z) / r.lift_speed;
      } else if (leg.phase == Phase::kSwinging) {
        const double dist = norm(geo_[i].target - leg.p);
        const double speed = leg.swing_factor * r.swing_speed;
        e = dist <= kReached ? 0.0 : (speed > 0 ? dist / speed : kInf);
      } else if (leg.phase == Phase::kPlacing) {
        e = (leg.z - floor_z) / r.place_speed;
      }
      step = std::min(step, std::max(0.0, e));
    }
    // move the feet in the air along their rectangle (Fig. 6)
    bool reached_target = false;
    for (int i = 0; i < kLegCount; ++i) {
      if (config_.gait.group_of_leg[i] != g) continue;
      LegState& leg = legs_[i];
      if (leg.phase == Phase::kLifting) {
        leg.z = std::min(r.lift_height, leg.z + r.lift_speed * step);
      } else if (leg.phase == Phase::kSwinging) {
        const Vec2 d = geo_[i].target - leg.p;
        const double dist = norm(d);
        const double move = leg.swing_factor * r.swing_speed * step;
        if (move >= dist - kReached) {
          leg.p = geo_[i].target;
          reached_target = true;
        } else {
          // straight toward x_d, kept inside the sector (its inner arc makes it non-convex), so
          // that a foot put down short of its target still lands in its workspace
          leg.p = sectors_[i].clamp(leg.p + d * (move / dist));
        }
      } else if (leg.phase == Phase::kPlacing) {
        leg.z = std::max(floor_z, leg.z - r.place_speed * step);
      }
    }
    tau = std::min(dt, tau + step);
    if (swinging) swing_elapsed_ += step;
    // transitions at the event: lifting -> swinging together (Table 2, rule 2)
    bool lifted = false;
    for (int i = 0; i < kLegCount; ++i) {
      if (config_.gait.group_of_leg[i] == g && legs_[i].phase == Phase::kLifting &&
          legs_[i].z >= r.lift_height - kReached) {
        lifted = true;
      }
    }
    if (lifted) start_swing(g, out);
    // swinging -> placing together when the first foot reaches its target [convention]
    for (int i = 0; i < kLegCount && reached_target; ++i) {
      if (config_.gait.group_of_leg[i] == g && legs_[i].phase == Phase::kSwinging) {
        legs_[i].phase = Phase::kPlacing;
        out.legs[i].events |= kEventPlace;
      }
    }
    // a swing still short of its target at its time bound ends where it is: the target moved
    // with the command, and a foot that chases it could stay in the air for ever
    const bool timed_out = swinging && !reached_target && swing_elapsed_ >= swing_bound_ - 1e-12;
    for (int i = 0; i < kLegCount && timed_out; ++i) {
      if (config_.gait.group_of_leg[i] == g && legs_[i].phase == Phase::kSwinging) {
        legs_[i].phase = Phase::kPlacing;
        out.legs[i].events |= kEventSwingTimeout;
      }
    }
    // placing -> support: each foot's own touchdown
    for (int i = 0; i < kLegCount; ++i) {
      LegState& leg = legs_[i];
      if (config_.gait.group_of_leg[i] != g || leg.phase != Phase::kPlacing) continue;
      if (leg.z <= floor_z + kReached) {
        if (contact_mode) out.legs[i].events |= kEventTouchdownNoContact;
        leg.phase = Phase::kSupport;
        leg.z = 0;
        since[i] = tau;
        out.legs[i].events |= kEventTouchdown;
      }
    }
    if (group_on_ground(g)) {
      returning_group_ = -1;
      break;
    }
  }

  // support feet stay fixed in the world: exact rigid motion of the body (algorithm.md §6 step 6).
  // A foot that stood all cycle moved along its own trajectory, so l grows by the distance
  // and l_max stays; one that touched down needs its trajectory anew.
  for (int i = 0; i < kLegCount; ++i) {
    if (legs_[i].phase != Phase::kSupport) continue;
    if (since[i] == 0.0 && geo_[i].valid) {
      geo_[i].traj.l += foot_speed(motion_, u, legs_[i].p) * dt;
    } else {
      geo_[i].valid = false;
    }
    legs_[i].p = world_fixed_point_after(legs_[i].p, u, dt - since[i]);
  }
}

void Planner::write_outputs(Twist u_lim, PlannerOutput& out) noexcept {
  out.returning_group = returning_group_;
  for (int i = 0; i < kLegCount; ++i) {
    const LegState& leg = legs_[i];
    LegOutput& o = out.legs[i];
    o.phase = leg.phase;
    o.foot = {leg.p.x, leg.p.y, leg.z};
    o.swing_speed_factor = leg.swing_factor;
    o.target_landing_point = geo_[i].target;
    if (leg.phase == Phase::kSupport) {
      // the trajectory at the end of the cycle also serves the next cycle in the same direction
      LegGeometry& geo = geo_[i];
      if (!geo.valid) geo.traj = instantaneous_trajectory(sectors_[i], motion_, leg.p);
      geo.valid = true;
      const double rate = foot_speed(motion_, u_lim, leg.p);
      const double rem = remaining(i);
      o.l = geo.traj.l;
      o.l_max = geo.traj.l_max;
      o.normalized_position = !geo.traj.inside                         ? 1.0
                              : geo.traj.bounded && geo.traj.l_max > 0 ? geo.traj.l / geo.traj.l_max
                                                                       : 0.0;
      o.time_to_limit =
          rem <= 1e-12 && rate > 0 ? 0.0 : (rate > 0 && rem < kInf ? rem / rate : kInf);
    } else {
      o.l = o.l_max = 0;
      o.normalized_position = 0;
      o.time_to_limit = kInf;
    }
    const IkResult ik = leg_inverse_kinematics(config_.robot, i, o.foot);
    o.joints = ik.q;
    o.joints_reachable = ik.reachable;
  }
}

}  // namespace pedgait
