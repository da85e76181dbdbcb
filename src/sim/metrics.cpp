#include "pedgait/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "pedgait/support.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait {

namespace {

constexpr double kIncompleteReturn = 1e-3;  // [m] touchdown this far from x_d is incomplete
constexpr double kViolation = 1e-6;         // [m] support foot this far outside is a violation
constexpr double kRounding = 1e-9;          // share, [m/s] or [s] within rounding of a threshold

double cycle_of(const RunLog& log) {
  if (log.rows.size() >= 2) return log.rows[1].t - log.rows[0].t;
  return log.rows.empty() ? log.robot.cycle_time : log.rows[0].t;
}

std::string legs_in_air(const Robot& robot, const CycleRecord& r) {
  std::string s;
  for (int i = 0; i < robot.leg_count(); ++i) {
    if (r.out.legs[i].phase != Phase::kSupport) s += (s.empty() ? "" : ", ") + robot.legs[i].name;
  }
  return s;
}

// why the body stopped at row r: a support leg at its movable limit, and who is in the air
StallInterval explain_stall(const Robot& robot, const CycleRecord& r, const CycleRecord* prev) {
  StallInterval st;
  double best = -1;
  for (int i = 0; i < robot.leg_count(); ++i) {
    const LegOutput& leg = r.out.legs[i];
    if (leg.phase == Phase::kSupport && leg.normalized_position > best) {
      best = leg.normalized_position;
      st.leg = i;
    }
  }
  const std::string air = legs_in_air(robot, r);
  const std::string where = air.empty() ? " (all legs in support)" : " while " + air + " return";
  if (best < 0.9) st.leg = -1;  // no support leg is at its limit
  if (st.leg >= 0) {
    const bool landed = prev && prev->out.legs[st.leg].phase != Phase::kSupport;
    char ratio[16];
    std::snprintf(ratio, sizeof ratio, "%.3f", best);
    st.reason = "support leg " + robot.legs[st.leg].name +
                (landed ? " touched down at" : " is near") +
                " its movable limit for the command (l/l_max = " + ratio + ")" + where;
  } else if (r.out.limit_reason == LimitReason::kAcceleration) {
    st.reason = "speeding up at the planner's acceleration bounds" + where;
  } else {
    st.reason =
        air.empty() ? "limited with all legs in support" : "waiting for " + air + " to return";
  }
  return st;
}

// intervals of rows where the limited twist is under `fraction` of a non-zero command
void track_interval(bool slow, bool& was_slow, double t, double dt, double& total,
                    std::vector<StallInterval>& list, const Robot& robot, const CycleRecord& r,
                    const CycleRecord* prev) {
  if (slow) {
    total += dt;
    if (!was_slow) {
      StallInterval st = explain_stall(robot, r, prev);
      st.start = t - dt;
      list.push_back(st);
    }
    list.back().end = t;
  }
  was_slow = slow;
}

bool below(const CycleRecord& r, double fraction) {
  const bool cmd = r.command.v != 0 || r.command.w != 0;
  return cmd && std::abs(r.out.limited.v) <= fraction * std::abs(r.command.v) &&
         std::abs(r.out.limited.w) <= fraction * std::abs(r.command.w);
}

// stopped: the limited twist under kStopFraction of a significant command, weighed on its
// significant components only (ratio = max over them of |u'_c| / |u_c|); a ratio within rounding
// of kStopFraction is not under it. A command that is not significant (or NaN) is no stop.
bool stopped(const CycleRecord& r) {
  const Twist& u = r.command;
  const bool v = std::abs(u.v) >= kSignificantSpeed, w = std::abs(u.w) >= kSignificantYawRate;
  if (!v && !w) return false;
  double ratio = 0;
  if (v) ratio = std::max(ratio, std::abs(r.out.limited.v) / std::abs(u.v));
  if (w) ratio = std::max(ratio, std::abs(r.out.limited.w) / std::abs(u.w));
  return ratio < kStopFraction - kRounding;
}

// Spikes of the limited speed s = |v'| (forward or backward alike), on the rows' samples:
//  - the peak p is the first row of its level: s[p - 1] < s[p] (a plateau peaks at its start);
//  - the rise starts at the last row r < p with s[p] - s[r] > kSpikeStep, no row in between
//    above s[p] (else p is no peak);
//  - the fall ends at the first row f > p with s[p] - s[f] > kSpikeStep, no row in between
//    above s[p];
//  - t[f] - t[r] <= kSpikeWindow (from the last row before the rise to the first row after the
//    fall), and the command (v and w) is the same in every row from p to f: a fall that answers
//    the operator is no spike;
//  - spikes do not overlap: the next one's rise starts at f or later.
// Speeds within kRounding are one level; a step within kRounding of kSpikeStep is not more.
std::vector<SpeedSpike> find_spikes(const RunLog& log) {
  std::vector<SpeedSpike> list;
  const std::vector<CycleRecord>& rows = log.rows;
  const auto speed = [&](std::size_t k) { return std::abs(rows[k].out.limited.v); };
  const auto drop = [&](std::size_t from, std::size_t to) {
    return speed(from) - speed(to) > kSpikeStep + kRounding;
  };
  std::size_t free_from = 0;  // the first row a new spike may use
  for (std::size_t p = 1; p < rows.size(); ++p) {
    const double peak = speed(p);
    if (!(speed(p - 1) < peak - kRounding)) continue;
    // the rise: back from the peak to a row more than kSpikeStep below it
    std::size_t r = p;
    for (std::size_t j = p; j-- > free_from;) {
      if (rows[p].t - rows[j].t > kSpikeWindow + kRounding || speed(j) > peak + kRounding) break;
      if (drop(p, j)) {
        r = j;
        break;
      }
    }
    if (r == p) continue;
    // the fall: on from the peak to a row more than kSpikeStep below it, within the window
    std::size_t f = p;
    for (std::size_t j = p + 1; j < rows.size(); ++j) {
      if (rows[j].t - rows[r].t > kSpikeWindow + kRounding || speed(j) > peak + kRounding) break;
      if (drop(p, j)) {
        f = j;
        break;
      }
    }
    if (f == p) continue;
    // the command unchanged from the peak to the fall
    bool steady = true;
    for (std::size_t j = p + 1; j <= f && steady; ++j) {
      steady = rows[j].command.v == rows[p].command.v && rows[j].command.w == rows[p].command.w;
    }
    if (!steady) continue;
    // why it fell: as a stall is explained, at the row after the fall
    const StallInterval why = explain_stall(log.robot, rows[f], &rows[f - 1]);
    SpeedSpike sp;
    sp.start = rows[r].t;
    sp.t = rows[p].t;
    sp.end = rows[f].t;
    sp.before = speed(r);
    sp.peak = peak;
    sp.after = speed(f);
    sp.leg = why.leg;
    sp.reason = why.reason;
    list.push_back(sp);
    free_from = f;
    p = f;  // the next peak comes after the fall
  }
  return list;
}

}  // namespace

