// The return-time chain (algorithm.md §3, §4): t_m of the support legs, the order of the support
// groups, the predicted return times t_r and t'_r, and the lift condition, eqs. (2)-(7), (15)-(17).
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "pedgait/planner.hpp"
#include "planner_search.hpp"

namespace pedgait {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double Planner::remaining(int leg) const noexcept {
  const Trajectory& tr = geo_[leg].traj;
  if (!tr.inside) return 0.0;
  if (!tr.bounded) return kInf;
  return std::max(0.0, tr.remaining());
}

// t_m of a support leg at scale s of the command, eq. (2)
// A foot already at its limit has t_m = 0 whatever the scale, so that the lift rule can free it.
double Planner::time_to_limit(int leg, double s) const noexcept {
  const double rem = remaining(leg);
  if (rem <= 1e-12 && geo_[leg].rate > 0) return 0.0;
  const double rate = geo_[leg].rate * s;
  if (rate <= 0 || rem == kInf) return kInf;
  return rem / rate;
}

// Support groups ordered by increasing t_m (the order does not depend on the scale); returns
// their number.
int Planner::order_support_groups(LegArray<int>& order,
                                  LegArray<LegMask>* legs_in_line) const noexcept {
  const LegArray<LegMask>& legs = group_mask_;
  LegArray<double> key{};
  int n = 0;
  for (int g = 0; g < gait_.group_count; ++g) {
    if ((legs[g] & returning_) != 0) continue;
    double k = kInf;
    for (LegMask m = legs[g]; m != 0; m &= m - 1) {
      k = std::min(k, time_to_limit(std::countr_zero(m), 1.0));
    }
    detail::insert_in_order(key, order, n++, k, g);
  }
  if (legs_in_line != nullptr) {
    for (int k = 0; k < n; ++k) (*legs_in_line)[k] = legs[order[k]];
  }
  return n;
}

// One link of the return-time chain, eqs. (3) and (15): the group lifts after t_prev, from
// where its feet will be then, and returns to its targets.
double Planner::chain_step(LegMask legs, double t_prev, Twist u) const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  double t = t_prev;
  const FixedPointMotion motion(u, t_prev);  // the same for every foot of the group
  for (LegMask m = legs; m != 0; m &= m - 1) {
    const int i = std::countr_zero(m);
    const Vec2 lift_off = motion(legs_[i].p);
    t = std::max(t, t_prev + model_->lift_time() + norm(geo_[i].target - lift_off) / r.swing_speed +
                        model_->place_time());
  }
  return t;
}

// Shortest time to put the returning group down, eqs. (4), (5), (16).
double Planner::shortest_putdown_time() const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  double t = r.margin_time;
  if (returning_ == 0) return t;
  for (int i = 0; i < n_; ++i) {
    if (!has_leg(returning_, i)) continue;
    if (legs_[i].phase != Phase::kSupport) {
      t = std::max(t, std::max(0.0, legs_[i].z) / r.place_speed + r.margin_time);
    }
  }
  return t;
}

// Time to complete the present return, eqs. (9), (18).
double Planner::complete_return_time() const noexcept {
  const ReturnSpec& r = cfg().robot.ret;
  double t = r.margin_time;
  if (returning_ == 0) return t;
  for (int i = 0; i < n_; ++i) {
    if (!has_leg(returning_, i)) continue;
    const LegState& leg = legs_[i];
    const double swing = norm(geo_[i].target - leg.p) / r.swing_speed;
    double ti = r.margin_time;
    switch (leg.phase) {
      case Phase::kLifting:
        ti = (r.lift_height - leg.z) / r.lift_speed + swing + model_->place_time() + r.margin_time;
        break;
      case Phase::kSwinging:
        ti = swing + model_->place_time() + r.margin_time;
        break;
      case Phase::kPlacing:
        ti = std::max(0.0, leg.z) / r.place_speed + r.margin_time;
        break;
      case Phase::kSupport:
        break;
    }
    t = std::max(t, ti);
  }
  return t;
}

// Time from the start of the cycle at which a placing foot reaches the lowest point of its
// descent and stands by geometry (the ground, or touchdown_depth below it when touchdown comes
// from contact) [s].
double Planner::placing_touchdown_time(int leg) const noexcept {
  const double floor_z = cfg().touchdown_from_contact ? -cfg().touchdown_depth : 0.0;
  return std::max(0.0, legs_[leg].z - floor_z) / cfg().robot.ret.place_speed;
}

// ---- lift rule, eqs. (7), (17)

bool Planner::lift_condition(Twist u_lim, double s, int* trigger) const noexcept {
  LegArray<int> order{};
  LegArray<LegMask> legs{};
  const int n = order_support_groups(order, &legs);
  const double tol = cfg().lift_tolerance;
  double t = shortest_putdown_time();
  for (int k = 0; k < n; ++k) {
    double tm = kInf;
    int leg = -1;
    for (LegMask m = legs[k]; m != 0; m &= m - 1) {
      const int i = std::countr_zero(m);
      const double ti = time_to_limit(i, s);
      if (leg < 0 || ti < tm) {
        tm = ti;
        leg = i;
      }
    }
    if (tm <= t * (1 + tol) + 1e-12) {
      if (trigger != nullptr) *trigger = leg;
      return true;
    }
    if (k + 1 < n) t = chain_step(legs[k], t, u_lim);
  }
  return false;
}

}  // namespace pedgait
