// The baseline gaits by name, with optional parameters for the sweep that chose their defaults.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pedgait/gait.hpp"
#include "pedgait/gait_planner.hpp"
#include "pedgait/robot.hpp"

namespace pedgait::baselines {

inline constexpr std::array<std::string_view, 3> kBaselineNames = {
    "simple-trot", "intermittent-trot", "fixed-period"};

// A baseline from its name, with the default parameters, or with parameters after '@':
//   simple-trot@T          period T [s]
//   fixed-period@Ts/Tw     stance time Ts and swing time Tw [s]
//   intermittent-trot@S    stride S [m]
// nullptr for any other name; throws ConfigError for parameters that are malformed or invalid.
std::unique_ptr<GaitPlanner> make_baseline(const std::string& spec, const Robot& robot);

// The grid of the parameter sweep, as names for make_baseline.
std::vector<std::string> sweep_gaits();

}  // namespace pedgait::baselines
