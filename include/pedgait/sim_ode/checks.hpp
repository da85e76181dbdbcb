// What a physics run must show to be trusted, measured on its log (docs/physics.md, "Checks of
// a run"): tilt, the distance between the measured and the planned path, a body that got stuck,
// slip per stance, how deep the feet went into the ground, measured feet outside their sectors,
// touchdowns. `pedgait run --sim ode` writes them to summary.json and names every one that is
// broken (non-zero exit with --strict); the physics tests check the same numbers.
#pragma once

#include <string>
#include <vector>

#include "pedgait/sim/run_log.hpp"

namespace pedgait::ode {

struct PhysicsChecks {
  double max_tilt = 0;        // largest |roll| or |pitch| [rad]
  double end_error = 0;       // measured end position from the planned one [m]
  double max_path_error = 0;  // largest distance of the measured from the planned position [m]
  double path_length = 0;     // length of the planned path [m]
  // the first window of kStuckWindow in which the plan moved at least kStuckPlanned but the body
  // less than kStuckFraction of that: its start [s], or -1, and the distances over it [m]
  double stuck_at = -1;
  double stuck_moved = 0, stuck_planned = 0;
  // per stance: the largest distance the foot has slid on the ground since the stance began (the
  // log's *_slip, integrated from the contact's sliding velocity) [m]
  std::vector<double> slips;
  double max_slip = 0;  // [m]
  // per stance: the largest distance of the foot sphere's centre from where it was when the
  // stance began; includes the sphere's rolling (radius x the shank's turn), which is not slip [m]
  std::vector<double> drifts;
  double max_drift = 0;        // [m]
  double max_penetration = 0;  // deepest a foot sphere went into the ground (the log's *_pen) [m]
  int lifts = 0;
  int touchdowns = 0;
  int touchdowns_without_contact = 0;
  int in_the_air_at_end = 0;  // returns not finished when the run ended
  double max_outside = 0;     // measured support foot outside its sector [m]
  bool finite = true;
};

// Limits a trusted run stays within.
struct PhysicsLimits {
  double max_tilt = 0.17453292519943295;  // [rad] (10 deg)
  double max_end_error_fraction = 0.05;   // of the planned path's length (and at least 5 cm)
  double max_slip = 0.02;                 // [m] per stance
  double max_penetration = 0.02;          // [m]
  double max_outside = 0.01;              // [m]
};

inline constexpr double kStuckWindow = 2.0;     // [s]
inline constexpr double kStuckPlanned = 0.1;    // [m]
inline constexpr double kStuckFraction = 0.25;  // of the planned displacement

// The checks of a log written by run_ode (its extra columns).
PhysicsChecks check_physics_run(const RunLog& log);

// One line per broken limit, saying what and by how much; empty when the run is within them.
std::vector<std::string> physics_problems(const PhysicsChecks& c, const PhysicsLimits& limits = {});

}  // namespace pedgait::ode
