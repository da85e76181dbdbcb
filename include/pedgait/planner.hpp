// The PEDM gait planner: built once from a validated configuration, then update() once per
// gait cycle (algorithm.md §6). update() is noexcept and allocates nothing.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string_view>

#include "pedgait/gait.hpp"
#include "pedgait/gait_planner.hpp"
#include "pedgait/kinematics.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/vec2.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait {

// Which rules plan the gait (algorithm.md §15): the paper's, exactly as published, or pedgait's
// improved rules, which keep moving after a sudden change of command where the legs allow it.
enum class PlannerRules : std::uint8_t {
  kPaper,
  kImproved,
};
// "paper" or "improved"
const char* rules_name(PlannerRules rules) noexcept;
// false for any other text
bool parse_rules(std::string_view text, PlannerRules& rules) noexcept;

struct PlannerConfig {
  Robot robot;
  GaitSpec gait;
  // The improved rules by default; PlannerRules::kPaper reproduces the paper's runs exactly.
  PlannerRules rules = PlannerRules::kImproved;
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
  // The improved rules' hedged landings (algorithm.md §15, rule 3): for hedge_window [s] after the
  // command's direction of motion changes, a returning foot is sent a fraction of the way from
  // the target landing point x_d toward c_i along its trajectory, keeping stroke for the next
  // change; then to x_d again. hedge_fraction with one leg in the air at a time (creep, wave),
  // hedge_fraction_by_turns with groups in the air by turns (trot, pace, tripod) and in the free
  // gait. 0: never.
  double hedge_fraction = 0.25;
  double hedge_fraction_by_turns = 0.15;
  double hedge_window = 6.0;  // [s]
  // The landings at a slow command of the free gait and of the gaits with the while-returning
  // limiter (trot, pace, tripod; algorithm.md §16, "Slow commands"), with the improved rules:
  // while the fastest foot, at its c_i, moves slower than slow_hedge_speed [m/s]
  // under the command, the landings are hedged toward c_i by 1 - that speed / slow_hedge_speed
  // (c_i itself as the command goes to zero, as with no command), or within rule 3's window by
  // hedge_fraction_by_turns where that is more. The command is the cycle's, after the
  // acceleration bounds and before the workspace's limit. 0: never.
  double slow_hedge_speed = 0.15;
};

// Throws ConfigError naming the field.
void validate(const PlannerConfig& config);
// The same for the settings alone, the robot and the gait taken as valid (a tool checks the
// settings its options give before it makes any gait).
void validate_settings(const PlannerConfig& config);

// The planner's model (model and state apart, as MuJoCo's mjModel and mjData): the checked
// configuration and what is derived from it once, immutable, so that planners can share it.
class PlannerModel {
 public:
  // Validates the configuration (throws ConfigError).
  explicit PlannerModel(const PlannerConfig& config);

  const PlannerConfig& config() const noexcept { return config_; }
  const Robot& robot() const noexcept { return config_.robot; }
  // The gait a planner starts in (the gait in force is the planner's: Planner::gait()).
  const GaitSpec& initial_gait() const noexcept { return config_.gait; }
  int leg_count() const noexcept { return n_; }
  const Sector& sector(int leg) const noexcept { return sectors_[leg]; }
  double lift_time() const noexcept { return t_up_; }     // T_up = h_lift / v_up [s]
  double place_time() const noexcept { return t_down_; }  // T_down = h_lift / v_down [s]
  // Longest swing phase [s] (PlannerConfig::max_swing_time or its automatic value).
  double swing_time_bound() const noexcept { return swing_bound_; }
  // Longest return, from lift-off to touchdown [s]: T_up + the swing bound + the longest descent
  // (h_lift / v_down, plus d / v_down with touchdown from contact).
  double return_time_bound() const noexcept;

 private:
  PlannerConfig config_;
  int n_ = 0;
  LegArray<Sector> sectors_;
  double t_up_ = 0, t_down_ = 0, swing_bound_ = 0;
};

