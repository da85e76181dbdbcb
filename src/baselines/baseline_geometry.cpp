#include "pedgait/baselines/baseline_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pedgait/kinematics.hpp"

namespace pedgait::baselines {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// length of the trajectory ahead of a support foot: 0 outside the sector, inf without a limit
double remaining_stroke(const Trajectory& tr) noexcept {
  if (!tr.inside) return 0.0;
  if (!tr.bounded) return kInf;
  return std::max(0.0, tr.remaining());
}
}  // namespace

EdgeStop edge_stop(const LegArray<Sector>& sectors, const LegArray<BaselineLeg>& legs,
                   int leg_count, Twist u, double dt) noexcept {
  EdgeStop stop;
  const FootMotion m = foot_motion(u);
  if (!m.moving) return stop;
  for (int i = 0; i < leg_count; ++i) {
    if (legs[i].phase != Phase::kSupport) continue;
    // uniform scaling keeps the path, and the rigid motion moves the foot s * rate * dt along it
    const double move = foot_speed(m, u, legs[i].p) * dt;
    if (move <= 0) continue;
    const double rem = remaining_stroke(instantaneous_trajectory(sectors[i], m, legs[i].p));
    if (rem < move * stop.scale) {
      stop.scale = rem / move;
      stop.leg = i;
    }
  }
  return stop;
}

GaitSpec alternating_pairs(const Robot& robot, const GaitSpec& gait) {
  std::optional<GaitSpec> g = gait;
  if (gait.leg_count == 0) g = builtin_gait(robot.leg_count() == 6 ? "tripod" : "trot", robot);
  if (!g) {
    throw ConfigError("gait", "a baseline trot needs two groups of legs that alternate; robot " +
                                  robot.name + " has no built-in trot or tripod");
  }
  validate(*g, robot);
  if (g->group_count != 2) {
    throw ConfigError("gait", "a baseline trot alternates two groups; gait " + g->name +
                                  " has " + std::to_string(g->group_count));
  }
  return *g;
}

Vec2 nearest_point_in_sector(const Sector& s, Vec2 p) noexcept {
  if (s.contains(p)) return p;
  const Vec2 b = s.base();
  const Vec2 q = p - b;
  const double r = norm(q);
  Vec2 best = p;
  double best_d = kInf;
  const auto consider = [&](Vec2 x) {
    const double d = norm(x - p);
    if (d < best_d) {
      best_d = d;
      best = x;
    }
  };
  // inside the angular range: the radial projection onto the nearer arc
  if (r > 0) {
    const Vec2 dir = q * (1.0 / r);
    const double mid = (s.inner_radius() + s.outer_radius()) / 2;
    if (s.contains(b + dir * mid)) {
      consider(b + dir * std::clamp(r, s.inner_radius(), s.outer_radius()));
    }
  }
  // the two radial edges: the projection clamped to the edge segment
  for (const Vec2 e : {s.edge_min_dir(), s.edge_max_dir()}) {
    consider(b + e * std::clamp(dot(q, e), s.inner_radius(), s.outer_radius()));
  }
  return best;
}

double stance_fit_scale(const Robot& robot, Twist direction, double stance_time, double swing_time,
                        double max_scale) {
  const FootMotion m = foot_motion(direction);
  if (!m.moving || stance_time <= 0) return max_scale;
  double k = max_scale;
  // the stance ends lie half a stance before and after c along the trajectory through c
  for (const LegSpec& leg : robot.legs) {
    const Sector sec(leg);
    const Vec2 c = sec.reference_point();
    const Trajectory tr = instantaneous_trajectory(sec, m, c);
    const double rate = foot_speed(m, direction, c) * stance_time / 2;
    if (!tr.bounded || rate <= 0) continue;
    k = std::min(k, std::min(tr.l, tr.remaining()) / rate);
  }
  if (swing_time <= 0) return k;
  // the swing from the stance's end back to its start (monotone in k): bisection
  const auto swing_fits = [&](double kk) {
    const Twist u{direction.v * kk, direction.w * kk};
    for (const LegSpec& leg : robot.legs) {
      const Vec2 c = Sector(leg).reference_point();
      const Vec2 start = stance_landing_point(c, u, stance_time);
      const Vec2 end = world_fixed_point_after(c, u, stance_time / 2);
      if (norm(start - end) > robot.ret.swing_speed * swing_time) return false;
    }
    return true;
  };
  if (swing_fits(k)) return k;
  double lo = 0, hi = k;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (swing_fits(mid) ? lo : hi) = mid;
  }
  return lo;
}

bool reject_non_finite(const PlannerInput& in, const Robot& robot,
                       const LegArray<Sector>& sectors,
                       const LegArray<BaselineLeg>& legs, Twist direction,
                       PlannerOutput& out) noexcept {
  for (auto& leg : out.legs) leg.events = 0;
  out.limiting_leg = -1;
  if (std::isfinite(in.command.v) && std::isfinite(in.command.w)) return false;
  out.result = Result::kNonFiniteCommand;
  out.limited = {};
  out.scale = 0;
  out.limit_reason = LimitReason::kNone;
  write_leg_outputs(robot, sectors, legs, direction, {}, out);
  return true;
}

void write_leg_outputs(const Robot& robot, const LegArray<Sector>& sectors,
                       const LegArray<BaselineLeg>& legs, Twist direction,
                       Twist intended, PlannerOutput& out) noexcept {
  const FootMotion m = foot_motion(direction);
  const FootMotion mi = foot_motion(intended);
  out.leg_count = robot.leg_count();
  for (int i = 0; i < robot.leg_count(); ++i) {
    const BaselineLeg& leg = legs[i];
    LegOutput& o = out.legs[i];
    o.phase = leg.phase;
    o.foot = {leg.p.x, leg.p.y, leg.z};
    o.swing_speed_factor = 1.0;
    o.target_landing_point = leg.target;
    if (leg.phase == Phase::kSupport) {
      // l, l_max along the trajectory of the motion's direction, for reporting
      const Trajectory tr = instantaneous_trajectory(sectors[i], m, leg.p);
      const double rem = remaining_stroke(tr);
      const double rate = foot_speed(mi, intended, leg.p);
      o.l = tr.l;
      o.l_max = tr.l_max;
      o.normalized_position = !tr.inside ? 1.0 : tr.bounded && tr.l_max > 0 ? tr.l / tr.l_max : 0.0;
      o.time_to_limit =
          rem <= 1e-12 && rate > 0 ? 0.0 : (rate > 0 && rem < kInf ? rem / rate : kInf);
    } else {
      o.l = o.l_max = 0;
      o.normalized_position = 0;
      o.time_to_limit = kInf;
    }
    const IkResult ik = leg_inverse_kinematics(robot, i, o.foot);
    o.joints = ik.q;
    o.joints_reachable = ik.reachable;
  }
}

double cap_twist(Twist& u, double max_v, double max_w) noexcept {
  double s = 1.0;
  if (std::abs(u.v) > max_v) s = max_v / std::abs(u.v);
  if (std::abs(u.w) > max_w) s = std::min(s, max_w / std::abs(u.w));
  u = {u.v * s, u.w * s};
  return s;
}

}  // namespace pedgait::baselines
