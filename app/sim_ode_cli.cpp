// The ODE physics simulation in the registry: `pedgait run --sim ode` (issue 3).
#ifdef PEDGAIT_HAVE_SIM_ODE

#include "pedgait/sim_ode/ode_sim.hpp"
#include "registry.hpp"

namespace pedgait::cli {
namespace {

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
  throw CLI::ValidationError(
      "--bump",
      "a bump height of " + format_number(options.bump_height) +
          " m is more than the touchdown depth d = " + format_number(options.touchdown_depth) +
          " m (--touchdown-depth): with the wheels or the other feet on a bump a foot in a "
          "hollow would not reach the ground; at most d");
}

const Registration ode_reg("ode",
                           SimulatorFn{[](GaitPlanner& planner, const Scenario& s,
                                          const std::string& gait, const RunOptions& options,
                                          const ProgressFn& progress) {
                             check_terrain(options);
                             return ode::run_ode(planner, s, gait, ode_options(options), progress);
                           }},
                           true);

}  // namespace
}  // namespace pedgait::cli

#endif  // PEDGAIT_HAVE_SIM_ODE
