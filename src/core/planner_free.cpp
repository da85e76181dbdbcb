// The free gait's overlapping returns (algorithm.md §16): each leg returns on its own clock, a leg
// may lift while others are in the air when the legs in the air together are an allowed set, the
// chain of the coming returns starts each leg as soon as there is room for it, and a leg lifts
// when waiting a cycle longer would break that chain.
#include <algorithm>
#include <cmath>
#include <limits>

#include "pedgait/planner.hpp"
#include "planner_search.hpp"

namespace pedgait {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kReached = 1e-12;  // [m] a swing this close to its target has arrived
// one leg after another counts as holding a speed when it would hold half as much again: a command
// can rise at any moment, and legs out of step from single returns take a while to fall into
// pairs again (algorithm.md §16 gives the measurements)
constexpr double kSingleHeadroom = 1.5;

// The largest s in [0, 1] at which slack(s) >= 0, slack falling as s rises and slack(0) >= 0 (the
// limiters' bracketed root search, to a width of 2^-24).
template <class Slack>
double largest_steady_scale(const Slack& slack) noexcept {
  const double g_hi = slack(1.0);
  if (g_hi >= 0) return 1.0;
  return detail::largest_feasible(0.0, slack(0.0), 1.0, g_hi, 0x1p-24, slack);
}
}  // namespace

// The slack of the overlapping schedule at scale s: the legs in the order of their t_m at s (a leg
// in the air now after its landing), each lifting at the first moment from the one before it in
// line at which it stands and the legs in the air with it form an allowed set, and returning from
// where it is then. Every leg must not reach its movable limit before it lifts. `delayed_leg`
// lifts no earlier than `delay` (the lift rule's question: may it wait a cycle?). With
// `sign_only` the caller asks only whether the schedule holds: the first way left under zero is
// returned as soon as it is found (the slack is then < 0, though not its least value).
double Planner::overlap_slack(const Outlook& o, Twist u, double s, int* failing, int delayed_leg,
                              double delay, bool sign_only) const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  const Twist us{u.v * s, u.w * s};
  LegArray<double> key{};
  LegArray<int> order{};
  for (int i = 0; i < n_; ++i) detail::insert_in_order(key, order, i, o.limit_time(i, s), i);
  // the legs in the air at the moment reached (t only grows along the line): a leg in the air now
  // until it stands, a planned return from its start (never after the moment reached) until it
  // is back. A leg leaves the list once the moment passes its end and never comes back to it, so
  // the list is the legs in the air at every later moment too, less those that land by then.
  LegArray<double> stands{}, until{};
  LegArray<int> air_leg{};
  int in_air = 0;
  for (int j = 0; j < n_; ++j) {
    stands[j] = o.since[j] > 0 ? o.since[j] + r.margin_time : -1.0;
    if (stands[j] > 0) {
      air_leg[in_air] = j;
      until[in_air++] = stands[j];
    }
  }
  double t_prev = 0, worst = kInf;
  // a return takes the lift and the placing and its way at v_r (off the chain's critical path:
  // the swing's time as a product)
  const double lift_and_place = model_->lift_time() + model_->place_time();
  const double per_metre = 1.0 / r.swing_speed;
  FixedPointMotions motion(us);  // legs lifting together share the body's motion until then
  for (int k = 0; k < n_; ++k) {
    const int i = order[k];
    // it lifts once it stands (a leg in the air now: after its landing), not before the leg
    // before it in line (so t never falls below t_prev: the list of legs in the air relies on it)
    double t = std::max(t_prev, std::max(stands[i], 0.0));
    if (i == delayed_leg) t = std::max(t, delay);
    for (int guard = 0; guard <= 2 * kMaxLegs; ++guard) {
      // the legs still in the air at t (leg i itself is neither planned yet nor in the air at t:
      // t >= stands[i])
      LegMask air = 0;
      double free_at = kInf;
      int kept = 0;
      for (int a = 0; a < in_air; ++a) {
        if (!(until[a] > t)) continue;
        air |= leg_bit(air_leg[a]);
        free_at = std::min(free_at, until[a]);
        air_leg[kept] = air_leg[a];
        until[kept++] = until[a];
      }
      in_air = kept;
      const LegMask with = air | leg_bit(i);
      if (legs_in(with) <= gait_.max_returning && gait_.may_lift(with)) break;
      if (free_at == kInf) break;
      t = free_at;
    }
    const double standing = t - o.since[i];
    detail::keep_worst(o.slack_at(i, s, held_until(o, i, t)), i, worst, failing);
    if (sign_only && worst < 0) return worst;
    t_prev = t;
    if (k + 1 == n_) break;  // the last in line: no leg waits for its return
    const Vec2 lift_off = motion.after(o.at[i], std::max(0.0, standing));
    air_leg[in_air] = i;
    until[in_air++] = t + lift_and_place + norm(geo_[i].target - lift_off) * per_metre;
  }
  return worst;
}

