// The improved rules (algorithm.md §15): the limit of the return-time chain over every group, the
// returning group included at the points where its feet will land (rule 1), and the landings short
// of the targets, planned and made, when they keep the robot faster (rule 2).
#include <algorithm>
#include <cmath>
#include <limits>

#include "pedgait/planner.hpp"
#include "planner_search.hpp"

namespace pedgait {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using detail::kBetter;
using detail::required_gain;
}  // namespace

// The way left to its movable limit of leg's foot standing at p, and its rate at the command u.
void Planner::way_left(int leg, Twist u, Vec2 p, double& rem, double& rate) const noexcept {
  const Trajectory& tr = trajectory_at(leg, p);
  rem = !tr.inside ? 0.0 : tr.bounded ? std::max(0.0, tr.remaining()) : kInf;
  rate = foot_speed(motion_, u, p);
}

// The outlook of the present state: a lifting foot lands at its target after the rest of its
// return, a swinging one where the swing will end (eq. (18)), a placing one where it is. Without
// `airborne`, the lifting and swinging feet are left for the caller to set.
void Planner::outlook_now(Twist u, Outlook& o, bool airborne) const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  // the swing's end and the lifting group's way serve the feet in the air only
  const double swing_end = airborne ? swing_end_time() : 0.0;
  const double lifting_way = airborne ? longest_lifting_way() : 0.0;
  o.ready = r.margin_time;
  for (int i = 0; i < n_; ++i) {
    const LegState& leg = legs_[i];
    double since = 0;
    if (!airborne && in_the_air(i)) continue;
    switch (leg.phase) {
      case Phase::kSupport:
        o.at[i] = leg.p;
        o.since[i] = 0;
        o.rem[i] = remaining(i);
        o.rate[i] = geo_[i].rate;
        continue;
      case Phase::kLifting:
        // the group swings together: the longest way at v_r, the others at C_rt v_r (eq. (14));
        // a leg of the free gait on its own way
        o.at[i] = geo_[i].target;
        since = return_time_from(leg.z, gait_.free ? longest_lifting_way(i) : lifting_way);
        break;
      case Phase::kSwinging: {
        // the group is put down when its first foot arrives (or at the swing's time bound): the
        // others where they are then; a leg of the free gait when the first of the legs swinging
        // with it (the same swing clock) arrives, or at its own bound
        double end = swing_end;
        if (gait_.free) {
          end = std::max(0.0, model_->swing_time_bound() - leg.swung);
          const LegMask mates = swinging_with(i);
          for (int j = 0; j < n_; ++j) {
            if (!has_leg(mates, j)) continue;
            const double sj = legs_[j].swing_factor * r.swing_speed;
            if (sj > 0) end = std::min(end, norm(geo_[j].target - legs_[j].p) / sj);
          }
        }
        o.at[i] = swing_landing(i, end);
        since = end + model_->place_time();
        break;
      }
      case Phase::kPlacing:
        o.at[i] = leg.p;
        since = std::max(0.0, leg.z) / r.place_speed;
        break;
    }
    o.since[i] = since;
    o.ready = std::max(o.ready, since + r.margin_time);
    way_left(i, u, o.at[i], o.rem[i], o.rate[i]);
  }
}

// The time from now until a foot still lifting, at height z, stands at its landing point [s]:
// the rest of the lift, the swing of `way` at v_r (the longest way of the feet that swing with
// it, eq. (14)) and the placing.
double Planner::return_time_from(double z, double way) const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  return (r.lift_height - z) / r.lift_speed + way / r.swing_speed + model_->place_time();
}

// The longest way to its target of a returning foot still lifting [m] (it sets the swing's time);
// with `with`, of the feet lifting at its height only (the free gait: lifted in the same cycle,
// they swing together).
double Planner::longest_lifting_way(int with) const noexcept {
  double longest = 0;
  for (int i = 0; i < n_; ++i) {
    if (has_leg(returning_, i) && legs_[i].phase == Phase::kLifting &&
        (with < 0 || std::abs(legs_[i].z - legs_[with].z) < 1e-9)) {
      longest = std::max(longest, norm(geo_[i].target - legs_[i].p));
    }
  }
  return longest;
}

