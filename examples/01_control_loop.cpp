// 01: the planner in a control loop. Build it from a validated configuration, then call
// update() once per gait cycle with the operator's command; read the limited twist for the
// wheels and each leg's foot target and joint angles for the leg servos.
#include <cmath>
#include <cstdio>

#include "pedgait/planner.hpp"

int main() {
  using namespace pedgait;
  // set-up (may throw ConfigError naming the field; never in the loop)
  PlannerConfig config{chariot3(), trot_gait()};
  Planner planner(config);

  PlannerInput in;
  PlannerOutput out;
  double x = 0;  // distance travelled [m]
  int lifts = 0;
  for (int cycle = 0; cycle < 1000; ++cycle) {  // 30 s at 30 ms
    // the operator asks for 0.5 m/s, more than the legs can give; a NaN now and then is
    // rejected with a result code and the state stays as it was
    in.command = {0.5, cycle >= 500 ? 0.2 : 0.0};
    if (cycle == 700) in.command.v = NAN;
    const Result r = planner.update(in, out);  // noexcept, allocation-free
    if (r != Result::kOk) {
      std::printf("cycle %d: command rejected (%s)\n", cycle, result_name(r));
      continue;
    }
    x += out.limited.v * planner.cycle_time();
    for (const LegOutput& leg : out.legs) lifts += (leg.events & kEventLift) != 0;
    if (cycle % 250 == 0) {
      std::printf("t=%5.2f s  v'=%.3f m/s  w'=%.3f rad/s  FL %-8s foot (%.3f, %.3f, %.3f)\n",
                  (cycle + 1) * planner.cycle_time(), out.limited.v, out.limited.w,
                  phase_name(out.legs[0].phase), out.legs[0].foot.x, out.legs[0].foot.y,
                  out.legs[0].foot.z);
    }
  }
  std::printf("travelled %.2f m with %d leg lifts\n", x, lifts);
  // the example is run as a test: fail if the robot did not walk
  return (x > 5.0 && lifts > 10) ? 0 : 1;
}
