// The table's own metrics of a run: response delay and stride use; the rest comes from
// compute_metrics.
#include <algorithm>
#include <cmath>
#include <limits>

#include "pedgait/baselines/bench.hpp"
#include "pedgait/sim/metrics.hpp"

namespace pedgait::baselines {

namespace {
constexpr double kAnswer = 1e-6;  // weighted twist change, or angle [rad], that counts [1]
constexpr double kSlope = 1e-9;   // change of the per-cycle command step that starts a change
constexpr double kRightAngle = 1.5707963267948966;

// angle between two weighted twists [rad]; a zero twist has no direction: a right angle
double angle_between(Vec2 a, Vec2 b) {
  if (norm(a) <= kAnswer || norm(b) <= kAnswer) return kRightAngle;
  return std::atan2(std::abs(cross(a, b)), dot(a, b));
}

// the twist after moves toward the command from the twist before: its direction is closer to
// the command's, or its component along the command is closer to the command's magnitude
bool moves_toward(Vec2 before, Vec2 after, Vec2 cmd) {
  if (angle_between(after, cmd) < angle_between(before, cmd) - kAnswer) return true;
  const double c = norm(cmd);
  if (c <= 0) return norm(after) < norm(before) - kAnswer;
  const Vec2 dir = cmd * (1.0 / c);
  return std::abs(dot(after, dir) - c) < std::abs(dot(before, dir) - c) - kAnswer;
}

double cycle_of(const RunLog& log) {
  if (log.rows.size() >= 2) return log.rows[1].t - log.rows[0].t;
  return log.rows.empty() ? log.robot.cycle_time : log.rows[0].t;
}
}  // namespace

ResponseStats response_delays(const RunLog& log) {
  ResponseStats st;
  const std::size_t n = log.rows.size();
  if (n < 2) return st;
  const double dt = cycle_of(log);
  const double sv = log.robot.max_speed > 0 ? log.robot.max_speed : 1.0;
  const double sw = log.robot.max_yaw_rate > 0 ? log.robot.max_yaw_rate : 1.0;
  // twists in the weighted plane (v / max_speed, w / max_yaw_rate)
  const auto weigh = [&](Twist a) { return Vec2{a.v / sv, a.w / sw}; };
  const auto step = [&](std::size_t k) {
    return weigh(log.rows[k].command) - weigh(log.rows[k - 1].command);
  };
  // where a change starts: the command moves, and did not move the same way a cycle before
  std::vector<std::size_t> starts;
  for (std::size_t k = 1; k < n; ++k) {
    const Vec2 d = step(k);
    if (norm(d) <= 0) continue;
    if (k >= 2 && norm(d - step(k - 1)) <= kSlope) continue;
    starts.push_back(k);
  }
  for (std::size_t e = 0; e < starts.size(); ++e) {
    const std::size_t k = starts[e];
    const std::size_t end = e + 1 < starts.size() ? starts[e + 1] : n;
    const Vec2 before = weigh(log.rows[k - 1].out.limited);
    const Vec2 old_cmd = weigh(log.rows[k - 1].command);
    const Vec2 cmd = weigh(log.rows[k].command);
    if (norm(cmd - before) <= kAnswer) continue;
    // more of a command the twist already falls short of, in the same direction: no gait can
    // answer that, so it asks for nothing
    if (angle_between(before, cmd) <= kAnswer && norm(before) < norm(old_cmd) - kAnswer) continue;
    ++st.changes;
    // the first cycle whose twist is closer to the command than the twist before the change
    for (std::size_t j = k; j < end; ++j) {
      if (!moves_toward(before, weigh(log.rows[j].out.limited), weigh(log.rows[j].command))) {
        continue;
      }
      const double delay = static_cast<double>(j - k + 1) * dt;
      ++st.answered;
      st.delay_sum += delay;
      st.max_delay = std::max(st.max_delay, delay);
      break;
    }
  }
  return st;
}

StrideUse stride_use(const RunLog& log) {
  StrideUse su;
  for (int i = 0; i < log.robot.leg_count(); ++i) {
    bool in_stance = false;
    double stride = 0, lmax_sum = 0;
    int lmax_rows = 0;
    for (std::size_t k = 1; k < log.rows.size(); ++k) {
      const LegOutput& prev = log.rows[k - 1].out.legs[i];
      const LegOutput& leg = log.rows[k].out.legs[i];
      const bool support = leg.phase == Phase::kSupport;
      if (prev.phase == Phase::kSupport && leg.phase == Phase::kLifting && in_stance) {
        // a stance ends: its stride over its mean full stroke
        if (lmax_rows > 0) {
          su.stride_sum += stride;
          su.stroke_sum += lmax_sum / lmax_rows;
          ++su.stances;
        }
        in_stance = false;
      }
      if (!support) continue;
      if (prev.phase != Phase::kSupport) {
        // a touchdown: the stance begins where the foot was put down
        in_stance = true;
        stride = lmax_sum = 0;
        lmax_rows = 0;
      }
      if (!in_stance) continue;
      stride += norm(Vec2{leg.foot.x - prev.foot.x, leg.foot.y - prev.foot.y});
      if (std::isfinite(leg.time_to_limit) && leg.l_max > 0) {
        lmax_sum += leg.l_max;
        ++lmax_rows;
      }
    }
  }
  return su;
}

RunSummary summarize_run(const RunLog& log) {
  RunSummary s;
  const RunMetrics m = compute_metrics(log);
  const double dt = cycle_of(log);
  s.duration = m.duration;
  for (const CycleRecord& r : log.rows) {
    s.cmd_speed += std::abs(r.command.v) * dt;
    s.cmd_yaw += std::abs(r.command.w) * dt;
    s.yaw += std::abs(r.out.limited.w) * dt;
  }
  s.speed = m.distance;
  s.response = response_delays(log);
  s.stall_time = m.stall_time;
  s.stops = m.stop_count();
  s.stop_time = m.stop_time;
  s.spikes = m.spike_count();
  s.limit_hits = m.limit_hits;
  s.workspace_violations = m.workspace_violations;
  s.incomplete_returns = m.incomplete_returns;
  s.longest_return = m.longest_return;
  s.air_time = m.air_time;
  s.min_stability_margin = m.min_stability_margin;
  for (int l : m.lifts) s.lifts += l;
  s.distance = m.distance;
  s.stride = stride_use(log);
  s.problems = static_cast<int>(log.problems.size());
  for (const auto& [name, value] : log.simulator_checks) {
    if (name == "max_tilt") s.max_tilt = value;
    if (name == "max_slip") s.max_slip = value;
  }
  return s;
}

BenchRow pool_runs(const std::string& gait, const std::vector<RunSummary>& runs) {
  BenchRow row;
  row.gait = gait;
  row.runs = static_cast<int>(runs.size());
  double cmd_v = 0, v = 0, cmd_w = 0, w = 0, stride = 0, stroke = 0, delay = 0, distance = 0;
  int lifts = 0, answered = 0;
  row.min_stability_margin = runs.empty() ? 0.0 : std::numeric_limits<double>::infinity();
  for (const RunSummary& s : runs) {
    row.duration += s.duration;
    cmd_v += s.cmd_speed;
    v += s.speed;
    cmd_w += s.cmd_yaw;
    w += s.yaw;
    row.changes += s.response.changes;
    answered += s.response.answered;
    delay += s.response.delay_sum;
    row.max_delay = std::max(row.max_delay, s.response.max_delay);
    row.stall_time += s.stall_time;
    row.stops += s.stops;
    row.stop_time += s.stop_time;
    row.spikes += s.spikes;
    row.limit_hits += s.limit_hits;
    row.workspace_violations += s.workspace_violations;
    row.incomplete_returns += s.incomplete_returns;
    row.longest_return = std::max(row.longest_return, s.longest_return);
    row.air_fraction += s.air_time;
    row.min_stability_margin = std::min(row.min_stability_margin, s.min_stability_margin);
    lifts += s.lifts;
    distance += s.distance;
    stride += s.stride.stride_sum;
    stroke += s.stride.stroke_sum;
    row.failed_runs += s.problems > 0 ? 1 : 0;
    row.max_tilt = std::max(row.max_tilt, s.max_tilt);
    row.max_slip = std::max(row.max_slip, s.max_slip);
  }
  row.air_fraction = row.duration > 0 ? row.air_fraction / row.duration : 0.0;
  row.speed_fraction = cmd_v > 0 ? v / cmd_v : 0.0;
  row.yaw_fraction = cmd_w > 0 ? w / cmd_w : 0.0;
  row.mean_delay = answered > 0 ? delay / answered : 0.0;
  row.unanswered = row.changes - answered;
  row.lifts_per_metre = distance > 0 ? lifts / distance : 0.0;
  row.stride_use = stroke > 0 ? stride / stroke : 0.0;
  return row;
}

}  // namespace pedgait::baselines
