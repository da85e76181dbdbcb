// libFuzzer target: a robot file that loads, driven by the planner in a stable gait
// (drivable_gait: trot, tripod, ...; a robot with none is skipped) in the kinematic simulator
// for 4 s of turning and straight commands. Issue 9: never a NaN from finite input;
// every number of every cycle's output must be finite (t_m may be +inf: no limit).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "pedgait/planner.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/sim/kinematic_sim.hpp"

namespace {

void require_finite_output(const pedgait::PlannerOutput& out) {
  using pedgait::fuzz::require_finite;
  require_finite(out.limited.v, "v'");
  require_finite(out.limited.w, "w'");
  require_finite(out.scale, "scale");
  for (const pedgait::LegOutput& leg : out.legs) {
    require_finite(leg.foot.x, "foot x");
    require_finite(leg.foot.y, "foot y");
    require_finite(leg.foot.z, "foot z");
    require_finite(leg.normalized_position, "l/l_max");
    require_finite(leg.swing_speed_factor, "C_rt");
    require_finite(leg.target_landing_point.x, "x_d x");
    require_finite(leg.target_landing_point.y, "x_d y");
    for (double q : leg.joints) require_finite(q, "joint angle");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  pedgait::fuzz::accept_or_input_error([&] {
    const pedgait::Robot robot = pedgait::parse_robot_yaml(text, "fuzz.yaml");
    const auto gait = pedgait::fuzz::drivable_gait(robot);
    if (!gait) return;
    pedgait::Planner planner({robot, *gait});
    pedgait::KinematicSimulator kinematic(planner.robot());
    pedgait::RunLoop sim(planner, kinematic);
    const int cycles = static_cast<int>(4.0 / robot.cycle_time);
    for (int k = 0; k < cycles && k < 4000; ++k) {
      // a curve, a spin, then straight beyond the limits
      const pedgait::Twist u = k < cycles / 3       ? pedgait::Twist{0.4, 0.3}
                               : k < 2 * cycles / 3 ? pedgait::Twist{0.0, -1.0}
                                                    : pedgait::Twist{2.0, 0.0};
      require_finite_output(sim.step(u).out);
    }
  });
  return 0;
}
