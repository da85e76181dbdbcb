// A run as MCAP for Foxglove and ROS 2 tools (docs/tools.md).
#pragma once

#include <filesystem>

#include "pedgait/sim/run_log.hpp"

namespace pedgait::cli {

// Writes `file` (complete or absent): /tf, /scene, /command, /limited, /legs, /events and, from
// the physics simulation, /physics; one message per cycle per channel at the run's time; the
// robot's URDF as an attachment.
void write_run_mcap(const RunLog& log, const std::filesystem::path& file);

}  // namespace pedgait::cli
