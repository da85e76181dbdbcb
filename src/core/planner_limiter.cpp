// Velocity limitation (algorithm.md §5, §10): the acceleration ramp, the gait's limit of eqs.
// (8)-(13) and (18)-(21), and the cycle's cap that keeps every standing foot inside its sector.
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "pedgait/planner.hpp"
#include "pedgait/support.hpp"
#include "planner_search.hpp"

namespace pedgait {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kOffTarget = 1e-3;  // [m] a landing this far from its target is off it
// how far the improved limit of groups in the air by turns may run above its chain (half of the
// 0.1 m/s step of a spike, and the yaw rate that makes a significant command)
constexpr double kAboveChainSpeed = 0.05;   // [m/s]
constexpr double kAboveChainYawRate = 0.1;  // [rad/s]
// the free gait returns legs together only when that holds a speed clearly above one leg after
// another (2 %), or when one after another cannot move at all: one after another is tight exactly
// when its lift rule is due, and pairs taken then would stay in step
constexpr double kPairsGain = 1.02;
}  // namespace

// ---- velocity limitation, eqs. (8)-(13) and (18)-(21), combined commands per algorithm.md §5.1

// The command for this cycle under the acceleration bounds: from the last cycle's u' toward
// `wanted` on the straight line in (v, w), by at most bound x dt in each bounded component.
Twist Planner::slew_command(Twist wanted) const noexcept {
  const double dt = cfg().robot.cycle_time;
  const Twist d{wanted.v - executed_.v, wanted.w - executed_.w};
  double f = 1.0;
  const auto bound = [&](double change, double rate) {
    if (rate > 0 && std::abs(change) > rate * dt) f = std::min(f, rate * dt / std::abs(change));
  };
  bound(d.v, cfg().max_acceleration);
  bound(d.w, cfg().max_yaw_acceleration);
  if (f >= 1.0) return wanted;  // reached within the cycle: exactly the command
  return {executed_.v + f * d.v, executed_.w + f * d.w};
}

// The guarantee of the cycle, whatever the gait's rules predicted: no foot that stands during
// any part of this cycle may pass its movable limit before the cycle ends. A support foot moves
// s dl/dt dt along its trajectory, which lies inside its sector up to the limit, so
// s <= (l_max - l) / (dl/dt dt); a placing foot that reaches the ground within the cycle stands
// for the rest of it (docs/algorithm.md, "The guarantee in every mode").
double Planner::cycle_cap(Twist u, double s, int& limiting_leg) const noexcept {
  const double dt = cfg().robot.cycle_time;
  for (int i = 0; i < n_; ++i) {
    double standing = 0, rate = 0, rem = 0;
    if (legs_[i].phase == Phase::kSupport) {
      standing = dt;
      rate = geo_[i].rate;
      rem = remaining(i);
    } else if (legs_[i].phase == Phase::kPlacing) {
      standing = dt - placing_touchdown_time(i);
      if (standing <= 0) continue;
      const Trajectory& tr = trajectory_at(i, legs_[i].p);
      rate = foot_speed(motion_, u, legs_[i].p);
      rem = !tr.inside ? 0.0 : tr.bounded ? std::max(0.0, tr.remaining()) : kInf;
    } else {
      continue;
    }
    if (rate <= 0 || rem == kInf) continue;
    const double b = rem / (rate * standing);
    if (b < s) {
      s = b;
      limiting_leg = i;
    }
  }
  return s < 1e-9 ? 0.0 : s;  // a speed of nanometres per second is a stop
}

// A returning foot being put down away from its present target, or a swing that will end short of
// it: put down early, or sent to the target of a command that has changed since. The improved
// rules' chain then accounts for where it will stand (algorithm.md §15).
bool Planner::landing_off_target() const noexcept {
  const double swing_end = swing_end_time();
  for (int i = 0; i < n_; ++i) {
    if (!has_leg(returning_, i)) continue;
    if (legs_[i].phase == Phase::kPlacing && norm(legs_[i].p - geo_[i].target) > kOffTarget) {
      return true;
    }
    // a swing that will end short of this foot's target (the target moved after C_rt was fixed)
    if (legs_[i].phase == Phase::kSwinging &&
        norm(swing_landing(i, swing_end) - geo_[i].target) > kOffTarget) {
      return true;
    }
  }
  return false;
}

// A group is in the air and the body would speed up by more than half a spike's step (0.05 m/s, or
// 0.1 rad/s) from the last cycle at scale s of the command.
bool Planner::rising_while_returning(Twist u, double s) const noexcept {
  if (returning_ == 0) return false;
  return std::abs(u.v * s) - std::abs(executed_.v) > kAboveChainSpeed ||
         std::abs(u.w * s) - std::abs(executed_.w) > kAboveChainYawRate;
}