// The legs that lift in this cycle with overlapping returns: in the order of their t_m, each one
// that has room now (the legs in the air with it allowed) and may not wait a cycle, because the
// schedule of the coming returns would then fail at the cycle's scale s. A leg joins legs in the
// air only while the support left holds the margin where the feet are (holds_margin).
// `o` is the outlook of the present state (the cycle's limit has it); `trigger` and `why`: the
// first of them and the rule that sent it.
LegMask Planner::due_legs(Twist u, double capped, const Outlook& o, int& trigger,
                          LiftReason& why) const noexcept {
  // the schedule's own scale: the cycle's cap may hold the body still for a foot at its limit,
  // and at a standstill no leg would ever be due
  const double s = std::max(capped, free_chain_scale_);
  // a requested gait takes over once no leg is in the air (algorithm.md §14): overlapping
  // returns would keep a leg in the air for ever, so none starts while a change waits
  if (gait_pending_) return 0;
  LegArray<int> order{};
  const int n = order_support_groups(order);
  LegMask due = 0;
  for (int k = 0; k < n; ++k) {
    const int i = order[k];  // one leg per group
    if (has_leg(due, i)) continue;
    const LegMask with = returning_ | due | leg_bit(i);
    if (legs_in(with) > gait_.max_returning || !gait_.may_lift(with)) break;
    // may it wait: does the chain still hold at s (with a little room, as the lift rule's
    // tolerance) with it lifting a cycle from now, the next moment the rule can lift it? A
    // foot at its limit may not wait at all.
    // With every leg on the ground the first in line goes at once: no idle four-leg phase while
    // the returns must overlap, and the legs fall out of step (algorithm.md §16).
    const bool at_limit = time_to_limit(i, 1.0) == 0.0;
    const bool idle = returning_ == 0 && due == 0;
    if (!at_limit && !idle &&
        overlap_slack(o, u, s * (1 + cfg().lift_tolerance), nullptr, i, cfg().robot.cycle_time,
                      true) >= 0) {
      break;
    }
    // the support left must hold the margin where the feet are now. With every leg on the
    // ground: an idle lift goes to the next leg in line that it lets go; a leg that must go has
    // another leg returned to its target first where that lets it go (room_maker)
    if (!holds_margin(returning_ | due | leg_bit(i))) {
      if (returning_ != 0 || due != 0) break;
      if (idle && !at_limit) continue;
      const int j = room_maker(i);
      if (j >= 0) {
        trigger = j;
        why = LiftReason::kMakeRoom;
        return leg_bit(j);
      }
      break;
    }
    if (due == 0) {
      trigger = i;
      why = at_limit ? LiftReason::kAtLimit : idle ? LiftReason::kIdle : LiftReason::kMayNotWait;
    }
    due |= leg_bit(i);
  }
  if (due != 0 && legs_in(due) <= 2) due = best_partner(o, u, trigger, due);
  return due;
}

