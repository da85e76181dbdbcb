// One planner cycle (algorithm.md §6): command, geometry, velocity limitation, predictions and lift
// rule, phase transitions, advance, outputs.
#include "pedgait/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pedgait {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::kSupport:
      return "support";
    case Phase::kLifting:
      return "lifting";
    case Phase::kSwinging:
      return "swinging";
    case Phase::kPlacing:
      return "placing";
  }
  return "unknown";
}

const char* result_name(Result r) {
  switch (r) {
    case Result::kOk:
      return "ok";
    case Result::kNonFiniteCommand:
      return "non-finite command";
  }
  return "unknown";
}

void validate(const PlannerConfig& config) {
  validate(config.robot);
  validate(config.gait);
  if (!std::isfinite(config.touchdown_depth) || config.touchdown_depth < 0 ||
      config.touchdown_depth >= config.robot.hip_height) {
    throw ConfigError("touchdown_depth", "must be a finite number in [0, hip_height)");
  }
  if (!std::isfinite(config.lift_tolerance) || config.lift_tolerance < 0 ||
      config.lift_tolerance > 1e-2) {
    throw ConfigError("lift_tolerance", "must be a finite number in [0, 0.01]");
  }
  if (!std::isfinite(config.max_acceleration) || config.max_acceleration < 0) {
    throw ConfigError("max_acceleration", "must be a finite number >= 0 (0: no bound)");
  }
  if (!std::isfinite(config.max_yaw_acceleration) || config.max_yaw_acceleration < 0) {
    throw ConfigError("max_yaw_acceleration", "must be a finite number >= 0 (0: no bound)");
  }
  if (!std::isfinite(config.max_swing_time) || config.max_swing_time < 0) {
    throw ConfigError("max_swing_time", "must be a finite number >= 0 (0: automatic)");
  }
}

Planner::Planner(const PlannerConfig& config) : config_(config) {
  validate(config_);
  for (int i = 0; i < kLegCount; ++i) sectors_[i] = Sector(config_.robot.legs[i]);
  t_up_ = config_.robot.ret.lift_height / config_.robot.ret.lift_speed;
  t_down_ = config_.robot.ret.lift_height / config_.robot.ret.place_speed;
  // the longest straight swing inside a sector, at v_r (docs/algorithm.md, "Bounded returns")
  double longest = 0;
  for (const Sector& s : sectors_) longest = std::max(longest, s.diameter());
  swing_bound_ =
      config_.max_swing_time > 0 ? config_.max_swing_time : longest / config_.robot.ret.swing_speed;
  reset();
}

double Planner::return_time_bound() const noexcept {
  const double depth = config_.touchdown_from_contact ? config_.touchdown_depth : 0.0;
  return t_up_ + swing_bound_ + t_down_ + depth / config_.robot.ret.place_speed;
}

void Planner::reset() noexcept {
  for (int i = 0; i < kLegCount; ++i) {
    legs_[i] = LegState{Phase::kSupport, sectors_[i].reference_point(), 0.0, 1.0};
  }
  returning_group_ = -1;
  lift_pending_ = false;
  swing_elapsed_ = 0;
  last_direction_ = {1.0, 0.0};
  motion_ = foot_motion(last_direction_);
  has_geometry_ = false;
  has_targets_ = false;
  executed_ = {};
}

bool Planner::group_on_ground(int group) const noexcept {
  for (int i = 0; i < kLegCount; ++i) {
    if (config_.gait.group_of_leg[i] == group && legs_[i].phase != Phase::kSupport) return false;
  }
  return true;
}

// ---- geometry of the cycle (algorithm.md §6 step 2)

void Planner::update_geometry(Twist u, bool commanded) noexcept {
  const FootMotion m = foot_motion(commanded ? u : last_direction_);
  const bool same = has_geometry_ && m.moving == motion_.moving && m.turning == motion_.turning &&
                    m.centre == motion_.centre && m.angular_dir == motion_.angular_dir &&
                    m.line_dir == motion_.line_dir;
  // x_d depends only on the direction of motion: recompute when it changes (algorithm.md §2.1)
  if (!same || !has_targets_ || commanded != targets_commanded_) {
    for (int i = 0; i < kLegCount; ++i) {
      geo_[i].target =
          commanded ? target_landing_point(sectors_[i], m) : sectors_[i].reference_point();
    }
    has_targets_ = true;
    targets_commanded_ = commanded;
  }
  // trajectories of the support feet; those of the last cycle's end still hold for the same
  // direction
  for (int i = 0; i < kLegCount; ++i) {
    if (legs_[i].phase != Phase::kSupport) continue;
    if (!same || !geo_[i].valid) {
      geo_[i].traj = instantaneous_trajectory(sectors_[i], m, legs_[i].p);
      geo_[i].valid = true;
    }
    geo_[i].rate = commanded ? foot_speed(m, u, legs_[i].p) : 0.0;
  }
  motion_ = m;
  has_geometry_ = true;
}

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
int Planner::order_support_groups(std::array<int, kLegCount>& order) const noexcept {
  std::array<double, kLegCount> key{};
  int n = 0;
  for (int g = 0; g < config_.gait.group_count; ++g) {
    if (g == returning_group_) continue;
    double k = kInf;
    for (int i = 0; i < kLegCount; ++i) {
      if (config_.gait.group_of_leg[i] == g) k = std::min(k, time_to_limit(i, 1.0));
    }
    // insertion keeps equal keys in group order: deterministic
    int j = n++;
    while (j > 0 && key[j - 1] > k) {
      key[j] = key[j - 1];
      order[j] = order[j - 1];
      --j;
    }
    key[j] = k;
    order[j] = g;
  }
  return n;
}