double integral_speed(const RunLog& log, double t0, double t1, bool yaw) {
  const double dt = cycle_of(log);
  double sum = 0;
  for (const CycleRecord& r : log.rows) {
    // the twist of a row holds over (t - dt, t]
    const double a = std::max(t0, r.t - dt), b = std::min(t1, r.t);
    if (b > a) sum += std::abs(yaw ? r.out.limited.w : r.out.limited.v) * (b - a);
  }
  return sum;
}

RunMetrics compute_metrics(const RunLog& log) {
  RunMetrics m;
  if (log.rows.empty()) return m;
  const double dt = cycle_of(log);
  m.duration = log.rows.back().t;
  const int n = log.robot.leg_count();
  m.duty_factor.assign(n, 0.0);
  m.legs_in_air_time.assign(static_cast<std::size_t>(n) + 1, 0.0);
  m.stride.assign(n, 0.0);
  m.lifts.assign(n, 0);
  LegArray<Sector> sectors;
  for (int i = 0; i < n; ++i) sectors[i] = Sector(log.robot.legs[i]);

  LegArray<double> first_lift{}, last_lift{}, support_between{};
  LegArray<double> support_total{}, stroke{}, stroke_sum{}, support_at_last_lift{};
  LegArray<int> strokes{};
  LegArray<bool> in_stance{};              // a stance that began with a touchdown in the run
  LegArray<Vec2> anchor{};                 // world point of the present stance
  LegArray<double> airborne{};             // [s] the present return so far
  LegArray<std::uint8_t> return_events{};  // events of the present return
  first_lift.fill(-1);
  double cmd_v_int = 0, margin_sum = 0;
  m.min_stability_margin = std::numeric_limits<double>::infinity();
  bool stalled = false, slowed = false, halted = false;
  double halted_time = 0;  // [s] in stop intervals of any length (those of kMinStop are stops)

  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    const CycleRecord& r = log.rows[k];
    const CycleRecord* prev = k > 0 ? &log.rows[k - 1] : nullptr;
    const Twist u = r.out.limited;
    m.distance += std::abs(u.v) * dt;
    m.mean_speed += std::abs(u.v) * dt;
    m.mean_yaw_rate += std::abs(u.w) * dt;
    cmd_v_int += std::abs(r.command.v) * dt;
    bool any_in_air = false;
    int in_air = 0;
    std::string lifted;
    for (int i = 0; i < n; ++i) {
      const LegOutput& leg = r.out.legs[i];
      if (leg.events & kEventForcedPlacing) ++m.forced_placings;
      any_in_air = any_in_air || leg.phase != Phase::kSupport;
      in_air += leg.phase != Phase::kSupport;
      if (leg.events & kEventLift) lifted += (lifted.empty() ? "" : "+") + log.robot.legs[i].name;
    }
    if (any_in_air) m.air_time += dt;
    m.legs_in_air_time[static_cast<std::size_t>(in_air)] += dt;
    if (!lifted.empty()) ++m.lifts_together[lifted];
    if (r.out.lift_reason != LiftReason::kNone) ++m.lift_reasons[lift_reason_name(r.out.lift_reason)];

    for (int i = 0; i < n; ++i) {
      const LegOutput& leg = r.out.legs[i];
      const Phase before = prev ? prev->out.legs[i].phase : Phase::kSupport;
      const bool support = leg.phase == Phase::kSupport;
      // lift-off: a stance ends
      if (before == Phase::kSupport && leg.phase == Phase::kLifting) {
        ++m.lifts[i];
        if (first_lift[i] < 0) first_lift[i] = r.t;
        last_lift[i] = r.t;
        support_at_last_lift[i] = support_between[i];
        if (in_stance[i]) {
          stroke_sum[i] += stroke[i];
          ++strokes[i];
        }
        in_stance[i] = false;
      }
      // the length of the present return, in whole cycles off the ground
      if (!support) {
        airborne[i] += dt;
        return_events[i] |= leg.events;
        if (airborne[i] > m.longest_return) {
          m.longest_return = airborne[i];
          m.longest_return_leg = i;
          m.longest_return_end = r.t;
        }
      } else {
        if (airborne[i] > 0 && airborne[i] >= m.longest_return && m.longest_return_leg == i) {
          m.longest_return_end = r.t;
        }
        airborne[i] = 0;
      }
      // touchdown: compare the landing point with the target of the last cycle in the air
      if (prev && before != Phase::kSupport && support) {
        const LegOutput& in_air = prev->out.legs[i];
        if (norm(Vec2{in_air.foot.x, in_air.foot.y} - in_air.target_landing_point) >
            kIncompleteReturn) {
          ++m.incomplete_returns;
          const std::uint8_t e = return_events[i] | leg.events;
          if (e & kEventSwingTimeout) {
            ++m.incomplete_swing_bound;
          } else if (e & kEventForcedPlacing) {
            ++m.incomplete_forced;
          } else if (e & kEventEarlyPlacing) {
            ++m.incomplete_early;
          } else {
            ++m.incomplete_target_moved;
          }
        }
        return_events[i] = 0;
        in_stance[i] = true;
        // the foot came down where it was placed (vertical placing) and moved since then
        stroke[i] = norm(Vec2{leg.foot.x - in_air.foot.x, leg.foot.y - in_air.foot.y});
        anchor[i] = r.foot_world[i];
      }
      if (support) {
        support_total[i] += dt;
        if (first_lift[i] >= 0) support_between[i] += dt;
        if (!prev) anchor[i] = r.foot_world[i];
        if (prev && before == Phase::kSupport) {
          const Vec3& a = prev->out.legs[i].foot;
          stroke[i] += norm(Vec2{leg.foot.x - a.x, leg.foot.y - a.y});
        }
        m.max_support_slip = std::max(m.max_support_slip, norm(r.foot_world[i] - anchor[i]));
        // workspace violations and limit hits
        const double out_by = sectors[i].distance_outside({leg.foot.x, leg.foot.y});
        if (out_by > kViolation) {
          ++m.workspace_violations;
          m.max_violation = std::max(m.max_violation, out_by);
        }
        if (leg.time_to_limit <= 1e-9 && (u.v != 0 || u.w != 0)) ++m.limit_hits;
      }
    }
    const double margin = stability_margin(log.robot, r.out);
    m.min_stability_margin = std::min(m.min_stability_margin, margin);
    margin_sum += margin;

    // stall: limited twist under 1 % of a non-zero command; slow-down: under 10 %
    track_interval(below(r, 0.01), stalled, r.t, dt, m.stall_time, m.stalls, log.robot, r, prev);
    track_interval(below(r, 0.10), slowed, r.t, dt, m.slow_time, m.slowdowns, log.robot, r, prev);
    // stop: under 10 % of a significant command; kept below when it lasts kMinStop or longer
    track_interval(stopped(r), halted, r.t, dt, halted_time, m.stops, log.robot, r, prev);
  }
  // a stop of n cycles lasts n dt from the start of its first cycle to the end of its last
  std::erase_if(m.stops,
                [](const StallInterval& s) { return s.end - s.start < kMinStop - kRounding; });
  for (const StallInterval& s : m.stops) m.stop_time += s.end - s.start;
  m.spikes = find_spikes(log);

  int lifts = 0;
  for (int i = 0; i < n; ++i) {
    lifts += m.lifts[i];
    const double span = last_lift[i] - first_lift[i];
    // duty factor over whole gait cycles (first to last lift-off), else the run's support share
    m.duty_factor[i] = (m.lifts[i] >= 2 && span > 0) ? support_at_last_lift[i] / span
                                                     : support_total[i] / m.duration;
    m.stride[i] = strokes[i] > 0 ? stroke_sum[i] / strokes[i] : 0.0;
  }
  m.lifts_per_metre = m.distance > 0 ? lifts / m.distance : 0.0;
  m.mean_speed_ratio = cmd_v_int > 0 ? m.mean_speed / cmd_v_int : 0.0;
  m.mean_speed /= m.duration;
  m.mean_yaw_rate /= m.duration;
  m.mean_stability_margin = margin_sum / static_cast<double>(log.rows.size());
  return m;
}