// The planner's state: everything update() changes, as plain data (model and state apart: the
// configuration is the model). A tool or a test reads it with Planner::state() and starts a
// planner from a chosen state with Planner::set_state() instead of stepping toward it.
struct PlannerLegState {
  Phase phase = Phase::kSupport;
  Vec2 foot;                      // horizontal foot position, body frame [m]
  double height = 0;              // foot height above the ground [m] (0 in support)
  double swing_speed_factor = 1;  // C_rt of the current/last return, eq. (14)
  double swing_elapsed = 0;       // [s] this leg's swing so far (the free gait's own clock)
  // the free gait (algorithm.md §16, "Lifted again"): this return went back up from placing
  // (kEventLiftAgain), once in a return; the foot is being put down short of its target on
  // purpose (rule 2, the lift rule) since the direction of motion last turned
  bool lifted_again = false;
  bool put_down_short = false;
  // A support foot's trajectory as the planner carries it from cycle to cycle: found when the
  // foot touched down or the direction of motion changed, then its l advanced by the way walked
  // (algorithm.md §6, step 6). A planner restored with it continues bit for bit as the one it
  // came from; found anew from the foot it may differ in the last bits, and the free gait's
  // choices can part from there. has_trajectory false (a state made by hand), a leg off the
  // ground, or a trajectory that is not the foot's within kTrajectoryTolerance (the foot or
  // last_direction edited): found anew.
  bool has_trajectory = false;
  Trajectory trajectory;
  static constexpr double kTrajectoryTolerance = 1e-7;  // [m]
};

struct PlannerState {
  int leg_count = 0;  // the first leg_count entries of `legs` are the robot's
  LegArray<PlannerLegState> legs;
  // The legs of the return in progress (lifted together; some may already be down again), or
  // none. With a fixed gait they are one of its groups.
  LegMask returning = 0;
  // the group first in line lifts at the next commanded cycle with no leg in the air
  bool lift_pending = false;
  double swing_elapsed = 0;    // [s] the return's swing so far
  Twist executed;              // u' of the last cycle (the ramp's start under acceleration bounds)
  Twist last_direction{1, 0};  // the last non-zero command (l, l_max at rest)
  // [s] time left of rule 3's window since the command's direction of motion last changed (at
  // most PlannerConfig::hedge_window). It counts down whatever the rules and the gait; the
  // landings are hedged while it is above 0 with the improved rules and the gait's hedge fraction
  // above 0 (also at slow commands, inside or outside the window, for the free gait and the gaits
  // with the while-returning limiter: PlannerConfig::slow_hedge_speed).
  double hedge_left = 0;
  // [s] time since the direction of motion of some leg's reference point last turned by more than
  // 0.03 rad from one cycle to the next, at most kTurnClockMax: the free gait does not put down
  // early legs that are all still lifting and lifted since (algorithm.md §16).
  double since_turn = kTurnClockMax;
  static constexpr double kTurnClockMax = 3600.0;
};

class Planner final : public GaitPlanner {
 public:
  // Validates the configuration (throws ConfigError). Feet start at the reference points.
  // reset() puts them back there and drops a requested gait; the gait in force stays.
  explicit Planner(const PlannerConfig& config);
  // A planner on a model that others may share.
  explicit Planner(std::shared_ptr<const PlannerModel> model);

  Result update(const PlannerInput& in, PlannerOutput& out) noexcept override;
  void reset() noexcept override;
  const Robot& robot() const noexcept override { return model_->robot(); }
  double cycle_time() const noexcept override { return model_->robot().cycle_time; }
  const PlannerModel& model() const noexcept { return *model_; }
  // The configuration it was built from (its gait is the one it started in).
  const PlannerConfig& config() const noexcept { return model_->config(); }
  // The gait in force (it changes when a requested gait takes effect).
  const GaitSpec& gait() const noexcept { return gait_; }
  int leg_count() const noexcept { return n_; }
  const Sector& sector(int leg) const noexcept { return model_->sector(leg); }
  // The present state, and a validated replacement of it: throws ConfigError naming the field
  // ("state.legs.FL.foot") for a state the planner cannot be in (a foot outside its sector, legs
  // off the ground that are not one returning group, a height that does not fit the phase, a
  // non-finite number).
  PlannerState state() const noexcept;
  void set_state(const PlannerState& state);
  // Asks for another gait on the running planner (algorithm.md §14, gait changes): it takes effect
  // at the start of the first cycle with no leg in the air, the feet where they are. A second
  // request before then replaces the first. Throws ConfigError for a gait that does not fit the
  // robot (validate(gait, robot)). Not for the real-time thread: it copies the gait.
  void request_gait(const GaitSpec& gait) override;
  bool changes_gait() const noexcept override { return true; }
  std::string_view gait_name() const noexcept override { return gait_.name; }
  bool gait_change_pending() const noexcept override { return gait_pending_; }
  // Longest swing phase [s] (PlannerModel::swing_time_bound).
  double swing_time_bound() const noexcept { return model_->swing_time_bound(); }
  // Longest return of the gait in force, from lift-off to touchdown [s]: PlannerModel::
  // return_time_bound, and for the free gait under the improved rules, whose foot may go back up
  // from placing once in a return, T_up + T_down more (algorithm.md §16). Every return ends
  // within it, whatever the command does (cycles with a rejected command are not executed and
  // not counted; a return lies within one gait, as a gait changes with every leg on the ground).
  double return_time_bound() const noexcept {
    return model_->return_time_bound() +
           (lifts_placing_again() ? model_->lift_time() + model_->place_time() : 0.0);
  }
  // Whether a foot placing may go back up (the free gait under the improved rules).
  bool lifts_placing_again() const noexcept {
    return gait_.free && cfg().rules == PlannerRules::kImproved;
  }