// Time from now to the end of the present swing [s]: its first foot reaches its target, or the
// swing reaches its time bound (as Planner::advance moves them).
double Planner::swing_end_time() const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  double t = std::max(0.0, model_->swing_time_bound() - swing_elapsed_);
  for (int i = 0; i < n_; ++i) {
    if (!has_leg(returning_, i) || legs_[i].phase != Phase::kSwinging) continue;
    const double speed = legs_[i].swing_factor * r.swing_speed;
    if (speed > 0) t = std::min(t, norm(geo_[i].target - legs_[i].p) / speed);
  }
  return t;
}

// Where a swinging foot is after swinging for t toward its present target.
Vec2 Planner::swing_landing(int leg, double t) const noexcept {
  const LegState& l = legs_[leg];
  const Vec2 d = geo_[leg].target - l.p;
  const double dist = norm(d);
  const double move = l.swing_factor * cfg().robot.ret.swing_speed * t;
  if (move >= dist - 1e-12) return geo_[leg].target;
  return model_->sector(leg).clamp(l.p + d * (move / dist));
}

// A returning foot still lifting or swinging (not yet placing).
bool Planner::in_the_air(int leg) const noexcept {
  return has_leg(returning_, leg) &&
         (legs_[leg].phase == Phase::kLifting || legs_[leg].phase == Phase::kSwinging);
}

// The legs of the free gait swinging with `leg` (the same swing clock: they reached lift height
// together), `leg` among them.
LegMask Planner::swinging_with(int leg) const noexcept {
  LegMask m = 0;
  for (int j = 0; j < n_; ++j) {
    if (has_leg(returning_, j) && legs_[j].phase == Phase::kSwinging &&
        legs_[j].swung == legs_[leg].swung) {
      m |= leg_bit(j);
    }
  }
  return m;
}

// Every foot in the air is still lifting and lifted since the command's direction last changed:
// its time since the lift (its height at the lift speed) is no longer than the time since the
// direction of motion last turned by more than 0.03 rad in a cycle (PlannerState::since_turn):
// a gradual turn of the command, a ramp, turns it by less.
bool Planner::lifted_for_this_direction() const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  bool any = false;
  for (int i = 0; i < n_; ++i) {
    if (!in_the_air(i)) continue;
    if (legs_[i].phase != Phase::kLifting || legs_[i].z / r.lift_speed > since_turn_ + 1e-6) {
      return false;
    }
    any = true;
  }
  return any;
}

// The outlook if the returning feet still lifting or swinging were put down where they are after
// `delay` [s] (placing is vertical). False when there are none. Without `ways`, the way left of
// those feet is not set (land_ways sets it).
bool Planner::outlook_put_down(Twist u, Outlook& o, double delay, bool ways) const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  outlook_now(u, o, false);  // the feet in the air are set below
  bool any = false;
  for (int i = 0; i < n_; ++i) {
    if (!in_the_air(i)) continue;
    any = true;
    const LegState& leg = legs_[i];
    const bool lifting = leg.phase == Phase::kLifting;
    const double z = lifting ? std::min(r.lift_height, leg.z + r.lift_speed * delay) : leg.z;
    o.at[i] = lifting ? leg.p : swing_landing(i, delay);
    o.since[i] = delay + std::max(0.0, z) / r.place_speed;
    o.ready = std::max(o.ready, o.since[i] + r.margin_time);
  }
  if (ways) land_ways(u, o);
  return any;
}

// The outlook if the returning feet still lifting or swinging land a fraction f of the way from
// where they are to their targets (f = 0: put down now; f = 1: the present return), from the
// outlook of the feet on the ground (`ground`, outlook_now without the feet in the air). Their
// way left is not set (land_ways sets it). False when there are none.
bool Planner::outlook_land_at(const Outlook& ground, Outlook& o, double f) const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  o = ground;
  bool any = false;
  for (int i = 0; i < n_; ++i) {
    if (!in_the_air(i)) continue;
    any = true;
    const LegState& leg = legs_[i];
    const Vec2 p = model_->sector(i).clamp(leg.p + (geo_[i].target - leg.p) * f);
    double since = norm(p - leg.p) / r.swing_speed + model_->place_time();
    if (leg.phase == Phase::kLifting) since += (r.lift_height - leg.z) / r.lift_speed;
    o.at[i] = p;
    o.since[i] = since;
    o.ready = std::max(o.ready, since + r.margin_time);
  }
  return any;
}

