// Planner::update, one cycle (algorithm.md §6): command, geometry, velocity limitation,
// predictions and lift rule, phase transitions, advance, outputs.
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "pedgait/planner.hpp"

namespace pedgait {

namespace {
// a turn of the feet's direction of motion by more than 0.03 rad restarts the clock of the free
// gait's put-down (about a centimetre at the end of a half stroke): its cosine squared, cos(0.03)²
constexpr double kCosTurnedSquared = 0x1.ff8a1211df09ep-1;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

// ---- geometry of the cycle (algorithm.md §6 step 2)

// The improved rules hedge the landings for a while after the direction changes (rule 3,
// algorithm.md §15). The fraction of the way toward c_i: hedge_fraction with one leg in the air
// at a time (creep, wave), hedge_fraction_by_turns with groups in the air by turns (trot, pace,
// tripod) and in the free gait, whose returns at speed are pairs: their strides are long.
double Planner::hedge_fraction() const noexcept {
  if (cfg().rules != PlannerRules::kImproved || hedge_left_ <= 0) return 0.0;
  return returns_by_turns() ? cfg().hedge_fraction_by_turns : cfg().hedge_fraction;
}

// Groups in the air by turns (the while-returning limiter: trot, pace, tripod) or the free gait,
// whose returns at speed are pairs; not one leg after another (creep, wave).
bool Planner::returns_by_turns() const noexcept {
  return gait_.free || gait_.limiter == LimiterPolicy::kWhileReturning;
}

// The hedge at a slow command of the free gait and of the gaits with the while-returning limiter
// (trot, pace, tripod; algorithm.md §16, "Slow commands"; creep's stops did not change with it,
// and the gaits of one leg at a time are left out): a command under
// which the feet barely move says little about the direction of the next, and a foot landed at
// the entry of its trajectory for it may stand at the exit of the next one. So the slower the
// fastest foot moves at its c_i, the nearer c_i the landings: 1 - speed / slow_hedge_speed, which
// reaches c_i itself (a fraction of 1) as the command goes to zero, where no command lands there.
double Planner::slow_hedge(const FootMotion& m, Twist u) const noexcept {
  const double slow = cfg().slow_hedge_speed;
  if (!returns_by_turns() || cfg().rules != PlannerRules::kImproved || slow <= 0) return 0.0;
  double fastest = 0;
  for (int i = 0; i < n_; ++i) {
    fastest = std::max(fastest, foot_speed(m, u, model_->sector(i).reference_point()));
  }
  return std::clamp(1.0 - fastest / slow, 0.0, 1.0);
}

namespace {

// A change of direction for rule 3: another kind of motion or sense, or a turning centre that
// moved by more than a micrometre per metre of its distance. The ulps by which a command wanders
// when it is scaled (a ramp toward zero, or a command ramped under acceleration bounds from the
// last cycle's limited twist) are no change; the memo of trajectories, which needs the same bits,
// compares exactly.
// The same motion, bit for bit (the memo of trajectories and the support feet's trajectories hold).
bool same_motion(const FootMotion& a, const FootMotion& b) noexcept {
  return a.moving == b.moving && a.turning == b.turning && a.centre == b.centre &&
         a.angular_dir == b.angular_dir && a.line_dir == b.line_dir;
}

// The direction in which a foot at p moves under m (not of unit length).
Vec2 foot_direction(const FootMotion& m, Vec2 p) noexcept {
  if (!m.turning) return m.line_dir;
  const Vec2 r = p - m.centre;
  return Vec2{-r.y, r.x} * m.angular_dir;
}

bool direction_changed(const FootMotion& a, const FootMotion& b) noexcept {
  if (a.moving != b.moving || a.turning != b.turning) return true;
  if (!a.moving) return false;
  if (!a.turning) return a.line_dir != b.line_dir;
  if (a.angular_dir != b.angular_dir) return true;
  return std::abs(a.centre.y - b.centre.y) > 1e-6 * std::max(1.0, std::abs(b.centre.y));
}

}  // namespace

// The direction of motion of some leg's reference point c_i turned by more than 0.03 rad from
// `before` to `now` (a motion at rest has no direction: no turn). Only a change of direction for
// rule 3 (direction_changed) can be one.
bool Planner::turned(const FootMotion& before, const FootMotion& now) const noexcept {
  if (!before.moving || !now.moving) return false;
  for (int i = 0; i < n_; ++i) {
    const Vec2 c = model_->sector(i).reference_point();
    const Vec2 a = foot_direction(before, c), b = foot_direction(now, c);
    const double along = dot(a, b);
    if (along <= 0 || along * along < kCosTurnedSquared * squared_norm(a) * squared_norm(b)) {
      return true;
    }
  }
  return false;
}

void Planner::update_geometry(Twist u, bool commanded) noexcept {
  const FootMotion m = foot_motion(commanded ? u : last_direction_);
  const bool same = has_geometry_ && same_motion(m, motion_);
  const bool changed = commanded && direction_changed(m, motion_);
  if (changed) {
    hedge_left_ = cfg().hedge_window;
  } else {
    hedge_left_ = std::max(0.0, hedge_left_ - cfg().robot.cycle_time);
  }
  // the clock of the free gait's put-down (PlannerState::since_turn)
  since_turn_ = changed && turned(motion_, m)
                    ? 0.0
                    : std::min(PlannerState::kTurnClockMax, since_turn_ + cfg().robot.cycle_time);
  // a foot put down short on purpose was put down for the direction before (lift_placing_again)
  if (since_turn_ == 0) {
    for (int i = 0; i < n_; ++i) legs_[i].put_down_short = false;
  }
  motion_ = m;
  if (!same) forget_trajectories();
  const double hedge = commanded ? std::max(hedge_fraction(), slow_hedge(m, u)) : 0.0;
  // x_d depends only on the direction of motion and on the hedge: recompute when either changes
  // (algorithm.md §2.1, §15; the hedge also changes with the gait in force)
  if (!same || !has_targets_ || commanded != targets_commanded_ || hedge != targets_hedge_) {
    for (int i = 0; i < n_; ++i) {
      const Sector& sector = model_->sector(i);
      geo_[i].target = !commanded  ? sector.reference_point()
                       : hedge > 0 ? hedged_landing_point(sector, m, hedge)
                                   : target_landing_point(sector, m);
    }
    has_targets_ = true;
    targets_commanded_ = commanded;
    targets_hedge_ = hedge;
  }
  // trajectories of the support feet; those of the last cycle's end still hold for the same
  // direction
  for (int i = 0; i < n_; ++i) {
    if (legs_[i].phase != Phase::kSupport) continue;
    if (!same || !geo_[i].valid) {
      geo_[i].traj = trajectory_at(i, legs_[i].p);
      geo_[i].valid = true;
    }
    geo_[i].rate = commanded ? foot_speed(m, u, legs_[i].p) : 0.0;
  }
  has_geometry_ = true;
}

const Trajectory& Planner::trajectory_at(int leg, Vec2 p) const noexcept {
  const auto x = std::bit_cast<std::uint64_t>(p.x), y = std::bit_cast<std::uint64_t>(p.y);
  auto& mine = remembered_[leg];
  for (int k = 0; k < remembered_count_[leg]; ++k) {
    if (mine[k].x == x && mine[k].y == y) return mine[k].traj;
  }
  const int k = remembered_next_[leg];
  remembered_next_[leg] = static_cast<std::uint8_t>((k + 1) % kRemembered);
  if (remembered_count_[leg] < kRemembered) ++remembered_count_[leg];
  mine[k] = {x, y, instantaneous_trajectory(model_->sector(leg), motion_, p)};
  return mine[k].traj;
}

void Planner::forget_trajectories() noexcept {
  remembered_count_.fill(0);
  remembered_next_.fill(0);
}

Result Planner::update(const PlannerInput& in, PlannerOutput& out) noexcept {
  for (auto& leg : out.legs) leg.events = 0;
  out.limiting_leg = -1;
  out.lift_trigger = -1;
  out.lift_reason = LiftReason::kNone;
  out.gait_changed = false;
  out.leg_count = n_;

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
  const double v_max = cfg().robot.max_speed, w_max = cfg().robot.max_yaw_rate;
  double s_abs = 1.0;
  if (std::abs(u.v) > v_max) s_abs = v_max / std::abs(u.v);
  if (std::abs(u.w) > w_max) s_abs = std::min(s_abs, w_max / std::abs(u.w));
  // (bound / |x|) * x may round one ulp beyond the bound: the component that set s_abs is put on
  // it exactly, so that u' never exceeds the bounds and the state it leaves is one set_state takes
  u = {std::clamp(u.v * s_abs, -v_max, v_max), std::clamp(u.w * s_abs, -w_max, w_max)};
  // a contact reported by the robot ends the placing phase before anything is planned, so that
  // the limiter of this cycle holds the foot like every other support foot (docs/algorithm.md,
  // "The guarantee in every mode")
  const bool landed = cfg().touchdown_from_contact && touchdown_from_contact(in, out);
  // a requested gait takes over once no leg is in the air (algorithm.md §14)
  if (gait_pending_ && returning_ == 0) out.gait_changed = apply_pending_gait();
  const Twist wanted = u;
  if (cfg().max_acceleration > 0 || cfg().max_yaw_acceleration > 0) u = slew_command(u);
  const bool slewed = u.v != wanted.v || u.w != wanted.w;
  const bool commanded = u.v != 0 || u.w != 0;
  if (commanded) last_direction_ = u;

  // 2. trajectories, l, l_max and x_d for the command's direction
  update_geometry(u, commanded);

  // 3. velocity limitation -> u'
  double s = 1.0;
  Twist ul = u;
  Outlook now;  // the free gait's outlook of the present state, for its lift rule
  const auto limit = [&] {
    int limiting = -1;
    stability_capped_ = false;
    s = commanded ? limit_scale(u, limiting, now) : 1.0;
    ul = {u.v * s, u.w * s};
    out.limited = ul;
    out.scale = s;
    out.limiting_leg = s < 1.0 ? limiting : -1;
    out.limit_reason = stability_capped_ ? LimitReason::kStability
                       : s < 1.0     ? LimitReason::kWorkspace
                       : slewed    ? LimitReason::kAcceleration
                       : s_abs < 1 ? LimitReason::kAbsoluteBound
                                   : LimitReason::kNone;
  };
  limit();
  // the improved rules put a returning group down short of its target when landing where it is
  // keeps the robot clearly faster (algorithm.md §15)
  // (weighed against the limit of the chains: a hold by the free gait's stability cap waits for
  // the legs in the air to land, and a put-down for it would lift the same legs again)
  if (cfg().rules == PlannerRules::kImproved && commanded && !landed &&
      put_down_early(u, stability_capped_ ? before_stability_cap_ : s, out)) {
    limit();
  } else if (lifts_placing_again() && commanded && !landed &&
             lift_placing_again(u, stability_capped_ ? before_stability_cap_ : s, out)) {
    // the free gait's feet placing short of targets that the command has moved go back up to
    // swing to them when that keeps the robot faster (algorithm.md §16)
    limit();
  }

  // 4.-5. predictions at u' and the lift rule; a group put down early is followed at once by
  // the group first in line once it has touched down (eq. (7), Table 2 rule 4)
  // a foot that touched down from contact stands for the cycle at least: no lift in this one
  bool lifted = false;
  if (landed) {
    // the lift decision waits for the next cycle, when the new support is established
  } else if (commanded && returning_ == 0 && lift_pending_) {
    // the group first in line now (the command may have changed since the decision)
    lift_set(first_return_set(&out.lift_trigger), out);
    out.lift_reason = LiftReason::kFirstInLine;
    lifted = true;
  } else if (commanded && overlapping()) {
    // the free gait's overlapping returns: the legs that may not wait a cycle (algorithm.md §16)
    const LegMask due = due_legs(u, s, now, out.lift_trigger, out.lift_reason);
    if (due != 0) lift_set(due, out);
    lifted = due != 0;
  } else if (commanded && gait_.free && returning_ == 0 && s < 1.0) {
    // the free gait one leg after another, every leg on the ground and the body limited by the
    // schedule of the coming returns: the first in line goes at once (algorithm.md §16); where
    // the margin lets neither it nor a leg that makes room go, the lift rule's set (the same
    // first in line) could not go either
    lifted = idle_lift_one_by_one(out);
  } else if (commanded && lift_condition(ul, s, &out.lift_trigger)) {
    lifted = apply_lift_rule(out);
    if (lifted) {
      if (out.lift_reason == LiftReason::kNone) out.lift_reason = LiftReason::kChain;
    } else {
      out.lift_trigger = -1;  // a return put down for the group first in line: it lifts later
    }
  }
  lift_pending_ = lift_pending_ && returning_ != 0;
  // the body moves on the remaining support legs in this cycle: the limit is theirs (eq. (19)),
  // no longer that of the legs just lifted
  if (lifted) limit();

  // 6. advance one cycle
  advance(cfg().robot.cycle_time, ul, out);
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
  for (int i = 0; i < n_; ++i) {
    if (legs_[i].phase != Phase::kPlacing || !in.contact[i]) continue;
    legs_[i].phase = Phase::kSupport;
    legs_[i].z = 0;
    geo_[i].valid = false;
    out.legs[i].events |= kEventTouchdown;
    legs_[i].end_return_flags();
    // a leg of the free gait returns on its own: it is back once it is down, as by geometry
    if (gait_.free) returning_ &= ~leg_bit(i);
    any = true;
  }
  if (returning_ != 0 && returning_on_ground()) returning_ = 0;
  return any;
}

// The requested gait replaces the one in force; the feet stay where they are. Swapping keeps the
// cycle free of allocation (the old gait waits in pending_gait_ until the next request).
bool Planner::apply_pending_gait() noexcept {
  std::swap(gait_, pending_gait_);
  derive_group_masks();
  gait_pending_ = false;
  return true;
}

void Planner::write_outputs(Twist u_lim, PlannerOutput& out) noexcept {
  out.returning_group = returning_group();
  out.leg_count = n_;
  for (int i = 0; i < n_; ++i) {
    const LegState& leg = legs_[i];
    LegOutput& o = out.legs[i];
    o.phase = leg.phase;
    o.foot = {leg.p.x, leg.p.y, leg.z};
    o.swing_speed_factor = leg.swing_factor;
    o.target_landing_point = geo_[i].target;
    if (leg.phase == Phase::kSupport) {
      // the trajectory at the end of the cycle also serves the next cycle in the same direction
      LegGeometry& geo = geo_[i];
      if (!geo.valid) geo.traj = trajectory_at(i, leg.p);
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
    const IkResult ik = leg_inverse_kinematics(cfg().robot, i, o.foot);
    o.joints = ik.q;
    o.joints_reachable = ik.reachable;
  }
}

}  // namespace pedgait