 private:
  struct LegState {
    Phase phase = Phase::kSupport;
    Vec2 p;                   // horizontal foot position, body frame [m]
    double z = 0;             // height above ground [m]
    double swing_factor = 1;  // C_rt
    double swung = 0;         // [s] its swing so far (the free gait: a clock per leg)
    bool lifted_again = false;    // PlannerLegState::lifted_again
    bool put_down_short = false;  // PlannerLegState::put_down_short
    // a lift or a touchdown: the free gait's flags of the return before are spent
    void end_return_flags() noexcept {
      lifted_again = false;
      put_down_short = false;
    }
  };
  // per-cycle quantities of one leg, for the current command direction
  struct LegGeometry {
    Trajectory traj;  // of the support foot (valid for motion_)
    bool valid = false;
    double rate = 0;  // dl/dt at the (bounded) command [m/s], eq. (1)
    Vec2 target;      // x_d
  };

  // cycle (planner_cycle.cpp)
  void update_geometry(Twist u, bool commanded) noexcept;
  double hedge_fraction() const noexcept;
  bool returns_by_turns() const noexcept;
  double slow_hedge(const FootMotion& m, Twist u) const noexcept;
  // The trajectory of leg `leg`'s foot at p under motion_. The last few points asked for each leg
  // since the direction last changed are remembered (a foot placing, lifting or landing at its
  // target is asked about the same point in every cycle, and a cycle with an event asks its
  // questions twice); the same point gives the same trajectory, bit for bit. The reference holds
  // until the next call for that leg.
  const Trajectory& trajectory_at(int leg, Vec2 p) const noexcept;
  void forget_trajectories() noexcept;
  bool touchdown_from_contact(const PlannerInput& in, PlannerOutput& out) noexcept;
  bool apply_pending_gait() noexcept;
  void write_outputs(Twist u_lim, PlannerOutput& out) noexcept;
  // return-time chain (planner_chain.cpp)
  double remaining(int leg) const noexcept;
  double time_to_limit(int leg, double s) const noexcept;
  // `legs_in_line`, when given: the legs of each group in line, in the same order
  int order_support_groups(LegArray<int>& order,
                           LegArray<LegMask>* legs_in_line = nullptr) const noexcept;
  // `legs`: the legs of the group (GaitSpec::group_legs)
  double chain_step(LegMask legs, double t_prev, Twist u) const noexcept;
  // first_leg: the leg of that group with the smallest t_m
  LegMask first_return_set(int* first_leg = nullptr) const noexcept;
  bool holds_margin(LegMask lifted) const noexcept;
  int room_maker(int blocked) const noexcept;
  bool idle_lift_one_by_one(PlannerOutput& out) noexcept;
  bool lift_holding_margin(LegMask set, int first, LiftReason why, PlannerOutput& out) noexcept;
  double shortest_putdown_time() const noexcept;
  double complete_return_time() const noexcept;
  double placing_touchdown_time(int leg) const noexcept;
  bool lift_condition(Twist u_lim, double s, int* trigger = nullptr) const noexcept;
  // velocity limitation (planner_limiter.cpp)
  double cycle_cap(Twist u, double s, int& limiting_leg) const noexcept;
  double gait_limit_scale(Twist u, int& limiting_leg) const noexcept;
  double above_chain_extra(Twist u) const noexcept;
  double margin_after(Twist u, double s) const noexcept;
  double stability_cap(Twist u, double s) const noexcept;
  bool landing_off_target() const noexcept;
  bool rising_while_returning(Twist u, double s) const noexcept;
  double longest_lifting_way(int with = -1) const noexcept;
  double return_time_from(double z, double way) const noexcept;
  double swing_end_time() const noexcept;
  Vec2 swing_landing(int leg, double t) const noexcept;
  // improved rules (planner_outlook.cpp, algorithm.md §15)
  // every leg as the improved rules' chain sees it: where it stands on the ground and from when
  // (now for a support foot, at its landing point once landed for a foot in the air), and the way
  // left to its movable limit from there with its speed at the command
  struct Outlook {
    LegArray<Vec2> at;
    LegArray<double> since{};  // [s] from the start of the cycle
    LegArray<double> rem{};    // [m] l_max - l from `at`
    LegArray<double> rate{};   // [m/s] dl/dt at `at`, at the command (scale 1)
    double ready = 0;          // [s] the present return complete (t'_r(0))