// The partner of a leg that lifts (`trigger`): the legs due in the order of their t_m (`due`, the
// trigger and at most one more), unless another support leg allowed with it, the margin held
// where the feet are, does better (algorithm.md §16). A partner due because its foot is at its
// limit is kept.
// - With every leg on the ground, the sets that leave the speed of the coming returns at least
//   0.6 of the best set's (scale_if_lifted) are weighed by their steady speed (pairing_scale:
//   the pair and the legs left returning by turns, a single leg one leg after another): the best
//   within 2 %; among those the set whose legs lie closest together across the body (a pair
//   whose feet keep the same speed on a gentle curve either way); on a tie the fewer legs (three
//   stay in support), then the faster coming returns. A pairing clearly faster than every set
//   kept, dropped because the partner has just landed, is reached by lifting the trigger alone:
//   the single return counts at that pairing's steady speed.
// - With legs in the air, or where no pair's steady speed is known (the legs left by a pair may
//   not lift together), the set that lets the coming returns hold the higher speed. In the order
//   of t_m alone the legs that once lifted together stay together.
LegMask Planner::best_partner(const Outlook& o, Twist u, int trigger, LegMask due) const noexcept {
  const LegMask alone = leg_bit(trigger);
  for (int i = 0; i < n_; ++i) {
    if (has_leg(due & ~alone, i) && time_to_limit(i, 1.0) == 0.0) return due;
  }
  if (returning_ == 0) {
    constexpr double kSpeedKept = 0.6;   // of the best set's coming returns
    constexpr double kSteadyTie = 0.02;  // steady speeds this close are as good
    const LegMask all = first_legs(n_);
    LegArray<LegMask> sets{};
    LegArray<double> now{}, steady{};
    LegArray<double> stroke{}, back{};  // every leg's steady stroke, once there is a set to weigh
    int count = 0;
    double fastest = 0;
    const auto weigh = [&](LegMask set) {
      if (count == 0) {
        for (int i = 0; i < n_; ++i) steady_stroke(i, u, stroke[i], back[i]);
      }
      sets[count] = set;
      now[count] = scale_if_lifted(o, u, set);
      steady[count] = pairing_scale(stroke, back, set, legs_in(set) == 1 ? 0 : all & ~set);
      fastest = std::max(fastest, now[count]);
      ++count;
    };
    for (int j = 0; j < n_; ++j) {
      if (j == trigger || legs_[j].phase != Phase::kSupport) continue;
      const LegMask with = alone | leg_bit(j);
      if (with == due || legs_in(with) > gait_.max_returning || !gait_.may_lift(with) ||
          !holds_margin(with)) {
        continue;
      }
      if (count == 0) weigh(due);
      weigh(with);  // at most n_ sets: the legs due and one per other leg
    }
    if (count == 0) return due;  // no other partner to weigh
    double best_steady = -1, dropped_pairing = -1;
    for (int k = 0; k < count; ++k) {
      if (now[k] >= kSpeedKept * fastest) {
        best_steady = std::max(best_steady, steady[k]);
      } else if (legs_in(sets[k]) > 1) {
        dropped_pairing = std::max(dropped_pairing, steady[k]);
      }
    }
    // a pairing clearly faster than every set kept, dropped because the partner has just landed
    // (legs that return by turns in another pairing): the trigger goes alone, so that the returns
    // after it fall into that pairing; the single return counts at the pairing's steady speed
    if (dropped_pairing > (1 + kSteadyTie) * best_steady) {
      int single = -1;
      for (int k = 0; k < count; ++k) {
        if (sets[k] == alone) single = k;
      }
      if (single < 0 && count < kMaxLegs) {
        weigh(alone);
        single = count - 1;
      }
      if (single >= 0 && now[single] >= kSpeedKept * fastest) {
        steady[single] = dropped_pairing;
        best_steady = std::max(best_steady, dropped_pairing);
      }
    }
    // with no pairing's steady speed known (a pair whose other legs may not lift together, as
    // on six legs), the rule with legs in the air below
    if (best_steady > 0) {
      LegMask pick = due;
      double pick_spread = kInf, pick_now = -1;
      int pick_legs = kMaxLegs + 1;
      for (int k = 0; k < count; ++k) {
        if (now[k] < kSpeedKept * fastest || steady[k] < (1 - kSteadyTie) * best_steady) continue;
        const double spread = lateral_spread(sets[k]);
        const int legs = legs_in(sets[k]);
        const bool tie = spread < pick_spread + 1e-9;
        if (spread < pick_spread - 1e-9 ||
            (tie && (legs < pick_legs || (legs == pick_legs && now[k] > pick_now)))) {
          pick = sets[k];
          pick_spread = spread;
          pick_now = now[k];
          pick_legs = legs;
        }
      }
      return pick;
    }
  }
  // the legs due in line are weighed only once there is another partner to weigh them against
  double best = -1;
  LegMask pick = due;
  for (int j = 0; j < n_; ++j) {
    if (j == trigger || legs_[j].phase != Phase::kSupport || has_leg(returning_, j)) continue;
    const LegMask with = alone | leg_bit(j);
    if (with == due) continue;
    const LegMask air = returning_ | with;
    if (legs_in(air) > gait_.max_returning || !gait_.may_lift(air) || !holds_margin(air)) {
      continue;
    }
    if (best < 0) best = scale_if_lifted(o, u, due);
    const double sc = scale_if_lifted(o, u, with);
    if (sc > best) {
      best = sc;
      pick = with;
    }
  }
  return pick;
}