// One link of the return-time chain, eqs. (3) and (15): the group lifts after t_prev, from
// where its feet will be then, and returns to its targets.
double Planner::chain_step(int group, double t_prev, Twist u) const noexcept {
  const ReturnSpec& r = config_.robot.ret;
  double t = t_prev;
  for (int i = 0; i < kLegCount; ++i) {
    if (config_.gait.group_of_leg[i] != group) continue;
    const Vec2 lift_off = world_fixed_point_after(legs_[i].p, u, t_prev);
    t = std::max(t, t_prev + t_up_ + norm(geo_[i].target - lift_off) / r.swing_speed + t_down_);
  }
  return t;
}

// Shortest time to put the returning group down, eqs. (4), (5), (16).
double Planner::shortest_putdown_time() const noexcept {
  const ReturnSpec& r = config_.robot.ret;
  double t = r.margin_time;
  if (returning_group_ < 0) return t;
  for (int i = 0; i < kLegCount; ++i) {
    if (config_.gait.group_of_leg[i] != returning_group_) continue;
    if (legs_[i].phase != Phase::kSupport) {
      t = std::max(t, std::max(0.0, legs_[i].z) / r.place_speed + r.margin_time);
    }
  }
  return t;
}

// Time to complete the present return, eqs. (9), (18).
double Planner::complete_return_time() const noexcept {
  const ReturnSpec& r = config_.robot.ret;
  double t = r.margin_time;
  if (returning_group_ < 0) return t;
  for (int i = 0; i < kLegCount; ++i) {
    if (config_.gait.group_of_leg[i] != returning_group_) continue;
    const LegState& leg = legs_[i];
    const double swing = norm(geo_[i].target - leg.p) / r.swing_speed;
    double ti = r.margin_time;
    switch (leg.phase) {
      case Phase::kLifting:
        ti = (r.lift_height - leg.z) / r.lift_speed + swing + t_down_ + r.margin_time;
        break;
      case Phase::kSwinging:
        ti = swing + t_down_ + r.margin_time;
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

// ---- velocity limitation, eqs. (8)-(13) and (18)-(21), combined commands per algorithm.md §5.1

// The command for this cycle under the acceleration bounds: from the last cycle's u' toward
// `wanted` on the straight line in (v, w), by at most bound x dt in each bounded component.
Twist Planner::slew_command(Twist wanted) const noexcept {
  const double dt = config_.robot.cycle_time;
  const Twist d{wanted.v - executed_.v, wanted.w - executed_.w};
  double f = 1.0;
  const auto bound = [&](double change, double rate) {
    if (rate > 0 && std::abs(change) > rate * dt) f = std::min(f, rate * dt / std::abs(change));
  };
  bound(d.v, config_.max_acceleration);
  bound(d.w, config_.max_yaw_acceleration);
  if (f >= 1.0) return wanted;  // reached within the cycle: exactly the command
  return {executed_.v + f * d.v, executed_.w + f * d.w};
}

// Time from the start of the cycle at which a placing foot reaches the lowest point of its
// descent and stands by geometry (the ground, or touchdown_depth below it when touchdown comes
// from contact) [s].
double Planner::placing_touchdown_time(int leg) const noexcept {
  const double floor_z = config_.touchdown_from_contact ? -config_.touchdown_depth : 0.0;
  return std::max(0.0, legs_[leg].z - floor_z) / config_.robot.ret.place_speed;
}

// The guarantee of the cycle, whatever the gait's rules predicted: no foot that stands during
// any part of this cycle may pass its movable limit before the cycle ends. A support foot moves
// s dl/dt dt along its trajectory, which lies inside its sector up to the limit, so
// s <= (l_max - l) / (dl/dt dt); a placing foot that reaches the ground within the cycle stands
// for the rest of it (docs/algorithm.md, "The guarantee in every mode").
double Planner::cycle_cap(Twist u, double s, int& limiting_leg) const noexcept {
  const double dt = config_.robot.cycle_time;
  for (int i = 0; i < kLegCount; ++i) {
    double standing = 0, rate = 0, rem = 0;
    if (legs_[i].phase == Phase::kSupport) {
      standing = dt;
      rate = geo_[i].rate;
      rem = remaining(i);
    } else if (legs_[i].phase == Phase::kPlacing) {
      standing = dt - placing_touchdown_time(i);
      if (standing <= 0) continue;
      const Trajectory tr = instantaneous_trajectory(sectors_[i], motion_, legs_[i].p);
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

double Planner::limit_scale(Twist u, int& limiting_leg) const noexcept {
  limiting_leg = -1;
  const double s = gait_limit_scale(u, limiting_leg);
  return cycle_cap(u, s, limiting_leg);
}

// The limit of the gait's rules: eqs. (12), (13) for creep, (20), (21) for trot and pace.
double Planner::gait_limit_scale(Twist u, int& limiting_leg) const noexcept {
  const bool every = config_.gait.limiter == LimiterPolicy::kEverySupportGroup;
  if (!every && returning_group_ < 0) return 1.0;  // four legs in support: no limitation

  std::array<int, kLegCount> order{};
  const int n = order_support_groups(order);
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
  for (int i = 0; i < kLegCount; ++i) {
    const int g = config_.gait.group_of_leg[i];
    if ((n > 0 && g == order[0]) || (g == returning_group_ && legs_[i].phase == Phase::kSupport)) {
      bound(i, t0);
    }
  }
  // a returning foot that touches down within this cycle (where it is: placing is vertical)
  // is held like the feet of its group already down: it must not reach its limit before the
  // group's return is complete, t'_r(0) from now
  const double dt = config_.robot.cycle_time;
  for (int i = 0; i < kLegCount; ++i) {
    if (legs_[i].phase != Phase::kPlacing) continue;
    const double touchdown = placing_touchdown_time(i);
    if (touchdown >= dt) continue;
    const Trajectory tr = instantaneous_trajectory(sectors_[i], motion_, legs_[i].p);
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

  // creep, eq. (13): the later support groups; their predicted lift-off points depend on the
  // limited speed itself (algorithm.md §4, convention), so solve for the largest feasible s
  // slack(s) = min over the later groups of rem - s dl/dt t'_r(g-1) at s: feasible when >= 0,
  // falling as s rises (the bound falls as s rises)
  const auto slack = [&](double sc, int* failing) {
    const Twist us{u.v * sc, u.w * sc};
    double t = chain_step(order[0], t0, us);
    double worst = kInf;
    for (int k = 1; k < n; ++k) {
      for (int i = 0; i < kLegCount; ++i) {
        if (config_.gait.group_of_leg[i] != order[k]) continue;
        const double sl = remaining(i) - sc * geo_[i].rate * t;
        if (sl < worst) {
          worst = sl;
          if (failing) *failing = i;
        }
      }
      if (k + 1 < n) t = chain_step(order[k], t, us);
    }
    return worst;
  };
  int failing = -1;
  double g_hi = slack(s, &failing);
  if (g_hi >= 0) return s;
  // bracketed root of the slack (Illinois variant of regula falsi), keeping the feasible end
  double lo = 0.0, hi = s;
  double g_lo = slack(lo, nullptr);
  int side = 0;
  for (int it = 0; it < 60 && hi - lo > 1e-12 * s; ++it) {
    double mid = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
    const double g_mid = slack(mid, nullptr);
    if (g_mid >= 0) {
      lo = mid;
      g_lo = g_mid;
      if (side == -1) g_hi *= 0.5;
      side = -1;
    } else {
      hi = mid;
      g_hi = g_mid;
      if (side == 1) g_lo *= 0.5;
      side = 1;
    }
  }
  limiting_leg = failing;
  return lo < 1e-9 ? 0.0 : lo;  // a speed of nanometres per second is a stop
}

// ---- lift rule, eqs. (7), (17)

bool Planner::lift_condition(Twist u_lim, double s) const noexcept {
  std::array<int, kLegCount> order{};
  const int n = order_support_groups(order);
  const double tol = config_.lift_tolerance;
  double t = shortest_putdown_time();
  for (int k = 0; k < n; ++k) {
    double tm = kInf;
    for (int i = 0; i < kLegCount; ++i) {
      if (config_.gait.group_of_leg[i] == order[k]) tm = std::min(tm, time_to_limit(i, s));
    }
    if (tm <= t * (1 + tol) + 1e-12) return true;
    if (k + 1 < n) t = chain_step(order[k], t, u_lim);
  }
  return false;
}

}  // namespace pedgait
