// The PEDM gait planner: built once from a validated configuration, then update() once per
// gait cycle (algorithm.md §6). update() is noexcept and allocates nothing.
#pragma once

#include <array>
#include <cstdint>

#include "pedgait/gait.hpp"
#include "pedgait/kinematics.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/vec2.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait {

enum class Phase : std::uint8_t { kSupport = 0, kLifting = 1, kSwinging = 2, kPlacing = 3 };
const char* phase_name(Phase p);

enum class Result : int {
  kOk = 0,
  kNonFiniteCommand = 1,  // the command had a NaN or infinity; the cycle was not executed
};
const char* result_name(Result r);

// Events of one cycle, per leg (bit flags).
enum EventBits : std::uint8_t {
  kEventLift = 1,                 // support -> lifting
  kEventSwing = 2,                // lifting -> swinging (C_rt fixed)
  kEventPlace = 4,                // swinging -> placing at the target
  kEventForcedPlacing = 8,        // put down early by the lift rule, eq. (7)/(17)
  kEventTouchdown = 16,           // placing -> support
  kEventTouchdownNoContact = 32,  // reached the margin depth d without a contact report
  kEventSwingTimeout = 64,        // swinging -> placing short of the target: the swing reached
                                  // its time bound (the target moved with the command)
};

// Why the limited twist differs from the command (for reports).
enum class LimitReason : std::uint8_t {
  kNone = 0,
  kAbsoluteBound = 1,  // robot's max speed / yaw rate
  kWorkspace = 2,      // eqs. (12)-(13) / (20)-(21)
  kAcceleration = 3,   // ramping toward the command at PlannerConfig::max_acceleration etc.
};

struct PlannerConfig {
  Robot robot;
  GaitSpec gait;
  // Touchdown from the per-leg contact input instead of geometry: the placing foot keeps
  // descending up to touchdown_depth below the nominal ground until contact is reported.
  bool touchdown_from_contact = false;
  double touchdown_depth = 0.03;  // margin depth d [m]
  // Relative tolerance of the lift condition t_m <= t_r (algorithm.md §6 step 4).
  double lift_tolerance = 1e-7;
  // Bounds on how fast the executed twist may change, for a robot whose drives cannot follow a step
  // (0: none, the paper's planner, where accelerations are ignored). With a bound, each cycle the
  // command is moved from the last cycle's u' toward the operator's, along the straight line
  // between them in (v, w), by at most the bound x cycle time in each component (so a start from
  // rest keeps the command's turning centre); the workspace limit then scales it as before, so
  // u' rises no faster than the bounds but still falls at once when the workspace asks for it.
  // A bound of 0 leaves that component unbounded by itself; while the other one ramps, it moves
  // along the same line, at the pace the bounded component sets.
  double max_acceleration = 0;      // [m/s^2]
  double max_yaw_acceleration = 0;  // [rad/s^2]
  // Longest swing phase [s]; a group still swinging then is put down where it is (its return is
  // incomplete). 0: the time the longest straight swing inside a sector takes at v_r, which a
  // swing toward a target that does not move never reaches (docs/algorithm.md, "Bounded returns").
  double max_swing_time = 0;
};

// Throws ConfigError naming the field.
void validate(const PlannerConfig& config);

struct PlannerInput {
  Twist command;                          // operator's command u = (v, w)
  std::array<bool, kLegCount> contact{};  // per-leg touchdown flags (touchdown_from_contact)
};

struct LegOutput {
  Phase phase = Phase::kSupport;
  Vec3 foot;                       // foot target, body frame, z above ground [m]
  double time_to_limit = 0;        // t_m [s] (support; +inf without limit)
  double normalized_position = 0;  // l / l_max (support)
  double l = 0, l_max = 0;         // [m]
  double swing_speed_factor = 1;   // C_rt of the current/last return, eq. (14)
  Vec2 target_landing_point;       // x_d [m]
  JointAngles joints{};            // inverse kinematics of foot [rad]
  bool joints_reachable = true;
  std::uint8_t events = 0;  // EventBits of this cycle
};

struct PlannerOutput {
  Result result = Result::kOk;
  Twist limited;     // u' executed during the cycle
  double scale = 1;  // s in u' = s u (u: the command after the absolute bound and any slew)
  LimitReason limit_reason = LimitReason::kNone;
  int limiting_leg = -1;     // the leg whose bound set s, or -1
  int returning_group = -1;  // group in the air at the end of the cycle, or -1
  std::array<LegOutput, kLegCount> legs;
};

// The planner's state: everything update() changes, as plain data (model and state apart: the
// configuration is the model). A tool or a test reads it with Planner::state() and starts a
// planner from a chosen state with Planner::set_state() instead of stepping toward it.
struct PlannerLegState {
  Phase phase = Phase::kSupport;
  Vec2 foot;                      // horizontal foot position, body frame [m]
  double height = 0;              // foot height above the ground [m] (0 in support)
  double swing_speed_factor = 1;  // C_rt of the current/last return, eq. (14)
};

