// The phases of a return (Fig. 6; Table 2, rules 2 and 3; algorithm.md §3, §6 step 6): lifting a
// group, the lift rule's early put-down, the swing at C_rt v_r, touchdown, and the motion of the
// support feet over one cycle.
#include <algorithm>
#include <cmath>
#include <limits>

#include "pedgait/planner.hpp"
#include "pedgait/support.hpp"

namespace pedgait {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kReached = 1e-12;  // [m] a swing this close to its target has arrived
}  // namespace

void Planner::lift_set(LegMask set, PlannerOutput& out) noexcept {
  returning_ |= set;  // the free gait's returns may overlap (algorithm.md §16)
  lift_pending_ = false;
  for (int i = 0; i < n_; ++i) {
    if (!has_leg(set, i)) continue;
    legs_[i].phase = Phase::kLifting;
    legs_[i].z = 0;
    legs_[i].swing_factor = 1.0;
    legs_[i].swung = 0;
    legs_[i].end_return_flags();
    geo_[i].valid = false;
    out.legs[i].events |= kEventLift;
  }
}

bool Planner::apply_lift_rule(PlannerOutput& out) noexcept {
  if (returning_ == 0) {
    // all legs in support: group 1 (the one holding the smallest t_m) lifts; in the free gait
    // only where the support left holds the margin where the feet are (algorithm.md §16)
    int first = -1;
    const LegMask set = first_return_set(&first);
    if (gait_.free) return lift_holding_margin(set, first, LiftReason::kNone, out);
    lift_set(set, out);
    return true;
  }
  // the free gait does not cut a return for the next leg in line: the legs in the air may be the
  // ones that need it most (both legs of a refused pair at their limits), and the improved rules
  // put them down early when the chain gains by it (algorithm.md §16)
  if (gait_.free) return false;
  // a group is returning: it is put down where it is first, then group 1 lifts
  lift_pending_ = true;
  put_down_returning(kEventForcedPlacing, out);
  return false;
}

// The free gait with every leg on the ground: `set` (set off by its leg `first`, for the rule
// `why`; kNone leaves the trigger and the reason to the caller) lifts where the support left holds
// the margin where the feet are; else another leg returns to its target first where that lets it
// (room_maker, kMakeRoom); else none lifts. True when a leg lifted.
bool Planner::lift_holding_margin(LegMask set, int first, LiftReason why,
                                  PlannerOutput& out) noexcept {
  if (holds_margin(set)) {
    lift_set(set, out);
    if (why != LiftReason::kNone) {
      out.lift_trigger = first;
      out.lift_reason = why;
    }
    return true;
  }
  const int j = room_maker(first);
  if (j < 0) return false;
  lift_set(leg_bit(j), out);
  out.lift_trigger = j;
  out.lift_reason = LiftReason::kMakeRoom;
  return true;
}

// The free gait one leg after another with every leg on the ground while the schedule of the
// coming returns limits the body: waiting with every leg down only lowers the speed that the
// schedule holds (the lift rule of eq. (7) waits for t_m to come down to the chain's time, and
// t_m grows as the limit slows the body: with one leg in the air at most on the six-legged robots
// the body crept at 0.03 of the command for 18 s), so the first in line goes at once, as an idle
// lift of the overlapping rules. True when a leg lifted.
bool Planner::idle_lift_one_by_one(PlannerOutput& out) noexcept {
  int first = -1;
  const LegMask set = first_return_set(&first);
  return set != 0 && lift_holding_margin(set, first, LiftReason::kIdle, out);
}

// The legs that lift now: the group first in line (smallest t_m).
LegMask Planner::first_return_set(int* first_leg) const noexcept {
  LegArray<int> order{};
  LegArray<LegMask> legs{};
  if (order_support_groups(order, &legs) == 0) return 0;
  if (first_leg != nullptr) {
    // the group's leg with the smallest t_m: the one that put the group first
    double tm = kInf;
    for (LegMask m = legs[0]; m != 0; m &= m - 1) {
      const int i = std::countr_zero(m);
      const double ti = time_to_limit(i, 1.0);
      if (*first_leg < 0 || ti < tm) {
        tm = ti;
        *first_leg = i;
      }
    }
  }
  return legs[0];
}

