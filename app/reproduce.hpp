// The paper reproduction and the quantities its report derives.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pedgait/robot.hpp"
#include "pedgait/sim/run_log.hpp"

namespace pedgait::cli {

struct ReproduceOptions {
  std::filesystem::path out = "reproduction";
  std::filesystem::path report;     // empty: OUT/reproduction.md
  int bench_count = 100;            // random sequences of the gait comparison (0: none)
  int free_seeds = 100;             // random sequences of the free gait's section (0: none)
  std::string robot;                // empty: Chariot III
  std::filesystem::path scenarios;  // empty: the source tree's scenarios/
};
int reproduce(const ReproduceOptions& options);

// Length of the straight instantaneous trajectory through leg's reference point [m].
double straight_stroke_through_reference(const Robot& robot, int leg);
// Steady straight trot speed bound: min stroke L / (T_up + L/v_r + T_down + T_cr) [m/s].
double trot_speed_bound(const Robot& robot);

// One gait cycle of a leg, from a lift-off to the next.
struct StrideSample {
  double start = 0;        // [s]
  double period = 0;       // [s]
  double speed = 0;        // mean |v'| [m/s]
  double duty_factor = 0;  // support time / period
  double return_time = 0;  // time with any leg in the air within the period [s]
  double duty_factor_eq22 = 0;
};
std::vector<StrideSample> stride_samples(const RunLog& log, int leg);

// The cycles of a run in windows of `window` seconds from its start: per window the mean limited
// speed |v'|, the share of cycles with 0, 1, 2, ... legs in the air at the cycle's end, and the
// duty factor (the mean share of legs in support).
struct SpeedWindow {
  double start = 0;  // [s]
  double speed = 0;  // mean |v'| [m/s]
  int cycles = 0;
  std::vector<double> in_air_share;  // [k]: share of the window's cycles with k legs in the air
  double duty_factor = 0;
};
std::vector<SpeedWindow> speed_windows(const RunLog& log, double window);

}  // namespace pedgait::cli
