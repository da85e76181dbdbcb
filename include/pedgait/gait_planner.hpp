// What every gait planner (PEDM and the baselines) reads and writes each cycle, and the interface
// that lets every tool run them alike (algorithm.md §6).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "pedgait/kinematics.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/vec2.hpp"

namespace pedgait {

struct GaitSpec;

enum class Phase : std::uint8_t { kSupport = 0, kLifting = 1, kSwinging = 2, kPlacing = 3 };
const char* phase_name(Phase p);

enum class Result : int {
  kOk = 0,
  kNonFiniteCommand = 1,  // the command had a NaN or infinity; the cycle was not executed
};
const char* result_name(Result r);

// Events of one cycle, per leg (bit flags).
enum EventBits : std::uint16_t {
  kEventLift = 1,                 // support -> lifting
  kEventSwing = 2,                // lifting -> swinging (C_rt fixed)
  kEventPlace = 4,                // swinging -> placing at the target
  kEventForcedPlacing = 8,        // put down early by the lift rule, eq. (7)/(17)
  kEventTouchdown = 16,           // placing -> support
  kEventTouchdownNoContact = 32,  // reached the margin depth d without a contact report
  kEventSwingTimeout = 64,        // swinging -> placing short of the target: the swing reached
                                  // its time bound (the target moved with the command)
  kEventEarlyPlacing = 128,       // put down short of its target by the improved rules: landing
                                  // where it is keeps the robot faster (algorithm.md §15)
  kEventLiftAgain = 256,          // placing -> lifting: the free gait's foot placing short of its
                                  // target, moved by the command, goes back up to swing to it
                                  // (once per return; algorithm.md §16)
};

// Why the limited twist differs from the command (for reports).
enum class LimitReason : std::uint8_t {
  kNone = 0,
  kAbsoluteBound = 1,  // robot's max speed / yaw rate
  kWorkspace = 2,      // eqs. (12)-(13) / (20)-(21)
  kAcceleration = 3,   // ramping toward the command at PlannerConfig::max_acceleration etc.
  kStability = 4,      // the free gait: the support left must hold the centre of mass by its
                       // margin until the legs in the air are down (algorithm.md §16)
};

// Why legs lifted in a cycle: the rule that set the lift off (PlannerOutput::lift_reason).
enum class LiftReason : std::uint8_t {
  kNone = 0,
  kChain = 1,         // the lift rule, eqs. (6)/(16): a group's t_m came down to the time its turn
                      // comes in the chain of returns
  kFirstInLine = 2,   // the group first in line, once the return put down for it touched down
                      // (eq. (7), Table 2 rule 4)
  kAtLimit = 3,       // the free gait: a foot at its movable limit
  kMayNotWait = 4,    // the free gait: lifting a cycle later would break the schedule of the
                      // coming returns (algorithm.md §16)
  kIdle = 5,          // the free gait: every leg on the ground, the first in line goes
  kMakeRoom = 6,      // the free gait: a leg due whose lift the support cannot hold with the
                      // margin where the feet are; another leg returns to its target so that it
                      // can (algorithm.md §16)
};
const char* lift_reason_name(LiftReason r);

struct PlannerInput {
  Twist command;             // operator's command u = (v, w)
  LegArray<bool> contact{};  // per-leg touchdown flags (touchdown_from_contact)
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
  std::uint16_t events = 0;  // EventBits of this cycle
};

struct PlannerOutput {
  Result result = Result::kOk;
  Twist limited;     // u' executed during the cycle
  double scale = 1;  // s in u' = s u (u: the command after the absolute bound and any slew)
  LimitReason limit_reason = LimitReason::kNone;
  int limiting_leg = -1;      // the leg whose bound set s, or -1
  int returning_group = -1;   // group in the air at the end of the cycle, or -1
  // the legs that lifted in this cycle carry kEventLift; the one whose prediction set the lift
  // off and why (-1 and kNone in a cycle without a lift); the others went with it
  int lift_trigger = -1;
  LiftReason lift_reason = LiftReason::kNone;
  bool gait_changed = false;  // a requested gait took effect at the start of this cycle
  int leg_count = 0;          // legs of the robot: the first leg_count entries of `legs`
  LegArray<LegOutput> legs;
};

// Interface of every gait planner (PEDM and the baselines), so that all tools run them alike.
class GaitPlanner {
 public:
  virtual ~GaitPlanner() = default;
  virtual Result update(const PlannerInput& in, PlannerOutput& out) noexcept = 0;
  virtual void reset() noexcept = 0;
  virtual const Robot& robot() const noexcept = 0;
  virtual double cycle_time() const noexcept = 0;
  // The gait in force (it may change during a run; the log names it per cycle).
  virtual std::string_view gait_name() const noexcept = 0;
  // Asks for another gait, which takes effect once no leg is in the air (algorithm.md §14).
  // Throws ConfigError: for a gait that does not fit the robot, or from a planner that cannot
  // change its gait (the baselines).
  virtual bool changes_gait() const noexcept { return false; }
  // A requested gait waits for the legs to come down.
  virtual bool gait_change_pending() const noexcept { return false; }
  virtual void request_gait(const GaitSpec& gait) {
    (void)gait;
    throw ConfigError("gait",
                      "the " + std::string(gait_name()) + " planner cannot change its gait");
  }
};

}  // namespace pedgait