    // When leg i reaches its movable limit at scale s [s] (at once once it stands, for a foot
    // standing at its limit).
    double limit_time(int i, double s) const noexcept {
      if (rem[i] <= 1e-12 && rate[i] > 0) return since[i];
      if (rate[i] * s > 0 && rem[i] < std::numeric_limits<double>::infinity()) {
        return since[i] + rem[i] / (rate[i] * s);
      }
      return std::numeric_limits<double>::infinity();
    }
    // The way leg i has left when it lifts at t at scale s [m]: infinity when it has not stood
    // before t or has no limit.
    double slack_at(int i, double s, double t) const noexcept {
      const double standing = t - since[i];
      if (standing > 0 && rem[i] < std::numeric_limits<double>::infinity()) {
        return rem[i] - s * rate[i] * standing;
      }
      return std::numeric_limits<double>::infinity();
    }
  };
  void outlook_now(Twist u, Outlook& o, bool airborne = true) const noexcept;
  // the free gait sets `now` to the outlook of the present state (outlook_now), which its lift
  // rule (due_legs) asks again in the same cycle
  double limit_scale(Twist u, int& limiting_leg, Outlook& now) const noexcept;
  double free_limit_scale(const Outlook& o, Twist u, int& limiting_leg,
                          bool present_only) const noexcept;
  // The moment until which a chain holds leg i that lifts at t: t, or for a leg not standing now
  // in the free gait's limit, the end of the present returns (present_returns_only_).
  double held_until(const Outlook& o, int i, double t) const noexcept {
    return gait_.free && present_returns_only_ && o.since[i] > 0 ? std::min(t, o.ready) : t;
  }
  void way_left(int leg, Twist u, Vec2 p, double& rem, double& rate) const noexcept;
  bool outlook_put_down(Twist u, Outlook& o, double delay, bool ways = true) const noexcept;
  bool outlook_land_at(const Outlook& ground, Outlook& o, double f) const noexcept;
  void land_ways(Twist u, Outlook& o) const noexcept;
  double first_link_scale(const Outlook& o, bool ground_only, int& limiting_leg) const noexcept;
  bool ground_bound_at_most(const Outlook& o, double x) const noexcept;
  bool in_the_air(int leg) const noexcept;
  bool lifted_for_this_direction() const noexcept;
  LegMask swinging_with(int leg) const noexcept;
  bool turned(const FootMotion& before, const FootMotion& now) const noexcept;
  double planned_landing_scale(Twist u, double s, int& limiting_leg) const noexcept;
  double outlook_slack(const Outlook& o, Twist u, double s, int* failing,
                       bool sign_only = false) const noexcept;
  double outlook_scale(const Outlook& o, Twist u, int& limiting_leg, double floor = 0,
                       double guess = -1) const noexcept;
  double last_scale(Twist u) const noexcept;
  bool put_down_early(Twist u, double s, PlannerOutput& out) noexcept;
  bool lift_placing_again(Twist u, double s, PlannerOutput& out) noexcept;
  // the free gait's overlapping returns (planner_free.cpp, algorithm.md §16)
  bool overlapping() const noexcept { return gait_.free && free_overlap_; }
  double overlap_slack(const Outlook& o, Twist u, double s, int* failing, int delayed_leg,
                       double delay, bool sign_only = false) const noexcept;
  LegMask due_legs(Twist u, double s, const Outlook& now, int& trigger,
                   LiftReason& why) const noexcept;
  LegMask best_partner(const Outlook& o, Twist u, int trigger, LegMask due) const noexcept;
  double scale_if_lifted(const Outlook& now, Twist u, LegMask lift) const noexcept;
  double pairing_scale(const LegArray<double>& stroke, const LegArray<double>& back, LegMask a,
                       LegMask b) const noexcept;
  void steady_stroke(int i, Twist u, double& time, double& back) const noexcept;
  double lateral_spread(LegMask legs) const noexcept;
  void advance_free_returns(double dt, LegArray<double>& since, PlannerOutput& out) noexcept;
  Twist slew_command(Twist wanted) const noexcept;
  // return phases (planner_return.cpp)
  bool apply_lift_rule(PlannerOutput& out) noexcept;
  void lift_set(LegMask set, PlannerOutput& out) noexcept;
  void put_down_returning(std::uint16_t event, PlannerOutput& out) noexcept;
  double phase_end_time(int leg, double floor_z) const noexcept;
  void advance(double dt, Twist u, PlannerOutput& out) noexcept;
  void start_swing(PlannerOutput& out) noexcept;
  bool returning_on_ground() const noexcept;
  int returning_group() const noexcept;