// Whether the feet in support other than `lifted`, where they are, and the wheels hold the centre
// of mass at least the gait's margin inside their polygon (the free gait, algorithm.md §16).
bool Planner::holds_margin(LegMask lifted) const noexcept {
  LegArray<Vec2> feet{};
  LegMask standing = 0;
  for (int i = 0; i < n_; ++i) {
    feet[i] = legs_[i].p;
    if (!has_leg(lifted, i) && legs_[i].phase == Phase::kSupport) standing |= leg_bit(i);
  }
  const double m = support_margin(cfg().robot, feet, standing);
  return m > 0 && m >= gait_.min_stability_margin;
}

// The free gait's way out when leg `blocked` is due but the support left would not hold the
// margin where the feet are (algorithm.md §16): the support leg whose own lift holds the margin
// now and which, standing at its target x_d, lets `blocked` lift with the margin held (the largest
// margin of those), or -1. Without it a foot at its limit would hold the body still for good.
int Planner::room_maker(int blocked) const noexcept {
  LegArray<Vec2> feet{};
  LegMask standing = 0;
  for (int i = 0; i < n_; ++i) {
    feet[i] = legs_[i].p;
    if (i != blocked && legs_[i].phase == Phase::kSupport) standing |= leg_bit(i);
  }
  int best = -1;
  double best_margin = gait_.min_stability_margin;
  for (int j = 0; j < n_; ++j) {
    if (!has_leg(standing, j) || !gait_.may_lift(leg_bit(j)) || !holds_margin(leg_bit(j))) {
      continue;
    }
    const Vec2 at = feet[j];
    feet[j] = geo_[j].target;
    const double m = support_margin(cfg().robot, feet, standing);
    feet[j] = at;
    if (m > 0 && m >= best_margin) {
      best_margin = m;
      best = j;
    }
  }
  return best;
}

// The returning feet still lifting or swinging start placing where they are (`event` says why).
// Put down short on purpose, a foot of the free gait lands there unless the direction of motion
// turns before it stands (lift_placing_again).
void Planner::put_down_returning(std::uint16_t event, PlannerOutput& out) noexcept {
  for (int i = 0; i < n_; ++i) {
    if (!in_the_air(i)) continue;
    legs_[i].phase = Phase::kPlacing;
    legs_[i].put_down_short = gait_.free;
    out.legs[i].events |= event;
  }
}

// Lifting -> swinging together; eq. (14): the leg with the longer way swings at v_r, the
// others at C_rt v_r with C_rt = l_r / l_r,max, so that they arrive together.
void Planner::start_swing(PlannerOutput& out) noexcept {
  double longest = 0;
  for (int i = 0; i < n_; ++i) {
    if (has_leg(returning_, i) && legs_[i].phase == Phase::kLifting) {
      longest = std::max(longest, norm(geo_[i].target - legs_[i].p));
    }
  }
  for (int i = 0; i < n_; ++i) {
    if (!has_leg(returning_, i) || legs_[i].phase != Phase::kLifting) continue;
    legs_[i].phase = Phase::kSwinging;
    legs_[i].z = cfg().robot.ret.lift_height;
    legs_[i].swing_factor = longest > 0 ? norm(geo_[i].target - legs_[i].p) / longest : 1.0;
    out.legs[i].events |= kEventSwing;
  }
  swing_elapsed_ = 0;
}

// Time until the phase of a foot in the air ends [s]: lift height reached, target reached (at its
// swing speed; the swing's time bound apart), or the lowest touchdown height `floor_z` reached.
double Planner::phase_end_time(int leg, double floor_z) const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  const LegState& l = legs_[leg];
  if (l.phase == Phase::kLifting) return (r.lift_height - l.z) / r.lift_speed;
  if (l.phase == Phase::kSwinging) {
    const double dist = norm(geo_[leg].target - l.p);
    const double speed = l.swing_factor * r.swing_speed;
    return dist <= kReached ? 0.0 : (speed > 0 ? dist / speed : kInf);
  }
  if (l.phase == Phase::kPlacing) return (l.z - floor_z) / r.place_speed;
  return kInf;
}