// The way left and its rate of the feet in the air of an outlook_land_at, where they land: points
// new in every cycle, so their way is found walking forward alone (remaining_way) and kept out of
// the trajectories remembered (trajectory_at).
void Planner::land_ways(Twist u, Outlook& o) const noexcept {
  for (int i = 0; i < n_; ++i) {
    if (!in_the_air(i)) continue;
    o.rem[i] = remaining_way(model_->sector(i), motion_, o.at[i]);
    o.rate[i] = foot_speed(motion_, u, o.at[i]);
  }
}

// The first link of the chain in closed form: no foot may reach its limit before the present
// return is complete (eqs. (12), (20), (21) for every foot); with `ground_only`, over the feet on
// the ground alone (a bound on the scale of an outlook whose feet in the air are not yet set).
// `limiting_leg` is the foot that sets it, when one does.
double Planner::first_link_scale(const Outlook& o, bool ground_only,
                                 int& limiting_leg) const noexcept {
  double s = 1.0;
  for (int i = 0; i < n_; ++i) {
    if (ground_only && in_the_air(i)) continue;
    const double standing = o.ready - o.since[i];
    if (standing <= 0 || o.rate[i] <= 0 || o.rem[i] == kInf) continue;
    const double b = o.rem[i] / (o.rate[i] * standing);
    if (b < s) {
      s = b;
      limiting_leg = i;
    }
  }
  return s;
}

// True when the feet on the ground of an outlook already bound the chain's scale at or below x:
// the chain's first link is at most their closed form (first_link_scale over the feet on the
// ground), so the chain cannot beat x, and the ways of the feet in the air need not be computed.
// Overlapping returns have no such bound.
bool Planner::ground_bound_at_most(const Outlook& o, double x) const noexcept {
  int leg = -1;
  return !overlapping() && first_link_scale(o, true, leg) <= x;
}

// The best scale of the returns landing short of their targets (a quarter, half and three quarters
// of their remaining way), when it beats the present return's `s`; else `s`. A plan whose feet on
// the ground already bound its scale at or below what it must beat is not weighed further: the
// chain's scale is at most that bound (outlook_scale's first link), so it could not win, and the
// trajectories of its landing points are not computed.
double Planner::planned_landing_scale(Twist u, double s, int& limiting_leg) const noexcept {
  if (returning_ == 0 || s >= 1.0) return s;
  double best = s;
  const double floor = s * required_gain(gait_) + kBetter;
  // the feet on the ground are the same in every plan
  Outlook ground;
  outlook_now(u, ground, false);
  for (const double f : {0.25, 0.5, 0.75}) {
    Outlook o;
    if (!outlook_land_at(ground, o, f)) return s;  // no foot in the air: nothing to plan
    const double need = std::max(best + kBetter, floor);
    if (ground_bound_at_most(o, need)) continue;
    land_ways(u, o);
    int leg = -1;
    const double sf = outlook_scale(o, u, leg, need);
    if (sf > best + kBetter && sf > floor) {
      best = sf;
      limiting_leg = leg;
    }
  }
  return best;
}

// The slack of the chain at scale s: the groups lift one after another in the order of their t_m
// at s (the returning one no earlier than its return is complete), each from where its feet are
// then, and every foot must not reach its movable limit before the group before it in the chain
// is back (eqs. (3), (8), (13) over every group). Returns the smallest way left at that moment
// [m] (feasible when >= 0); `failing` is the leg that has it. With `sign_only` the caller asks
// only whether the chain holds: the first way left under zero is returned as soon as it is found.
double Planner::outlook_slack(const Outlook& o, Twist u, double s, int* failing,
                              bool sign_only) const noexcept {
  if (overlapping()) return overlap_slack(o, u, s, failing, -1, 0.0, sign_only);
  const ReturnSpec& r = cfg().robot.ret;
  const Twist us{u.v * s, u.w * s};
  const int groups = gait_.group_count;
  LegArray<double> key{};
  LegArray<int> order{};
  for (int g = 0; g < groups; ++g) {
    double k = kInf;
    for (LegMask m = group_mask_[g]; m != 0; m &= m - 1) {
      k = std::min(k, o.limit_time(std::countr_zero(m), s));
    }
    detail::insert_in_order(key, order, g, k, g);
  }
  double t = o.ready;  // the group first in line lifts once the present return is complete
  double worst = kInf;
  FixedPointMotions motion(us);  // the body's motion until a foot lifts
  for (int k = 0; k < groups; ++k) {
    double after = t;
    for (LegMask m = group_mask_[order[k]]; m != 0; m &= m - 1) {
      const int i = std::countr_zero(m);
      const double standing = t - o.since[i];
      detail::keep_worst(o.slack_at(i, s, held_until(o, i, t)), i, worst, failing);
      if (sign_only && worst < 0) return worst;
      if (k + 1 < groups) {
        const Vec2 lift_off = motion.after(o.at[i], std::max(0.0, standing));
        after = std::max(after, t + model_->lift_time() +
                                    norm(geo_[i].target - lift_off) / r.swing_speed +
                                    model_->place_time());
      }
    }
    t = after;
  }
  return worst;
}

