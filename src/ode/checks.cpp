#include "pedgait/sim_ode/checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <vector>

#include "pedgait/workspace.hpp"

namespace pedgait::ode {

namespace {

int column(const RunLog& log, const std::string& name) {
  const auto it = std::find(log.extra_columns.begin(), log.extra_columns.end(), name);
  return it == log.extra_columns.end() ? -1 : static_cast<int>(it - log.extra_columns.begin());
}

double at(const CycleRecord& r, int c) {
  return c >= 0 && c < static_cast<int>(r.extra.size()) ? r.extra[c] : 0.0;
}

std::string format(const char* f, double a, double b) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

PhysicsChecks check_physics_run(const RunLog& log) {
  PhysicsChecks c;
  const int roll = column(log, "roll"), pitch = column(log, "pitch");
  const int px = column(log, "plan_x"), py = column(log, "plan_y");
  // the per-leg columns, by the legs' names
  const int legs = log.robot.leg_count();
  const auto per_leg = static_cast<std::size_t>(legs);
  std::vector<int> mx(per_leg), my(per_leg), wx(per_leg), wy(per_leg), sl(per_leg), pen(per_leg);
  std::vector<Sector> sectors(per_leg);
  for (int i = 0; i < legs; ++i) {
    const std::string& n = log.robot.legs[i].name;
    mx[i] = column(log, n + "_mx");
    my[i] = column(log, n + "_my");
    wx[i] = column(log, n + "_wx");
    wy[i] = column(log, n + "_wy");
    sl[i] = column(log, n + "_slip");
    pen[i] = column(log, n + "_pen");
    sectors[i] = Sector(log.robot.legs[i]);
  }
  const double dt = log.robot.cycle_time;
  const auto window = static_cast<std::size_t>(std::lround(kStuckWindow / dt));
  std::vector<bool> stance(per_leg);
  std::vector<Vec2> anchor(per_leg);
  std::vector<double> drift(per_leg), slip(per_leg);
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    const CycleRecord& r = log.rows[k];
    for (double e : r.extra) c.finite = c.finite && std::isfinite(e);
    c.finite = c.finite && std::isfinite(r.pose.x) && std::isfinite(r.pose.y);
    c.max_tilt = std::max({c.max_tilt, std::abs(at(r, roll)), std::abs(at(r, pitch))});
    const Vec2 plan{at(r, px), at(r, py)}, body{r.pose.x, r.pose.y};
    if (k > 0) c.path_length += norm(plan - Vec2{at(log.rows[k - 1], px), at(log.rows[k - 1], py)});
    c.max_path_error = std::max(c.max_path_error, norm(body - plan));
    // stuck: over the last window the plan moved, the body hardly
    if (c.stuck_at < 0 && k >= window) {
      const CycleRecord& a = log.rows[k - window];
      const double planned = norm(plan - Vec2{at(a, px), at(a, py)});
      const double moved = norm(body - Vec2{a.pose.x, a.pose.y});
      if (planned >= kStuckPlanned && moved < kStuckFraction * planned) {
        c.stuck_at = a.t;
        c.stuck_moved = moved;
        c.stuck_planned = planned;
      }
    }
    for (int i = 0; i < legs; ++i) {
      const LegOutput& leg = r.out.legs[i];
      if (leg.events & kEventLift) ++c.lifts;
      if (leg.events & kEventTouchdown) ++c.touchdowns;
      if (leg.events & kEventTouchdownNoContact) ++c.touchdowns_without_contact;
      c.max_penetration = std::max(c.max_penetration, at(r, pen[i]));
      const bool support = leg.phase == Phase::kSupport;
      if (support) {
        const Vec2 w{at(r, wx[i]), at(r, wy[i])};
        if (!stance[i]) anchor[i] = w;
        drift[i] = std::max(stance[i] ? drift[i] : 0.0, norm(w - anchor[i]));
        slip[i] = std::max(stance[i] ? slip[i] : 0.0, at(r, sl[i]));
        c.max_outside =
            std::max(c.max_outside, sectors[i].distance_outside({at(r, mx[i]), at(r, my[i])}));
      } else if (stance[i]) {
        c.slips.push_back(slip[i]);
        c.drifts.push_back(drift[i]);
      }
      stance[i] = support;
    }
  }
  for (int i = 0; i < legs; ++i) {
    if (stance[i]) {
      c.slips.push_back(slip[i]);
      c.drifts.push_back(drift[i]);
    }
    if (!log.rows.empty() && log.rows.back().out.legs[i].phase != Phase::kSupport) {
      ++c.in_the_air_at_end;
    }
  }
  for (double s : c.slips) c.max_slip = std::max(c.max_slip, s);
  for (double d : c.drifts) c.max_drift = std::max(c.max_drift, d);
  if (!log.rows.empty()) {
    const CycleRecord& last = log.rows.back();
    c.end_error = norm(Vec2{last.pose.x, last.pose.y} - Vec2{at(last, px), at(last, py)});
  }
  return c;
}

std::vector<std::string> physics_problems(const PhysicsChecks& c, const PhysicsLimits& limits) {
  std::vector<std::string> p;
  constexpr double kDeg = 57.29577951308232;
  if (!c.finite) p.push_back("the simulation produced non-finite values");
  if (c.max_tilt > limits.max_tilt) {
    p.push_back(format("the body tilted %.1f deg (limit %.1f deg)", c.max_tilt * kDeg,
                       limits.max_tilt * kDeg));
  }
  const double allowed = std::max(0.05, limits.max_end_error_fraction * c.path_length);
  if (c.end_error > allowed) {
    p.push_back(format("the body ended %.2f m from its planned position (limit %.2f m)",
                       c.end_error, allowed));
  }
  if (c.stuck_at >= 0) {
    p.push_back(
        format("the body got stuck: from %.2f s to %.2f s", c.stuck_at, c.stuck_at + kStuckWindow) +
        format(" it moved %.2f m of a planned %.2f m", c.stuck_moved, c.stuck_planned));
  }
  if (c.max_slip > limits.max_slip) {
    long n = 0;
    for (double s : c.slips) n += s > limits.max_slip;
    p.push_back(format("a support foot slid %.3f m on the ground (limit %.3f m per stance)",
                       c.max_slip, limits.max_slip) +
                " in " + std::to_string(n) + " of " + std::to_string(c.slips.size()) + " stances");
  }
  if (c.max_penetration > limits.max_penetration) {
    p.push_back(format("a foot went %.3f m into the ground (limit %.3f m)", c.max_penetration,
                       limits.max_penetration));
  }
  if (c.max_outside > limits.max_outside) {
    p.push_back(format("a measured support foot was %.3f m outside its sector (limit %.3f m)",
                       c.max_outside, limits.max_outside));
  }
  return p;
}

}  // namespace pedgait::ode