// How far above a chain's scale the improved limit may run while legs are in the air: half of a
// spike's 0.1 m/s step, and the yaw rate that makes a significant command, as a fraction of u.
double Planner::above_chain_extra(Twist u) const noexcept {
  double extra = kInf;
  if (u.v != 0) extra = std::min(extra, kAboveChainSpeed / std::abs(u.v));
  if (u.w != 0) extra = std::min(extra, kAboveChainYawRate / std::abs(u.w));
  return extra;
}

// The last cycle's limited command u' as a scale of u, where u' lies along u (the command has
// not changed, or only its size): the guess from which the root searches of the cycle's limit
// start (outlook_scale; with the improved rules also eq. (13)'s chain). -1 where there is none.
double Planner::last_scale(Twist u) const noexcept {
  const double s = std::abs(u.v) >= std::abs(u.w) ? executed_.v / u.v : executed_.w / u.w;
  if (!(s > 0 && s < 1)) return -1.0;
  const bool along = std::abs(executed_.v - s * u.v) <= 1e-12 * std::abs(u.v) &&
                     std::abs(executed_.w - s * u.w) <= 1e-12 * std::abs(u.w);
  return along ? s : -1.0;
}

// The free gait's limit before rule 2's plans: the chain of the coming returns one leg after
// another while it holds at least 1/kPairsGain of what the overlapping schedule holds (or when
// that cannot move at all), else the overlapping schedule; `free_overlap_` says which, for the
// cycle's lift rule (algorithm.md §16). The overlapping schedule is searched first: the chain one
// leg after another has its slack falling as s rises (but where the order of the legs changes),
// so one evaluation at the bound it must reach tells whether it is searched at all.
// With `present_only`, the legs in the air are held until the present returns are complete, as
// eqs. (13) and (20) hold them; else until their next lift (algorithm.md §16). `o` is the
// outlook of the present state (outlook_now).
double Planner::free_limit_scale(const Outlook& o, Twist u, int& limiting_leg,
                                 bool present_only) const noexcept {
  struct PresentReturnsOnly {
    bool& flag;
    bool was;
    PresentReturnsOnly(bool& f, bool on) noexcept : flag(f), was(f) { flag = on; }
    ~PresentReturnsOnly() { flag = was; }
  } present(present_returns_only_, present_only);
  free_overlap_ = false;
  int single_leg = -1;
  const double bound = first_link_scale(o, false, single_leg);
  if (bound >= 1.0 && outlook_slack(o, u, 1.0, nullptr, true) >= 0) return 1.0;
  free_overlap_ = true;
  int overlap_leg = -1;
  const double guess = last_scale(u);
  const double overlap = outlook_scale(o, u, overlap_leg, 0.0, guess);
  const double need = overlap / kPairsGain;
  free_overlap_ = false;
  single_leg = -1;
  const double single = bound >= need ? outlook_scale(o, u, single_leg, need, guess) : 0.0;
  if (single > 0 && single >= need) {
    limiting_leg = single_leg;
    return single;
  }
  free_overlap_ = true;
  limiting_leg = overlap_leg;
  return overlap;
}