void Planner::advance(double dt, Twist u, PlannerOutput& out) noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  const bool contact_mode = cfg().touchdown_from_contact;
  const double floor_z = contact_mode ? -cfg().touchdown_depth : 0.0;
  // time within the cycle from which each foot stands on the ground (-1: in the air)
  LegArray<double> since{};
  for (int i = 0; i < n_; ++i) since[i] = legs_[i].phase == Phase::kSupport ? 0.0 : -1.0;

  const LegMask g = gait_.free ? 0 : returning_;
  if (gait_.free) advance_free_returns(dt, since, out);
  double tau = 0;
  for (int iter = 0; g != 0 && tau < dt && iter < 16; ++iter) {
    // time to the next event of the group's feet in the air: a phase ends, or the swing reaches
    // its time bound
    double step = dt - tau;
    bool swinging = false;
    for (int i = 0; i < n_; ++i) {
      swinging = swinging || (has_leg(g, i) && legs_[i].phase == Phase::kSwinging);
    }
    if (swinging) step = std::min(step, std::max(0.0, model_->swing_time_bound() - swing_elapsed_));
    for (int i = 0; i < n_; ++i) {
      if (has_leg(g, i)) step = std::min(step, std::max(0.0, phase_end_time(i, floor_z)));
    }
    // move the feet in the air along their rectangle (Fig. 6)
    bool reached_target = false;
    for (int i = 0; i < n_; ++i) {
      if (!has_leg(g, i)) continue;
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
          leg.p = model_->sector(i).clamp(leg.p + d * (move / dist));
        }
      } else if (leg.phase == Phase::kPlacing) {
        leg.z = std::max(floor_z, leg.z - r.place_speed * step);
      }
    }
    tau = std::min(dt, tau + step);
    // step was cut at the bound, but the sum may round an ulp past it: held on it, so that the
    // state stays one that set_state takes
    if (swinging) swing_elapsed_ = std::min(model_->swing_time_bound(), swing_elapsed_ + step);
    // transitions at the event: lifting -> swinging together (Table 2, rule 2)
    bool lifted = false;
    for (int i = 0; i < n_; ++i) {
      if (has_leg(g, i) && legs_[i].phase == Phase::kLifting &&
          legs_[i].z >= r.lift_height - kReached) {
        lifted = true;
      }
    }
    if (lifted) start_swing(out);
    // swinging -> placing together when the first foot reaches its target [convention]
    for (int i = 0; i < n_ && reached_target; ++i) {
      if (has_leg(g, i) && legs_[i].phase == Phase::kSwinging) {
        legs_[i].phase = Phase::kPlacing;
        out.legs[i].events |= kEventPlace;
      }
    }
    // a swing still short of its target at its time bound ends where it is: the target moved
    // with the command, and a foot that chases it could stay in the air for ever
    const bool timed_out =
        swinging && !reached_target && swing_elapsed_ >= model_->swing_time_bound() - 1e-12;
    for (int i = 0; i < n_ && timed_out; ++i) {
      if (has_leg(g, i) && legs_[i].phase == Phase::kSwinging) {
        legs_[i].phase = Phase::kPlacing;
        out.legs[i].events |= kEventSwingTimeout;
      }
    }
    // placing -> support: each foot's own touchdown
    for (int i = 0; i < n_; ++i) {
      LegState& leg = legs_[i];
      if (!has_leg(g, i) || leg.phase != Phase::kPlacing) continue;
      if (leg.z <= floor_z + kReached) {
        if (contact_mode) out.legs[i].events |= kEventTouchdownNoContact;
        leg.phase = Phase::kSupport;
        leg.z = 0;
        since[i] = tau;
        out.legs[i].events |= kEventTouchdown;
      }
    }
    if (returning_on_ground()) {
      returning_ = 0;
      break;
    }
  }

  // support feet stay fixed in the world: exact rigid motion of the body (algorithm.md §6 step 6).
  // A foot that stood all cycle moved along its own trajectory, so l grows by the distance
  // and l_max stays; one that touched down needs its trajectory anew.
  for (int i = 0; i < n_; ++i) {
    if (legs_[i].phase != Phase::kSupport) continue;
    if (since[i] == 0.0 && geo_[i].valid) {
      geo_[i].traj.l += foot_speed(motion_, u, legs_[i].p) * dt;
    } else {
      geo_[i].valid = false;
    }
    legs_[i].p = world_fixed_point_after(legs_[i].p, u, dt - since[i]);
  }
}

}  // namespace pedgait
