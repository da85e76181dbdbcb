#include "pedgait/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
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
  if (r.out.limit_reason == LimitReason::kStability) {
    st.leg = -1;
    st.reason = "the support's stability margin at its minimum: waiting for " + air + " to land";
  } else if (st.leg >= 0) {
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
// (find_spikes in one pass) A candidate peak p is judged once a row more than kSpikeWindow after
// it has come, or at the end: its fall then ends within the rows at hand, since the rise starts
// before p. The rows kept are those a judgement can still read: from the first a new spike may
// use (free_from_), and back from the next candidate by at most the window.
class SpikeFinder {
 public:
  explicit SpikeFinder(const Robot& robot) : robot_(robot) {}

  void add(const CycleRecord& record) {
    rows_.push_back(record);
    ++count_;
    const double newest = record.t;
    while (next_ < count_ && newest - row(next_).t > kSpikeWindow + kRounding) judge(next_);
    trim();
  }
  std::vector<SpeedSpike> finish() {
    while (next_ < count_) judge(next_);
    return std::move(list_);
  }

 private:
  const CycleRecord& row(std::size_t i) const { return rows_[i - first_]; }
  double speed(std::size_t i) const { return std::abs(row(i).out.limited.v); }
  bool drop(std::size_t from, std::size_t to) const {
    return speed(from) - speed(to) > kSpikeStep + kRounding;
  }

  // judges candidate p (= next_) and moves next_ on
  void judge(std::size_t p) {
    next_ = p + 1;
    if (p == 0) return;
    const double peak = speed(p);
    if (!(speed(p - 1) < peak - kRounding)) return;
    // the rise: back from the peak to a row more than kSpikeStep below it
    std::size_t r = p;
    for (std::size_t j = p; j-- > free_from_;) {
      if (row(p).t - row(j).t > kSpikeWindow + kRounding || speed(j) > peak + kRounding) break;
      if (drop(p, j)) {
        r = j;
        break;
      }
    }
    if (r == p) return;
    // the fall: on from the peak to a row more than kSpikeStep below it, within the window
    std::size_t f = p;
    for (std::size_t j = p + 1; j < count_; ++j) {
      if (row(j).t - row(r).t > kSpikeWindow + kRounding || speed(j) > peak + kRounding) break;
      if (drop(p, j)) {
        f = j;
        break;
      }
    }
    if (f == p) return;
    // the command unchanged from the peak to the fall
    const Twist& at_peak = row(p).command;
    for (std::size_t j = p + 1; j <= f; ++j) {
      if (row(j).command.v != at_peak.v || row(j).command.w != at_peak.w) return;
    }
    // why it fell: as a stall is explained, at the row after the fall
    const StallInterval why = explain_stall(robot_, row(f), &row(f - 1));
    SpeedSpike sp;
    sp.start = row(r).t;
    sp.t = row(p).t;
    sp.end = row(f).t;
    sp.before = speed(r);
    sp.peak = peak;
    sp.after = speed(f);
    sp.leg = why.leg;
    sp.reason = why.reason;
    list_.push_back(sp);
    free_from_ = f;
    next_ = f + 1;  // the next peak comes after the fall
  }

  // drops the rows no judgement can read any more (a row i is read only from i >= free_from_,
  // as the row before a candidate, or in a rise that reaches back to it within the window)
  void trim() {
    const double reference = next_ < count_ ? row(next_).t : row(count_ - 1).t;
    while (!rows_.empty()) {
      const std::size_t i = first_;
      const bool read = i >= free_from_ && (i + 1 >= next_ || reference - row(i + 1).t <=
                                                                   kSpikeWindow + kRounding);
      if (read) break;
      rows_.pop_front();
      ++first_;
    }
  }

  const Robot& robot_;
  std::deque<CycleRecord> rows_;
  std::size_t first_ = 0;      // index in the run of rows_.front()
  std::size_t count_ = 0;      // rows added
  std::size_t next_ = 0;       // the next candidate peak
  std::size_t free_from_ = 0;  // the first row a new spike may use
  std::vector<SpeedSpike> list_;
};

}  // namespace