// The gait's limit and the cycle's cap: the paper's limit, or with the improved rules, while a
// foot is being put down away from its target, the chain over every group with that foot where it
// will land (algorithm.md §15).
double Planner::limit_scale(Twist u, int& limiting_leg, Outlook& now) const noexcept {
  limiting_leg = -1;
  double s = 1.0;
  if (gait_.free) {
    // the free gait: the chain of the coming returns one leg after another, or overlapping (each
    // leg as soon as the legs in the air with it are allowed); one after another while that
    // holds the command or nearly, and the lift rule of the cycle follows the schedule chosen
    // (algorithm.md §16)
    outlook_now(u, now);
    const Outlook& o = now;
    s = free_limit_scale(o, u, limiting_leg, true);
    // with the improved rules, while legs are in the air, no faster than half a spike's step
    // above the limit that holds them until their next lift (as for trot and pace below: the fall
    // once they are down would be a spike)
    if (cfg().rules == PlannerRules::kImproved && rising_while_returning(u, s)) {
      const bool overlap = free_overlap_;  // the lift rule follows the schedule of the limit
      int full_leg = -1;
      const double above_full = free_limit_scale(o, u, full_leg, false) + above_chain_extra(u);
      free_overlap_ = overlap;
      if (above_full < s) {
        s = above_full;
        limiting_leg = full_leg;
      }
    }
    free_chain_scale_ = s;
  } else if (cfg().rules == PlannerRules::kPaper) {
    s = gait_limit_scale(u, limiting_leg);
  } else {
    // the improved rules: the chain over every group (rule 1) while a foot lands off its target,
    // or, with groups in the air by turns, when the paper's limit would let the body speed up by
    // more than half a spike's step while a group is in the air (its fall when that group is
    // down and the next lifts would be a spike)
    const bool by_turns = gait_.limiter == LimiterPolicy::kWhileReturning;
    const bool off_target = landing_off_target();
    int paper_leg = -1;
    const double paper = by_turns || !off_target ? gait_limit_scale(u, paper_leg) : 0.0;
    if (!off_target && !(by_turns && rising_while_returning(u, paper))) {
      s = paper;
      limiting_leg = paper_leg;
    } else {
      Outlook o;
      outlook_now(u, o);
      s = outlook_scale(o, u, limiting_leg, 0.0, last_scale(u));
      // groups in the air by turns: up to half a spike's step above the chain, never above the
      // paper's limit (the fall back to the chain's speed stays under a spike's)
      if (by_turns && paper > s) {
        s = std::min(paper, s + above_chain_extra(u));
        if (s == paper) limiting_leg = paper_leg;
      }
    }
  }
  // the returns landing short of their targets when that is faster (rule 2)
  if (cfg().rules == PlannerRules::kImproved) {
    const double base = s;
    s = planned_landing_scale(u, base, limiting_leg);
    // the free gait with legs in the air together and one leg after another chosen: the landing
    // plans under the overlapping schedule too, taken with its lift rule when they hold clearly
    // more (kPairsGain, as for the limit). One after another holds the legs in the air until the
    // present returns are complete and lifts the others one by one, so its plans gain little by
    // landing short, while the overlapping schedule lets a leg near its limit lift as soon as a
    // short landing frees its place (algorithm.md §16)
    if (gait_.free && !free_overlap_ && legs_in(returning_) >= 2) {
      free_overlap_ = true;
      int plan_leg = limiting_leg;
      const double overlap = planned_landing_scale(u, base, plan_leg);
      if (overlap > kPairsGain * s) {
        s = overlap;
        limiting_leg = plan_leg;
      } else {
        free_overlap_ = false;
      }
    }
  }
  s = cycle_cap(u, s, limiting_leg);
  stability_capped_ = false;
  before_stability_cap_ = s;
  if (gait_.free) {
    const double held = stability_cap(u, s);
    if (held < s) {
      stability_capped_ = true;
      limiting_leg = -1;
      s = held;
    }
  }
  return s;
}

// The stability margin of the feet standing now (the legs just lifted not among them) and the
// wheels at the end of the cycle, the body moving at scale s of u: the support feet stay fixed in
// the world, so in the body frame they move as the body's rigid motion takes them (advance).
double Planner::margin_after(Twist u, double s) const noexcept {
  const FixedPointMotion motion({u.v * s, u.w * s}, cfg().robot.cycle_time);
  LegArray<Vec2> feet{};
  LegMask standing = 0;
  for (int i = 0; i < n_; ++i) {
    if (legs_[i].phase != Phase::kSupport) continue;
    feet[i] = s == 0 ? legs_[i].p : motion(legs_[i].p);
    standing |= leg_bit(i);
  }
  return support_margin(cfg().robot, feet, standing);
}

// The free gait's stability cap (algorithm.md §16): while legs are in the air, the support left
// holds the centre of mass by the gait's margin at the end of the cycle; a lift checks the margin
// where the feet are, and the body's motion during the return moves the support under it. The
// largest scale up to s at which it does; where the margin is already under the minimum, it may
// not fall further. Feet that touch down in the cycle only widen the support.
double Planner::stability_cap(Twist u, double s) const noexcept {
  if (returning_ == 0 || s <= 0) return s;
  // the margin at s already holds the gait's minimum: nothing to cap, whatever the margin now
  const double at_s = margin_after(u, s);
  if (at_s >= gait_.min_stability_margin) return s;
  const double now = margin_after(u, 0.0);
  if (!(now > -kInf)) return s;  // no polygon to keep (fewer than three points)
  const double need = std::min(gait_.min_stability_margin, now);
  const double g_s = at_s - need;
  if (g_s >= 0) return s;
  const double lo = detail::largest_feasible(0.0, now - need, s, g_s, 1e-9 * s,
                                             [&](double sc) { return margin_after(u, sc) - need; });
  return lo < 1e-9 ? 0.0 : lo;
}

