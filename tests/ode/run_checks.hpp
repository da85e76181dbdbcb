// The checks of issue 3 on a physics run's log, shared by the short and the long ODE tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "pedgait/sim/run_log.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait::ode::testing {

struct RunChecks {
  double max_tilt = 0;     // largest |roll| or |pitch| [rad]
  double end_error = 0;    // measured end position from the planned one [m]
  double path_length = 0;  // length of the planned path [m]
  // per stance: the largest distance the foot has slid on the ground since the stance began (the
  // log's *_slip, integrated from the contact's sliding velocity) [m]
  std::vector<double> slips;
  double max_slip = 0;  // [m]
  // per stance: the largest distance of the foot sphere's centre from where it was when the
  // stance began; includes the sphere's rolling (radius x the shank's turn), which is not slip [m]
  std::vector<double> drifts;
  double max_drift = 0;  // [m]
  int lifts = 0;
  int touchdowns = 0;
  int touchdowns_without_contact = 0;
  int in_the_air_at_end = 0;  // returns not finished when the run ended
  double max_outside = 0;     // measured support foot outside its sector [m]
  bool finite = true;
};

inline int column(const RunLog& log, const std::string& name) {
  const auto it = std::find(log.extra_columns.begin(), log.extra_columns.end(), name);
  return it == log.extra_columns.end() ? -1 : static_cast<int>(it - log.extra_columns.begin());
}

inline RunChecks check_run(const RunLog& log) {
  RunChecks c;
  const int roll = column(log, "roll"), pitch = column(log, "pitch");
  const int px = column(log, "plan_x"), py = column(log, "plan_y");
  std::array<int, kLegCount> mx{}, my{}, wx{}, wy{}, sl{};
  std::array<Sector, kLegCount> sectors;
  for (int i = 0; i < kLegCount; ++i) {
    const std::string n = kLegNames[i];
    mx[i] = column(log, n + "_mx");
    my[i] = column(log, n + "_my");
    wx[i] = column(log, n + "_wx");
    wy[i] = column(log, n + "_wy");
    sl[i] = column(log, n + "_slip");
    sectors[i] = Sector(log.robot.legs[i]);
  }
  std::array<bool, kLegCount> stance{};
  std::array<Vec2, kLegCount> anchor{};
  std::array<double, kLegCount> drift{}, slip{};
  double prev_x = 0, prev_y = 0;
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    const CycleRecord& r = log.rows[k];
    for (double e : r.extra) c.finite = c.finite && std::isfinite(e);
    c.finite = c.finite && std::isfinite(r.pose.x) && std::isfinite(r.pose.y);
    c.max_tilt = std::max({c.max_tilt, std::abs(r.extra[roll]), std::abs(r.extra[pitch])});
    if (k > 0) c.path_length += std::hypot(r.extra[px] - prev_x, r.extra[py] - prev_y);
    prev_x = r.extra[px];
    prev_y = r.extra[py];
    for (int i = 0; i < kLegCount; ++i) {
      const LegOutput& leg = r.out.legs[i];
      if (leg.events & kEventLift) ++c.lifts;
      if (leg.events & kEventTouchdown) ++c.touchdowns;
      if (leg.events & kEventTouchdownNoContact) ++c.touchdowns_without_contact;
      const bool support = leg.phase == Phase::kSupport;
      if (support) {
        const Vec2 w{r.extra[wx[i]], r.extra[wy[i]]};
        if (!stance[i]) anchor[i] = w;
        drift[i] = std::max(stance[i] ? drift[i] : 0.0, norm(w - anchor[i]));
        slip[i] = std::max(stance[i] ? slip[i] : 0.0, r.extra[sl[i]]);
        c.max_outside =
            std::max(c.max_outside, sectors[i].distance_outside({r.extra[mx[i]], r.extra[my[i]]}));
      } else if (stance[i]) {
        c.slips.push_back(slip[i]);
        c.drifts.push_back(drift[i]);
      }
      stance[i] = support;
    }
  }
  for (int i = 0; i < kLegCount; ++i) {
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
    c.end_error = std::hypot(last.pose.x - last.extra[px], last.pose.y - last.extra[py]);
  }
  return c;
}

}  // namespace pedgait::ode::testing