Comparison compare_runs(const RunLog& a, const RunLog& b) {
  Comparison c;
  const auto ratio = [](double x, double y) { return y > 0 ? x / y : 0.0; };
  // eq. (23): straight speed over 0-10 s and 15-33 s
  c.k_s = ratio(integral_speed(a, 0, 10, false) + integral_speed(a, 15, 33, false),
                integral_speed(b, 0, 10, false) + integral_speed(b, 15, 33, false));
  // eq. (24): yaw rate over 10-15, 20-25, 30-33 s, weighted 5/13, 5/13, 3/13
  const double windows[3][3] = {{10, 15, 5.0 / 13}, {20, 25, 5.0 / 13}, {30, 33, 3.0 / 13}};
  for (const auto& w : windows) {
    c.k_r += w[2] * ratio(integral_speed(a, w[0], w[1], true), integral_speed(b, w[0], w[1], true));
  }
  const double ta = a.rows.empty() ? 0 : a.rows.back().t, tb = b.rows.empty() ? 0 : b.rows.back().t;
  c.mean_speed_ratio = ratio(integral_speed(a, 0, ta, false), integral_speed(b, 0, tb, false));
  c.mean_yaw_ratio = ratio(integral_speed(a, 0, ta, true), integral_speed(b, 0, tb, true));
  return c;
}

}  // namespace pedgait
