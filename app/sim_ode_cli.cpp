// The ODE physics simulation in the registry: `pedgait run --sim ode` (issue 3), `serve --sim ode`.
#include "registry.hpp"

#ifdef PEDGAIT_HAVE_SIM_ODE
#include "pedgait/sim_ode/ode_sim.hpp"
#endif

namespace pedgait::cli {
namespace {

#ifdef PEDGAIT_HAVE_SIM_ODE

// the run's options in the physics simulation's terms
ode::OdeOptions ode_options(const RunOptions& options) {
  ode::OdeOptions o;
  o.terrain.kind = ode::terrain_kind(options.terrain);
  o.terrain.seed = options.seed;
  o.terrain.bump_height = options.bump_height;
  o.world.solver_iterations = options.solver_iterations;
  return o;
}

// Ground the planner can walk on: it expects flat ground and puts a foot down at most the
// touchdown depth d below it (touchdown from contact), while the wheels (a walker: its other feet)
// riding a bump lift that expected ground by up to a bump's height above a foot in a hollow. So
// bumps higher than d leave feet that never find the ground (docs/physics.md, "Terrain the run can
// honour").
void check_terrain(const RunOptions& options) {
  if (options.terrain != "rough" || options.bump_height <= options.touchdown_depth) return;
  throw OptionError(
      "--bump",
      "a bump height of " + format_number(options.bump_height) +
          " m is more than the touchdown depth d = " + format_number(options.touchdown_depth) +
          " m (--touchdown-depth): with the wheels or the other feet on a bump a foot in a "
          "hollow would not reach the ground; at most d",
      "bump_height");
}

// touchdown from contact, the bounds of the drives of a 65 kg robot (docs/physics.md), the
// ground and the solver
SimulatorInfo ode_info() {
  SimulatorInfo s;
  s.touchdown_from_contact = true;
  s.max_acceleration = ode::kDriveAcceleration;
  s.max_yaw_acceleration = ode::kDriveYawAcceleration;
  s.options = {"--terrain", "--seed", "--bump", "--touchdown-depth", "--solver-iterations"};
  s.check = check_terrain;
  s.make = [](const Robot& robot, const RunOptions& options) -> std::unique_ptr<Simulator> {
    check_terrain(options);
    return std::make_unique<ode::OdeSimulator>(robot, ode_options(options));
  };
  return s;
}

#else

SimulatorInfo ode_info() {
  SimulatorInfo s;
  s.missing =
      "this build has no physics simulator (ODE was not found when it was configured; apt-get "
      "install libode-dev, then reconfigure)";
  return s;
}

#endif  // PEDGAIT_HAVE_SIM_ODE

const Registration ode_reg("ode", ode_info());

}  // namespace
}  // namespace pedgait::cli