struct PlannerState {
  std::array<PlannerLegState, kLegCount> legs;
  int returning_group = -1;    // the group with legs off the ground, or -1
  bool lift_pending = false;   // the group first in line lifts once that group is down
  double swing_elapsed = 0;    // [s] the returning group's swing so far
  Twist executed;              // u' of the last cycle (the ramp's start under acceleration bounds)
  Twist last_direction{1, 0};  // the last non-zero command (l, l_max at rest)
};

// Interface of every gait planner (PEDM and the baselines), so that all tools run them alike.
class GaitPlanner {
 public:
  virtual ~GaitPlanner() = default;
  virtual Result update(const PlannerInput& in, PlannerOutput& out) noexcept = 0;
  virtual void reset() noexcept = 0;
  virtual const Robot& robot() const noexcept = 0;
  virtual double cycle_time() const noexcept = 0;
};

class Planner final : public GaitPlanner {
 public:
  // Validates the configuration (throws ConfigError). Feet start at the reference points.
  explicit Planner(const PlannerConfig& config);

  Result update(const PlannerInput& in, PlannerOutput& out) noexcept override;
  void reset() noexcept override;
  const Robot& robot() const noexcept override { return config_.robot; }
  double cycle_time() const noexcept override { return config_.robot.cycle_time; }
  const PlannerConfig& config() const noexcept { return config_; }
  const Sector& sector(int leg) const noexcept { return sectors_[leg]; }
  // The present state, and a validated replacement of it: throws ConfigError naming the field
  // ("state.legs.FL.foot") for a state the planner cannot be in (a foot outside its sector, legs
  // of two groups off the ground, a height that does not fit the phase, a non-finite number).
  PlannerState state() const noexcept;
  void set_state(const PlannerState& state);
  // Longest swing phase [s] (PlannerConfig::max_swing_time or its automatic value).
  double swing_time_bound() const noexcept { return swing_bound_; }
  // Longest return, from lift-off to touchdown [s]: T_up + the swing bound + the longest descent
  // (h_lift / v_down, plus d / v_down with touchdown from contact). Every return ends within it,
  // whatever the command does (cycles with a rejected command are not executed and not counted).
  double return_time_bound() const noexcept;

 private:
  struct LegState {
    Phase phase = Phase::kSupport;
    Vec2 p;                   // horizontal foot position, body frame [m]
    double z = 0;             // height above ground [m]
    double swing_factor = 1;  // C_rt
  };
  // per-cycle quantities of one leg, for the current command direction
  struct LegGeometry {
    Trajectory traj;  // of the support foot (valid for motion_)
    bool valid = false;
    double rate = 0;  // dl/dt at the (bounded) command [m/s], eq. (1)
    Vec2 target;      // x_d
  };

  void update_geometry(Twist u, bool commanded) noexcept;
  double remaining(int leg) const noexcept;
  double time_to_limit(int leg, double s) const noexcept;
  int order_support_groups(std::array<int, kLegCount>& order) const noexcept;
  double chain_step(int group, double t_prev, Twist u) const noexcept;
  double shortest_putdown_time() const noexcept;
  double complete_return_time() const noexcept;
  double placing_touchdown_time(int leg) const noexcept;
  double cycle_cap(Twist u, double s, int& limiting_leg) const noexcept;
  double gait_limit_scale(Twist u, int& limiting_leg) const noexcept;
  double limit_scale(Twist u, int& limiting_leg) const noexcept;
  Twist slew_command(Twist wanted) const noexcept;
  bool lift_condition(Twist u_lim, double s) const noexcept;
  bool apply_lift_rule(PlannerOutput& out) noexcept;
  void lift_group(int group, PlannerOutput& out) noexcept;
  bool touchdown_from_contact(const PlannerInput& in, PlannerOutput& out) noexcept;
  void advance(double dt, Twist u, PlannerOutput& out) noexcept;
  void start_swing(int group, PlannerOutput& out) noexcept;
  bool group_on_ground(int group) const noexcept;
  void write_outputs(Twist u_lim, PlannerOutput& out) noexcept;

  PlannerConfig config_;
  std::array<Sector, kLegCount> sectors_;
  std::array<LegState, kLegCount> legs_;
  std::array<LegGeometry, kLegCount> geo_;
  FootMotion motion_;           // direction of the current command
  Twist last_direction_{1, 0};  // last non-zero command (for l, l_max at rest)
  int returning_group_ = -1;
  bool lift_pending_ = false;  // a group lifts once the group put down early has touched down
  bool has_geometry_ = false;
  bool has_targets_ = false;
  bool targets_commanded_ = false;
  double t_up_ = 0, t_down_ = 0;  // T_up, T_down [s]
  double swing_bound_ = 0;        // longest swing phase [s]
  double swing_elapsed_ = 0;      // time the returning group has been swinging [s]
  Twist executed_{};              // u' of the last cycle (zero after a rejected command)
};

}  // namespace pedgait
