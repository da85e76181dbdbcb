// The ODE physics simulation in the registry: `pedgait run --sim ode` (issue 3).
#ifdef HAVE_PEDGAIT_SIM_ODE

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

const Registration ode_reg("ode",
                           SimulatorFn{[](GaitPlanner& planner, const Scenario& s,
                                          const std::string& gait, const RunOptions& options,
                                          const ProgressFn& progress) {
                             return ode::run_ode(planner, s, gait, ode_options(options), progress);
                           }},
                           true);

}  // namespace
}  // namespace pedgait::cli

#endif  // HAVE_PEDGAIT_SIM_ODE