// The largest scale in [0, 1] at which the chain of the outlook holds (a bracketed root search as
// for creep's eq. (13): the slack falls as s rises). A caller that needs to know only whether it
// is above `floor` gets 0 or the value itself when it is not, without the search. With a `guess`
// in (floor, 1) (the last cycle's scale, for the cycle's own limit), the search starts from it
// (detail::largest_feasible_near).
double Planner::outlook_scale(const Outlook& o, Twist u, int& limiting_leg, double floor,
                              double guess) const noexcept {
  // the first link in closed form (overlapping returns lift support legs before the present
  // return is complete: no such bound)
  const double s = overlapping() ? 1.0 : first_link_scale(o, false, limiting_leg);
  if (s < 1e-9) return 0.0;
  if (s <= floor) return s;  // not above the floor: the caller needs no more
  // the root lies above the floor only if the chain holds there: asked first when there is a
  // floor, as most plans weighed against one fail it. The overlapping schedule's slack need not
  // fall as s rises: a plan of the free gait that fails at its floor is refused even where it
  // would hold higher up (algorithm.md §16).
  const double from = std::max(0.0, floor);
  const bool floor_first = from > 0;
  double g_from = std::numeric_limits<double>::quiet_NaN();  // not evaluated yet
  if (floor_first) {
    g_from = outlook_slack(o, u, from, nullptr, true);
    if (g_from < 0) return 0.0;  // not above the floor (a slack >= 0 is the whole chain's)
  }
  int failing = -1;
  double g_hi = outlook_slack(o, u, s, &failing);
  if (g_hi >= 0) return s;
  // the free gait's overlapping schedule jumps at its root: its search stops at a width of
  // 1e-3 s (algorithm.md §16)
  const double width = (gait_.free ? 1e-3 : 1e-9) * s;
  const double lo = detail::largest_feasible_near(
      from, g_from, s, g_hi, width, guess,
      [&](double sc) { return outlook_slack(o, u, sc, nullptr); });
  if (lo < 0) return 0.0;  // the chain fails even at the floor
  limiting_leg = failing;
  return lo < 1e-9 ? 0.0 : lo;
}

// The early put-down of the improved rules: while the command is limited, a returning group whose
// feet, put down where they are now, let the chain hold at a higher speed than the limit of this
// cycle (which has weighed the landings short of the targets) is put down now, unless a cycle
// later would be better still: it lands short of its target (kEventEarlyPlacing). The free gait
// does not put down legs that are all still lifting and lifted since the command's direction last
// changed: its partner rule lifted them for the steady gait they start, which the put-down's
// scale of the coming returns does not weigh, and with every leg down the same legs would lift
// again (algorithm.md §16).
bool Planner::put_down_early(Twist u, double s, PlannerOutput& out) noexcept {
  if (returning_ == 0 || s >= 1.0) return false;
  if (gait_.free && lifted_for_this_direction()) return false;
  Outlook o;
  if (!outlook_put_down(u, o, 0.0, false)) return false;
  int leg = -1;
  const double floor = s * required_gain(gait_) + kBetter;
  // when the feet on the ground hold the chain at or below the floor, the ways of the feet put
  // down are not needed
  if (ground_bound_at_most(o, floor)) return false;
  land_ways(u, o);
  const double s_down = outlook_scale(o, u, leg, floor);
  if (!(s_down > floor)) return false;
  // a cycle later the feet are further along their way: put down now only when that is no better
  // (the best point of the way)
  outlook_put_down(u, o, cfg().robot.cycle_time);
  if (outlook_scale(o, u, leg, s_down) > s_down) return false;
  put_down_returning(kEventEarlyPlacing, out);
  return true;
}

}  // namespace pedgait
