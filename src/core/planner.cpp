// The planner's model (PlannerModel: the configuration checked and the constants derived from it)
// and its construction, reset, gait requests (algorithm.md §6, §14). The cycle itself is in
// planner_cycle.cpp, the return-time chain in planner_chain.cpp, the limiter in
// planner_limiter.cpp and the phases of a return in planner_return.cpp.
#include "pedgait/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pedgait {

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::kSupport:
      return "support";
    case Phase::kLifting:
      return "lifting";
    case Phase::kSwinging:
      return "swinging";
    case Phase::kPlacing:
      return "placing";
  }
  return "unknown";
}

const char* result_name(Result r) {
  switch (r) {
    case Result::kOk:
      return "ok";
    case Result::kNonFiniteCommand:
      return "non-finite command";
  }
  return "unknown";
}

const char* lift_reason_name(LiftReason r) {
  switch (r) {
    case LiftReason::kNone:
      return "none";
    case LiftReason::kChain:
      return "chain";
    case LiftReason::kFirstInLine:
      return "first_in_line";
    case LiftReason::kAtLimit:
      return "at_limit";
    case LiftReason::kMayNotWait:
      return "may_not_wait";
    case LiftReason::kIdle:
      return "idle";
    case LiftReason::kMakeRoom:
      return "make_room";
  }
  return "unknown";
}

const char* rules_name(PlannerRules rules) noexcept {
  return rules == PlannerRules::kPaper ? "paper" : "improved";
}

bool parse_rules(std::string_view text, PlannerRules& rules) noexcept {
  if (text == "paper") {
    rules = PlannerRules::kPaper;
  } else if (text == "improved") {
    rules = PlannerRules::kImproved;
  } else {
    return false;
  }
  return true;
}

namespace {
void validate_rules(PlannerRules rules) {
  if (rules != PlannerRules::kPaper && rules != PlannerRules::kImproved) {
    throw ConfigError("rules", "must be paper or improved");
  }
}

// The settings other than the rules.
void validate_other_settings(const PlannerConfig& config);
}  // namespace

void validate(const PlannerConfig& config) {
  validate_rules(config.rules);  // first, as before the settings had a check of their own
  validate(config.robot);
  validate(config.gait, config.robot);
  validate_other_settings(config);
}

void validate_settings(const PlannerConfig& config) {
  validate_rules(config.rules);
  validate_other_settings(config);
}

namespace {
void validate_other_settings(const PlannerConfig& config) {
  if (!std::isfinite(config.touchdown_depth) || config.touchdown_depth < 0 ||
      config.touchdown_depth >= config.robot.hip_height) {
    throw ConfigError("touchdown_depth", "must be a finite number in [0, hip_height)");
  }
  if (!std::isfinite(config.lift_tolerance) || config.lift_tolerance < 0 ||
      config.lift_tolerance > 1e-2) {
    throw ConfigError("lift_tolerance", "must be a finite number in [0, 0.01]");
  }
  if (!std::isfinite(config.max_acceleration) || config.max_acceleration < 0) {
    throw ConfigError("max_acceleration", "must be a finite number >= 0 (0: no bound)");
  }
  if (!std::isfinite(config.max_yaw_acceleration) || config.max_yaw_acceleration < 0) {
    throw ConfigError("max_yaw_acceleration", "must be a finite number >= 0 (0: no bound)");
  }
  // a bound below a millisecond would put every foot down where it lifted; one above an hour
  // would let a return last for ever in all but name
  if (!(config.max_swing_time == 0 ||
        (config.max_swing_time >= 1e-3 && config.max_swing_time <= 3600))) {
    throw ConfigError("max_swing_time", "must be 0 (automatic) or from 0.001 to 3600 s");
  }
  if (!std::isfinite(config.hedge_fraction) || config.hedge_fraction < 0 ||
      config.hedge_fraction >= 1) {
    throw ConfigError("hedge_fraction", "must be a finite number in [0, 1) (0: no hedging)");
  }
  if (!std::isfinite(config.hedge_fraction_by_turns) || config.hedge_fraction_by_turns < 0 ||
      config.hedge_fraction_by_turns >= 1) {
    throw ConfigError("hedge_fraction_by_turns",
                      "must be a finite number in [0, 1) (0: no hedging)");
  }
  if (!std::isfinite(config.hedge_window) || config.hedge_window < 0 ||
      config.hedge_window > 3600) {
    throw ConfigError("hedge_window", "must be a finite number of seconds in [0, 3600]");
  }
  if (!std::isfinite(config.slow_hedge_speed) || config.slow_hedge_speed < 0 ||
      config.slow_hedge_speed > 1000) {
    throw ConfigError("slow_hedge_speed", "must be a finite speed in [0, 1000] m/s (0: never)");
  }
}
}  // namespace