  const PlannerConfig& cfg() const noexcept { return model_->config(); }

  struct RememberedTrajectory {
    std::uint64_t x = 0, y = 0;  // the point's bits
    Trajectory traj;
  };
  static constexpr int kRemembered = 4;

  std::shared_ptr<const PlannerModel> model_;
  int n_ = 0;      // legs
  GaitSpec gait_;  // in force
  // the legs of each of gait_'s groups (GaitSpec::group_legs), derived when the gait is set
  LegArray<LegMask> group_mask_{};
  void derive_group_masks() noexcept;
  LegArray<LegState> legs_;
  LegArray<LegGeometry> geo_;
  FootMotion motion_;           // direction of the current command
  Twist last_direction_{1, 0};  // last non-zero command (for l, l_max at rest)
  LegMask returning_ = 0;       // legs of the return in progress
  bool lift_pending_ = false;   // a group lifts once the group put down early has touched down
  bool has_geometry_ = false;
  bool has_targets_ = false;
  bool targets_commanded_ = false;
  double targets_hedge_ = 0;  // the hedge of the targets (rule 3; 0: x_d)
  double swing_elapsed_ = 0;  // time the returning group has been swinging [s]
  double hedge_left_ = 0;     // [s] time left of rule 3's window (PlannerState::hedge_left)
  double since_turn_ = PlannerState::kTurnClockMax;  // [s] PlannerState::since_turn
  Twist executed_{};          // u' of the last cycle (zero after a rejected command)
  // the free gait's schedule of the coming returns (algorithm.md §16): false, one leg after
  // another; true, each leg as soon as the legs in the air with it are allowed. Chosen by
  // the limiter of the cycle (the schedule that holds the faster speed) and used by the lift rule
  // of the same cycle.
  mutable bool free_overlap_ = false;
  // the free gait's limit (free_limit_scale) holds a leg in the air only until the present
  // returns are complete, as eqs. (13) and (20) do; rule 2's landing plans, the early put-down,
  // the lift rule and the partners weigh every leg's next return, at the limit's scale
  // (algorithm.md §16)
  mutable bool present_returns_only_ = false;
  mutable bool stability_capped_ = false;  // the last limit_scale was the stability cap's
  mutable double before_stability_cap_ = 1;  // the last limit_scale before the stability cap
  mutable double free_chain_scale_ = 1;  // the chosen schedule's scale, before the cycle's cap
  GaitSpec pending_gait_;                // requested, not yet in force
  // trajectory_at's points for motion_, per leg: up to kRemembered, the oldest replaced first
  mutable LegArray<std::array<RememberedTrajectory, kRemembered>> remembered_{};
  mutable LegArray<std::uint8_t> remembered_count_{};
  mutable LegArray<std::uint8_t> remembered_next_{};
  bool gait_pending_ = false;
};

}  // namespace pedgait
