// The checks of issue 3 on a physics run's log, shared by the short and the long ODE tests: the
// library's own (pedgait/sim_ode/checks.hpp), which `pedgait run --sim ode` reports too.
#pragma once

#include <algorithm>
#include <string>

#include "pedgait/sim_ode/checks.hpp"

namespace pedgait::ode::testing {

using RunChecks = PhysicsChecks;

inline int column(const RunLog& log, const std::string& name) {
  const auto it = std::find(log.extra_columns.begin(), log.extra_columns.end(), name);
  return it == log.extra_columns.end() ? -1 : static_cast<int>(it - log.extra_columns.begin());
}

inline RunChecks check_run(const RunLog& log) {
  return check_physics_run(log);
}

}  // namespace pedgait::ode::testing