double integral_speed(const RunLog& log, double t0, double t1, bool yaw, double unit) {
  const double dt = cycle_of(log);
  double sum = 0;
  for (const CycleRecord& r : log.rows) {
    // the twist of a row holds over (t - dt, t]
    const double a = std::max(t0, r.t - dt), b = std::min(t1, r.t);
    if (b > a) sum += std::abs(yaw ? r.out.limited.w : r.out.limited.v) / unit * (b - a);
  }
  return sum;
}

struct MetricsBuilder::State {
  explicit State(const Robot& r) : robot(r), spikes(robot) {
    n = robot.leg_count();
    for (int i = 0; i < n; ++i) sectors[i] = Sector(robot.legs[i]);
    first_lift.fill(-1);
    m.min_stability_margin = std::numeric_limits<double>::infinity();
  }

  // one row, its predecessor (none for the first) and the cycle time
  void process(const CycleRecord& r, const CycleRecord* prev) {
    if (rows == 0) {
      m.duty_factor.assign(n, 0.0);
      m.legs_in_air_time.assign(static_cast<std::size_t>(n) + 1, 0.0);
      m.stride.assign(n, 0.0);
      m.lifts.assign(n, 0);
    }
    ++rows;
    last_t = r.t;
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
      if (leg.events & kEventLift) lifted += (lifted.empty() ? "" : "+") + robot.legs[i].name;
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
      // a foot that went back up from placing (the free gait, kEventLiftAgain; a log shows it as
      // placing followed by lifting, or by swinging when it got up within the cycle)
      if (before == Phase::kPlacing &&
          (leg.phase == Phase::kLifting || leg.phase == Phase::kSwinging)) {
        ++m.lifts_again;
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
        const LegOutput& up = prev->out.legs[i];
        if (norm(Vec2{up.foot.x, up.foot.y} - up.target_landing_point) > kIncompleteReturn) {
          ++m.incomplete_returns;
          const std::uint16_t e = return_events[i] | leg.events;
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
        stroke[i] = norm(Vec2{leg.foot.x - up.foot.x, leg.foot.y - up.foot.y});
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
    const double margin = stability_margin(robot, r.out);
    m.min_stability_margin = std::min(m.min_stability_margin, margin);
    margin_sum += margin;

    // stall: limited twist under 1 % of a non-zero command; slow-down: under 10 %
    track_interval(below(r, 0.01), stalled, r.t, dt, m.stall_time, m.stalls, robot, r, prev);
    track_interval(below(r, 0.10), slowed, r.t, dt, m.slow_time, m.slowdowns, robot, r, prev);
    // stop: under 10 % of a significant command; kept below when it lasts kMinStop or longer
    track_interval(stopped(r), halted, r.t, dt, halted_time, m.stops, robot, r, prev);
  }

  RunMetrics finish() {
    if (rows == 0) return RunMetrics{};
    m.duration = last_t;
    // a stop of n cycles lasts n dt from the start of its first cycle to the end of its last
    std::erase_if(m.stops,
                  [](const StallInterval& s) { return s.end - s.start < kMinStop - kRounding; });
    for (const StallInterval& s : m.stops) m.stop_time += s.end - s.start;
    m.spikes = spikes.finish();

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
    m.mean_stability_margin = margin_sum / static_cast<double>(rows);
    return std::move(m);
  }

  const Robot& robot;
  SpikeFinder spikes;
  int n = 0;
  double dt = 0;  // the cycle time: the first rows' spacing (cycle_of)
  std::size_t rows = 0;
  double last_t = 0;
  RunMetrics m;
  LegArray<Sector> sectors;
  LegArray<double> first_lift{}, last_lift{}, support_between{};
  LegArray<double> support_total{}, stroke{}, stroke_sum{}, support_at_last_lift{};
  LegArray<int> strokes{};
  LegArray<bool> in_stance{};              // a stance that began with a touchdown in the run
  LegArray<Vec2> anchor{};                 // world point of the present stance
  LegArray<double> airborne{};             // [s] the present return so far
  LegArray<std::uint16_t> return_events{};  // events of the present return
  double cmd_v_int = 0, margin_sum = 0;
  bool stalled = false, slowed = false, halted = false;
  double halted_time = 0;  // [s] in stop intervals of any length (those of kMinStop are stops)
  // the first row waits for the second, whose time gives the cycle time; then the last row
  CycleRecord first, prev;
  std::size_t added = 0;
};

MetricsBuilder::MetricsBuilder(const Robot& robot) : state_(std::make_unique<State>(robot)) {}
MetricsBuilder::~MetricsBuilder() = default;

void MetricsBuilder::add(const CycleRecord& record) {
  State& s = *state_;
  s.spikes.add(record);
  ++s.added;
  if (s.added == 1) {
    s.first = record;
    return;
  }
  if (s.added == 2) {
    s.dt = record.t - s.first.t;
    s.process(s.first, nullptr);
    s.process(record, &s.first);
  } else {
    s.process(record, &s.prev);
  }
  s.prev = record;
}

RunMetrics MetricsBuilder::finish() {
  State& s = *state_;
  if (s.added == 1) {
    // a run of one cycle: its time is the cycle time
    s.dt = s.first.t;
    s.process(s.first, nullptr);
  }
  return s.finish();
}

RunMetrics compute_metrics(const RunLog& log) {
  MetricsBuilder builder(log.robot);
  for (const CycleRecord& r : log.rows) builder.add(r);
  return builder.finish();
}

Comparison compare_runs(const RunLog& a, const RunLog& b) {
  Comparison c;
  // a ratio against a run that neither moves nor turns in the window is undefined (NaN), not 0
  const auto ratio = [](double x, double y) {
    return y > 0 ? x / y : std::numeric_limits<double>::quiet_NaN();
  };
  // the speeds in units of the largest of both runs' where that is above 1: huge finite speeds
  // (1e308, read from a log as they are) then give their ratio, where their sums overflowed
  double top_v = 1, top_w = 1;
  for (const RunLog* log : {&a, &b}) {
    for (const CycleRecord& r : log->rows) {
      top_v = std::max(top_v, std::abs(r.out.limited.v));
      top_w = std::max(top_w, std::abs(r.out.limited.w));
    }
  }
  const auto integral = [&](const RunLog& log, double t0, double t1, bool yaw) {
    return integral_speed(log, t0, t1, yaw, yaw ? top_w : top_v);
  };
  // eq. (23): straight speed over 0-10 s and 15-33 s
  c.k_s = ratio(integral(a, 0, 10, false) + integral(a, 15, 33, false),
                integral(b, 0, 10, false) + integral(b, 15, 33, false));
  // eq. (24): yaw rate over 10-15, 20-25, 30-33 s, weighted 5/13, 5/13, 3/13
  const double windows[3][3] = {{10, 15, 5.0 / 13}, {20, 25, 5.0 / 13}, {30, 33, 3.0 / 13}};
  for (const auto& w : windows) {
    c.k_r += w[2] * ratio(integral(a, w[0], w[1], true), integral(b, w[0], w[1], true));
  }
  // the means over each run's own length (the runs may differ in length): integral over time
  const double ta = a.rows.empty() ? 0 : a.rows.back().t, tb = b.rows.empty() ? 0 : b.rows.back().t;
  const auto mean = [&](const RunLog& log, double t, bool yaw) {
    return t > 0 ? integral(log, 0, t, yaw) / t : 0.0;
  };
  c.mean_speed_ratio = ratio(mean(a, ta, false), mean(b, tb, false));
  c.mean_yaw_ratio = ratio(mean(a, ta, true), mean(b, tb, true));
  return c;
}

}  // namespace pedgait