// The limit of the gait's rules: eqs. (12), (13) for creep, (20), (21) for trot and pace.
double Planner::gait_limit_scale(Twist u, int& limiting_leg) const noexcept {
  const bool every = gait_.limiter == LimiterPolicy::kEverySupportGroup;
  if (!every && returning_ == 0) return 1.0;  // every leg in support: no limitation

  LegArray<int> order{};
  LegArray<LegMask> group_legs{};
  const int n = order_support_groups(order, &group_legs);
  const double t0 = complete_return_time();

  // eqs. (12), (20), (21): t_m >= t'_r(0) bounds s in closed form for the first support group
  // and for the legs of the returning group already on the ground
  double s = 1.0;
  const auto bound = [&](int i, double t_prev) {
    const double rate = geo_[i].rate;
    if (rate <= 0 || t_prev <= 0) return;
    const double b = remaining(i) / (rate * t_prev);
    if (b < s) {
      s = b;
      limiting_leg = i;
    }
  };
  for (int i = 0; i < n_; ++i) {
    const int g = gait_.group_of_leg[i];
    if ((n > 0 && g == order[0]) || (has_leg(returning_, i) && legs_[i].phase == Phase::kSupport)) {
      bound(i, t0);
    }
  }
  // a returning foot that touches down within this cycle (where it is: placing is vertical)
  // is held like the feet of its group already down: it must not reach its limit before the
  // group's return is complete, t'_r(0) from now
  const double dt = cfg().robot.cycle_time;
  for (int i = 0; i < n_; ++i) {
    if (legs_[i].phase != Phase::kPlacing) continue;
    const double touchdown = placing_touchdown_time(i);
    if (touchdown >= dt) continue;
    const Trajectory& tr = trajectory_at(i, legs_[i].p);
    const double rate = foot_speed(motion_, u, legs_[i].p);
    if (rate <= 0 || (tr.inside && !tr.bounded)) continue;
    const double rem = tr.inside ? std::max(0.0, tr.remaining()) : 0.0;
    const double b = rem / (rate * std::max(t0 - touchdown, dt - touchdown));
    if (b < s) {
      s = b;
      limiting_leg = i;
    }
  }
  if (s < 1e-9) s = 0.0;  // a speed of nanometres per second is a stop
  if (!every || n < 2) return s;

  // the later groups' legs with their way left and rate: the same in every evaluation of the
  // slack
  LegArray<int> leg_at{}, end{};
  LegArray<double> rem_at{}, rate_at{};
  int later = 0;  // legs of the later groups so far
  for (int k = 1; k < n; ++k) {
    for (LegMask m = group_legs[k]; m != 0; m &= m - 1) {
      const int i = std::countr_zero(m);
      leg_at[later] = i;
      rem_at[later] = remaining(i);
      rate_at[later++] = geo_[i].rate;
    }
    end[k] = later;
  }
  // creep, eq. (13): the later support groups; their predicted lift-off points depend on the
  // limited speed itself (algorithm.md §4, convention), so solve for the largest feasible s
  // slack(s) = min over the later groups of rem - s dl/dt t'_r(g-1) at s: feasible when >= 0,
  // falling as s rises (the bound falls as s rises)
  const auto slack = [&](double sc, int* failing) {
    const Twist us{u.v * sc, u.w * sc};
    double t = chain_step(group_legs[0], t0, us);
    double worst = kInf;
    for (int k = 1; k < n; ++k) {
      for (int j = end[k - 1]; j < end[k]; ++j) {
        const double sl = rem_at[j] - sc * rate_at[j] * t;
        if (sl < worst) {
          worst = sl;
          if (failing) *failing = leg_at[j];
        }
      }
      if (k + 1 < n) t = chain_step(group_legs[k], t, us);
    }
    return worst;
  };
  int failing = -1;
  double g_hi = slack(s, &failing);
  if (g_hi >= 0) return s;
  // the largest feasible scale below s; with the improved rules, searched from the last cycle's
  // scale (the paper's rules keep the paper runs' bits: the search over the whole bracket)
  double lo = 0;
  if (cfg().rules == PlannerRules::kPaper) {
    lo = detail::largest_feasible(0.0, slack(0.0, nullptr), s, g_hi, 1e-12 * s,
                                  [&](double sc) { return slack(sc, nullptr); });
  } else {
    lo = detail::largest_feasible_near(0.0, std::numeric_limits<double>::quiet_NaN(), s, g_hi,
                                       1e-12 * s, last_scale(u),
                                       [&](double sc) { return slack(sc, nullptr); });
  }
  limiting_leg = failing;
  return lo < 1e-9 ? 0.0 : lo;  // a speed of nanometres per second is a stop
}

}  // namespace pedgait