// The stroke of leg i in the steady pattern of a pairing: the time T its foot takes from its
// target to its movable limit at u, and k, its way back per second of standing at u, at v_r.
void Planner::steady_stroke(int i, Twist u, double& time, double& back) const noexcept {
  const Trajectory& tr = trajectory_at(i, geo_[i].target);
  const double rate = foot_speed(motion_, u, geo_[i].target);
  const double len = !tr.inside ? 0.0 : tr.bounded ? std::max(0.0, tr.remaining()) : kInf;
  time = rate > 0 ? len / rate : kInf;
  back = len > 0 && len < kInf
             ? rate * norm(tr.exit - geo_[i].target) / len / cfg().robot.ret.swing_speed
             : 0.0;
}

// The steady speed, as a fraction of u, of the legs of `a` returning in the top-speed pattern,
// from every leg's steady stroke (`stroke` T and `back` k, steady_stroke): with `b` != 0, `a`
// and `b` by turns, each while the other stands; with `b` == 0 (a single leg), every leg on its
// own one after another, with the headroom kSingleHeadroom. -1 when a set may not lift alone.
// A set's return takes R = c + s k R', where R' is how long it stood, c the lift, place and
// margin times and k its legs' longest way back per second of standing (steady_stroke); each
// leg may stand no longer than its stroke T. By turns: R_a = c + s k_a R_b and
// R_b = c + s k_b R_a, with s R_b <= T_a and s R_a <= T_b. One after another: each leg stands
// through the n - 1 other returns, R = c + s k (n - 1) R, with s (n - 1) R <= T.
double Planner::pairing_scale(const LegArray<double>& stroke, const LegArray<double>& back,
                              LegMask a, LegMask b) const noexcept {
  const double c = model_->lift_time() + model_->place_time() + cfg().robot.ret.margin_time;
  if (b == 0) {
    if (legs_in(a) != 1 || n_ < 2) return -1;
    double t_all = kInf, k_all = 0;
    for (int i = 0; i < n_; ++i) {
      t_all = std::min(t_all, stroke[i]);
      k_all = std::max(k_all, back[i]);
    }
    const double others = n_ - 1;
    return largest_steady_scale([&](double s) {
      const double sh = s * kSingleHeadroom;
      const double den = 1 - sh * k_all * others;
      return den <= 0 ? -kInf : t_all - sh * others * c / den;
    });
  }
  if (a == 0 || (a & b) != 0 || legs_in(a) > gait_.max_returning ||
      legs_in(b) > gait_.max_returning || !gait_.may_lift(a) || !gait_.may_lift(b)) {
    return -1;
  }
  double stroke_a = kInf, stroke_b = kInf, k_a = 0, k_b = 0;
  for (int i = 0; i < n_; ++i) {
    if (!has_leg(a | b, i)) continue;
    double& t = has_leg(a, i) ? stroke_a : stroke_b;
    double& k = has_leg(a, i) ? k_a : k_b;
    t = std::min(t, stroke[i]);
    k = std::max(k, back[i]);
  }
  return largest_steady_scale([&](double s) {
    const double den = 1 - s * s * k_a * k_b;
    if (den <= 0) return -kInf;  // the returns cannot keep up
    const double ret_a = c * (1 + s * k_a) / den, ret_b = c * (1 + s * k_b) / den;
    return std::min(stroke_a - s * ret_b, stroke_b - s * ret_a);
  });
}