PlannerModel::PlannerModel(const PlannerConfig& config) : config_(config) {
  validate(config_);
  n_ = config_.robot.leg_count();
  for (int i = 0; i < n_; ++i) sectors_[i] = Sector(config_.robot.legs[i]);
  t_up_ = config_.robot.ret.lift_height / config_.robot.ret.lift_speed;
  t_down_ = config_.robot.ret.lift_height / config_.robot.ret.place_speed;
  // the longest straight swing inside a sector, at v_r (docs/algorithm.md, "Bounded returns")
  double longest = 0;
  for (int i = 0; i < n_; ++i) longest = std::max(longest, sectors_[i].diameter());
  swing_bound_ =
      config_.max_swing_time > 0 ? config_.max_swing_time : longest / config_.robot.ret.swing_speed;
}

double PlannerModel::return_time_bound() const noexcept {
  const double depth = config_.touchdown_from_contact ? config_.touchdown_depth : 0.0;
  return t_up_ + swing_bound_ + t_down_ + depth / config_.robot.ret.place_speed;
}

Planner::Planner(const PlannerConfig& config)
    : Planner(std::make_shared<const PlannerModel>(config)) {}

Planner::Planner(std::shared_ptr<const PlannerModel> model)
    : model_(std::move(model)), n_(model_->leg_count()), gait_(model_->initial_gait()) {
  derive_group_masks();
  reset();
}

void Planner::derive_group_masks() noexcept {
  group_mask_ = {};
  for (int i = 0; i < n_; ++i) group_mask_[gait_.group_of_leg[i]] |= leg_bit(i);
}

void Planner::reset() noexcept {
  for (int i = 0; i < n_; ++i) {
    legs_[i] = LegState{Phase::kSupport, model_->sector(i).reference_point(), 0.0, 1.0};
  }
  returning_ = 0;
  lift_pending_ = false;
  gait_pending_ = false;
  swing_elapsed_ = 0;
  hedge_left_ = 0;
  since_turn_ = PlannerState::kTurnClockMax;
  last_direction_ = {1.0, 0.0};
  motion_ = foot_motion(last_direction_);
  forget_trajectories();
  has_geometry_ = false;
  has_targets_ = false;
  executed_ = {};
}

void Planner::request_gait(const GaitSpec& gait) {
  validate(gait, cfg().robot);
  pending_gait_ = gait;
  gait_pending_ = true;
}

bool Planner::returning_on_ground() const noexcept {
  for (int i = 0; i < n_; ++i) {
    if (has_leg(returning_, i) && legs_[i].phase != Phase::kSupport) return false;
  }
  return true;
}

// The gait's group whose legs are the returning ones, or -1 (none returning, or legs of no group).
int Planner::returning_group() const noexcept {
  if (returning_ == 0) return -1;
  for (int g = 0; g < gait_.group_count; ++g) {
    if (group_mask_[g] == returning_) return g;
  }
  return -1;
}

}  // namespace pedgait
