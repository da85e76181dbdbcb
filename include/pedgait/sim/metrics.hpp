// Metrics of a run (summary.json) and of a pair of runs (K_s, K_r, eqs. (23), (24)).
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pedgait/sim/run_log.hpp"
#include "pedgait/support.hpp"

namespace pedgait {

struct StallInterval {
  double start = 0, end = 0;  // [s]
  int leg = -1;               // the support leg at its movable limit, or -1
  std::string reason;         // why the body stopped
};

// A rise of the limited speed |v'| by more than kSpikeStep and a fall back by more than
// kSpikeStep within kSpikeWindow, with the command unchanged from the peak to the fall (see
// find_spikes in src/sim/metrics.cpp for the exact rule). Times are those of the log's rows (each
// the end of its cycle).
struct SpeedSpike {
  double start = 0;    // [s] the last row before the rise more than kSpikeStep below the peak
  double t = 0;        // [s] the peak: the first row of its level (a plateau peaks at its start)
  double end = 0;      // [s] the first row after the peak more than kSpikeStep below it
  double before = 0;   // [m/s] |v'| at start
  double peak = 0;     // [m/s] |v'| at t
  double after = 0;    // [m/s] |v'| at end
  int leg = -1;        // at end: the support leg at its movable limit, or -1
  std::string reason;  // why the speed fell (as StallInterval::reason, at end)
};

// Thresholds of the stops and spikes of a run (README, "Stops and spikes").
inline constexpr double kSignificantSpeed = 0.05;   // [m/s] |v| of a significant command
inline constexpr double kSignificantYawRate = 0.1;  // [rad/s] |w| of a significant command
inline constexpr double kStopFraction = 0.1;        // stopped: u' under this share of u
inline constexpr double kMinStop = 0.3;             // [s] the shortest stop
inline constexpr double kSpikeStep = 0.1;           // [m/s] the rise and the fall of a spike
inline constexpr double kSpikeWindow = 0.3;         // [s] rise start to fall end at most

struct RunMetrics {
  double duration = 0;  // [s]
  // per leg, in the robot's order
  std::vector<double> duty_factor;  // beta per leg (support time / cycle time)
  std::vector<double> stride;       // mean support stroke per leg [m]
  std::vector<int> lifts;
  double distance = 0;          // path length [m]
  double mean_speed = 0;        // mean |v'| [m/s]
  double mean_yaw_rate = 0;     // mean |w'| [rad/s]
  double mean_speed_ratio = 0;  // |v'| integral over |v| integral
  double lifts_per_metre = 0;
  int limit_hits = 0;     // cycles with a support foot at its movable limit while moving
  double stall_time = 0;  // [s] limited speed under 1 % of a non-zero command
  std::vector<StallInterval> stalls;
  double slow_time = 0;                  // [s] limited speed under 10 % of a non-zero command
  std::vector<StallInterval> slowdowns;  // those intervals, with the reason at their start
  // stops: intervals of kMinStop or longer in which the limited twist stays under kStopFraction
  // of a significant command (|v| >= kSignificantSpeed or |w| >= kSignificantYawRate), weighed
  // on the significant components only; a cycle whose command is not significant ends one
  std::vector<StallInterval> stops;  // with the reason at their start
  double stop_time = 0;              // [s] their total length
  std::vector<SpeedSpike> spikes;    // short rises and falls of |v'| under a steady command
  int stop_count() const { return static_cast<int>(stops.size()); }
  int spike_count() const { return static_cast<int>(spikes.size()); }
  int incomplete_returns = 0;  // touchdowns more than 1 mm from the target
  // ... by reason: put down early by the lift rule (eq. (7), (17)); the swing reached its time
  // bound (Planner::swing_time_bound); put down early by the improved rules (algorithm.md §15);
  // the target moved after the swing began (Fig. 14)
  int incomplete_forced = 0, incomplete_swing_bound = 0, incomplete_target_moved = 0;
  int incomplete_early = 0;
  int forced_placings = 0;
  int lifts_again = 0;  // feet of the free gait lifted again from placing (algorithm.md §16)
  double longest_return = 0;         // [s] the longest a leg stayed off the ground (whole cycles)
  int longest_return_leg = -1;       // its leg
  double longest_return_end = 0;     // [s] when it touched down (or the run ended)
  double air_time = 0;               // [s] time with a group (any leg) off the ground
  // [s] time with k legs off the ground, k = 0..legs (the free gait's one-, two- and no-leg
  // phases, algorithm.md §16)
  std::vector<double> legs_in_air_time;
  // lifts by the set of legs that lifted in the same cycle, named "FL" or "FL+HR" (leg order)
  std::map<std::string, int> lifts_together;
  // cycles with a lift by the rule that set it off (lift_reason_name: "chain", "at_limit", ...)
  std::map<std::string, int> lift_reasons;
  int workspace_violations = 0;      // cycles x legs with a support foot outside its sector
  double max_violation = 0;          // [m]
  double min_stability_margin = 0;   // [m]
  double mean_stability_margin = 0;  // [m]
  double max_support_slip = 0;       // [m] largest drift of a support foot in the world
};

RunMetrics compute_metrics(const RunLog& log);

// The metrics of a run computed as it goes, one record at a time, in memory that does not grow
// with the run (compute_metrics is this over the rows of a log): for runs streamed to disk.
class MetricsBuilder {
 public:
  explicit MetricsBuilder(const Robot& robot);
  ~MetricsBuilder();
  MetricsBuilder(const MetricsBuilder&) = delete;
  MetricsBuilder& operator=(const MetricsBuilder&) = delete;

  void add(const CycleRecord& record);
  // The metrics of the records added; the builder is spent.
  RunMetrics finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Speed ratios of run a against run b over the windows of eqs. (23), (24). A ratio is NaN where
// run b neither moves (k_s, mean_speed_ratio) nor turns (k_r, mean_yaw_ratio) in a window of it:
// undefined, not 0.
struct Comparison {
  double k_s = 0;  // eq. (23): straight speed, 0-10 s and 15-33 s
  double k_r = 0;  // eq. (24): yaw rate, 10-15, 20-25, 30-33 s weighted 5/13, 5/13, 3/13
  double mean_speed_ratio = 0;  // mean |v'| a / b over the whole run
  double mean_yaw_ratio = 0;    // mean |w'| a / b
};
Comparison compare_runs(const RunLog& a, const RunLog& b);

// Time integral of |v'| (or |w'|) over [t0, t1].
// With `unit`, of |v'| / unit (compare_runs: huge finite speeds do not overflow the sum).
double integral_speed(const RunLog& log, double t0, double t1, bool yaw, double unit = 1.0);

}  // namespace pedgait