// How far apart across the body the reference points c_i of a set of legs lie [m]: on a curve
// the feet's speeds differ by the yaw rate times their difference in distance from the turning
// centre, which lies on the body's lateral axis.
double Planner::lateral_spread(LegMask legs) const noexcept {
  double lo = kInf, hi = -kInf;
  for (int i = 0; i < n_; ++i) {
    if (!has_leg(legs, i)) continue;
    const double y = model_->sector(i).reference_point().y;
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  return hi >= lo ? hi - lo : 0.0;
}

// The scale of the overlapping schedule (outlook_scale) if the support legs `lift` lifted now and
// swung together to their targets (eq. (14): the longest way at v_r).
double Planner::scale_if_lifted(const Outlook& now, Twist u, LegMask lift) const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  Outlook o = now;
  double longest = 0;
  for (int i = 0; i < n_; ++i) {
    if (has_leg(lift, i)) longest = std::max(longest, norm(geo_[i].target - legs_[i].p));
  }
  for (int i = 0; i < n_; ++i) {
    if (!has_leg(lift, i)) continue;
    o.at[i] = geo_[i].target;
    o.since[i] = return_time_from(0.0, longest);
    o.ready = std::max(o.ready, o.since[i] + r.margin_time);
    way_left(i, u, o.at[i], o.rem[i], o.rate[i]);
  }
  int leg = -1;
  return outlook_scale(o, u, leg);
}

// The improved rules' second chance for the free gait's feet placing (algorithm.md §16): a
// command that changes while a foot is being put down moves its target, and the foot lands where
// it is, often near its limit under the new command, to lift again soon after. While the command
// is limited, the feet placing at least a cycle's swing short of their targets go back up and
// swing to them (kEventLiftAgain) when the cycle's limit with them on that way is higher than
// with them landing (`s`, the limit before the stability cap), by the gain rule 2 asks of a
// landing plan (required_gain), where the direction of motion has turned since they began to be
// put down (PlannerState::since_turn). Not the feet put down short on purpose since that turn
// (rule 2, the lift rule: put_down_short), and once per return, above the ground and with swing
// time left on the leg's clock, so that every return stays bounded (return_time_bound). The trial
// limit leaves the planner's schedule as it was when the feet stay on their way down.
bool Planner::lift_placing_again(Twist u, double s, PlannerOutput& out) noexcept {
  if (s >= 1.0) return false;
  const ReturnSpec& r = cfg().robot.ret;
  const double cycle_swing = r.swing_speed * cfg().robot.cycle_time;
  // the legs that may go back up, and those that would gain from it
  LegMask may = 0, short_of = 0;
  for (int i = 0; i < n_; ++i) {
    const LegState& leg = legs_[i];
    if (has_leg(returning_, i) && leg.phase == Phase::kPlacing && !leg.lifted_again &&
        !leg.put_down_short && leg.z > 0 && leg.swung < model_->swing_time_bound() - 1e-9) {
      may |= leg_bit(i);
      // the direction turned since it began to be put down (from lift height, or put down short
      // before the turn): the command moved its target
      const bool turned = since_turn_ <= (r.lift_height - leg.z) / r.place_speed + 1e-9;
      if (turned && norm(geo_[i].target - leg.p) > cycle_swing) short_of |= leg_bit(i);
    }
  }
  if (short_of == 0) return false;
  // the legs that swung together (the same swing clock) go back up together, so that they swing
  // and land together again
  LegMask again = 0;
  for (int i = 0; i < n_; ++i) {
    if (!has_leg(may, i)) continue;
    for (int j = 0; j < n_; ++j) {
      if (has_leg(short_of, j) && legs_[j].swung == legs_[i].swung) again |= leg_bit(i);
    }
  }
  const bool overlap = free_overlap_, capped = stability_capped_;
  const double chain = free_chain_scale_, before_cap = before_stability_cap_;
  for (int i = 0; i < n_; ++i) {
    if (has_leg(again, i)) legs_[i].phase = Phase::kLifting;
  }
  int leg = -1;
  Outlook o;
  limit_scale(u, leg, o);
  if (before_stability_cap_ > s * detail::required_gain(gait_) + detail::kBetter) {
    for (int i = 0; i < n_; ++i) {
      if (!has_leg(again, i)) continue;
      legs_[i].lifted_again = true;
      out.legs[i].events |= kEventLiftAgain;
    }
    return true;
  }
  for (int i = 0; i < n_; ++i) {
    if (has_leg(again, i)) legs_[i].phase = Phase::kPlacing;
  }
  free_overlap_ = overlap;
  stability_capped_ = capped;
  free_chain_scale_ = chain;
  before_stability_cap_ = before_cap;
  return false;
}

// The returns of the free gait, each leg on its own: lifting, swinging at v_r toward its target
// (its own swing time bound), placing, touchdown (algorithm.md §16). `since` is set for the legs
// that touch down, to the time within the cycle from which they stand.
void Planner::advance_free_returns(double dt, LegArray<double>& since,
                                   PlannerOutput& out) noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  const bool contact_mode = cfg().touchdown_from_contact;
  const double floor_z = contact_mode ? -cfg().touchdown_depth : 0.0;
  const double bound = model_->swing_time_bound();
  double tau = 0;
  for (int iter = 0; returning_ != 0 && tau < dt && iter < 4 * kMaxLegs + 4; ++iter) {
    double step = dt - tau;
    for (int i = 0; i < n_; ++i) {
      if (!has_leg(returning_, i)) continue;
      double e = phase_end_time(i, floor_z);
      if (legs_[i].phase == Phase::kSwinging) e = std::min(e, bound - legs_[i].swung);
      step = std::min(step, std::max(0.0, e));
    }
    LegMask up = 0;  // the legs that reach lift height together: they swing as a group
    LegMask arrived = 0;
    for (int i = 0; i < n_; ++i) {
      if (!has_leg(returning_, i)) continue;
      LegState& leg = legs_[i];
      if (leg.phase == Phase::kLifting) {
        leg.z = std::min(r.lift_height, leg.z + r.lift_speed * step);
        if (leg.z >= r.lift_height - kReached) up |= leg_bit(i);
      } else if (leg.phase == Phase::kSwinging) {
        const Vec2 d = geo_[i].target - leg.p;
        const double dist = norm(d);
        const double move = leg.swing_factor * r.swing_speed * step;
        leg.swung = std::min(bound, leg.swung + step);  // an ulp past the bound is on it
        if (move >= dist - kReached) {
          leg.p = geo_[i].target;
          leg.phase = Phase::kPlacing;
          out.legs[i].events |= kEventPlace;
          arrived |= leg_bit(i);
        } else {
          leg.p = model_->sector(i).clamp(leg.p + d * (move / dist));
          if (leg.swung >= bound - 1e-12) {
            leg.phase = Phase::kPlacing;
            out.legs[i].events |= kEventSwingTimeout;
          }
        }
      } else if (leg.phase == Phase::kPlacing) {
        leg.z = std::max(floor_z, leg.z - r.place_speed * step);
      }
    }
    // the legs that swing together (lifted together, the same swing clock) are put down where
    // they are when the first of them arrives, as a group of the fixed gaits (algorithm.md §16):
    // a command that changes while they swing moves their targets, and apart they would land
    // apart
    // (the legs that arrived are placing already, so swinging_with does not find them)
    for (int i = 0; i < n_; ++i) {
      if (!has_leg(returning_, i) || legs_[i].phase != Phase::kSwinging) continue;
      for (int j = 0; j < n_; ++j) {
        if (has_leg(arrived, j) && legs_[j].swung == legs_[i].swung) {
          legs_[i].phase = Phase::kPlacing;
          out.legs[i].events |= kEventEarlyPlacing;
          break;
        }
      }
    }
    // eq. (14) for the legs lifted together: the longest way at v_r, the others at C_rt v_r, so
    // that they arrive together
    double longest = 0;
    for (int i = 0; i < n_; ++i) {
      if (has_leg(up, i)) longest = std::max(longest, norm(geo_[i].target - legs_[i].p));
    }
    for (int i = 0; i < n_; ++i) {
      if (!has_leg(up, i)) continue;
      legs_[i].z = r.lift_height;
      legs_[i].phase = Phase::kSwinging;
      legs_[i].swing_factor = longest > 0 ? norm(geo_[i].target - legs_[i].p) / longest : 1.0;
      out.legs[i].events |= kEventSwing;
    }
    tau = std::min(dt, tau + step);
    for (int i = 0; i < n_; ++i) {
      LegState& leg = legs_[i];
      if (!has_leg(returning_, i) || leg.phase != Phase::kPlacing) continue;
      if (leg.z <= floor_z + kReached) {
        if (contact_mode) out.legs[i].events |= kEventTouchdownNoContact;
        leg.phase = Phase::kSupport;
        leg.z = 0;
        leg.end_return_flags();
        since[i] = tau;
        out.legs[i].events |= kEventTouchdown;
        returning_ &= ~leg_bit(i);
      }
    }
  }
}

}  // namespace pedgait
