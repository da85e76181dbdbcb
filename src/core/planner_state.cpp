// Planner::state and Planner::set_state: the planner's state as plain data, read and replaced
// (model and state apart; docs/algorithm.md, "One cycle").
#include <cmath>
#include <string>

#include "pedgait/planner.hpp"

namespace pedgait {

PlannerState Planner::state() const noexcept {
  PlannerState s;
  s.leg_count = n_;
  for (int i = 0; i < n_; ++i) {
    PlannerLegState& leg = s.legs[i];
    leg.phase = legs_[i].phase;
    leg.foot = legs_[i].p;
    leg.height = legs_[i].z;
    leg.swing_speed_factor = legs_[i].swing_factor;
    leg.swing_elapsed = legs_[i].swung;
    leg.lifted_again = legs_[i].lifted_again;
    leg.put_down_short = legs_[i].put_down_short;
    // the trajectory the next cycle starts from (without geometry, every one is found anew)
    if (has_geometry_ && legs_[i].phase == Phase::kSupport && geo_[i].valid) {
      leg.has_trajectory = true;
      leg.trajectory = geo_[i].traj;
    }
  }
  s.returning = returning_;
  s.lift_pending = lift_pending_;
  s.swing_elapsed = swing_elapsed_;
  s.executed = executed_;
  s.last_direction = last_direction_;
  s.hedge_left = hedge_left_;
  s.since_turn = since_turn_;
  return s;
}

namespace {

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw ConfigError("state." + field, what);
}

bool finite(Twist u) {
  return std::isfinite(u.v) && std::isfinite(u.w);
}

// Whether two lengths or coordinates agree within tol (infinities only with themselves).
bool near(double a, double b, double tol) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= tol;
}

// Whether a carried trajectory is the one of the foot it goes with, within tol.
bool same_trajectory(const Trajectory& a, const Trajectory& b, double tol) {
  return a.inside == b.inside && a.bounded == b.bounded && near(a.l, b.l, tol) &&
         near(a.l_max, b.l_max, tol) && near(a.entry.x, b.entry.x, tol) &&
         near(a.entry.y, b.entry.y, tol) && near(a.exit.x, b.exit.x, tol) &&
         near(a.exit.y, b.exit.y, tol);
}

}  // namespace

void Planner::set_state(const PlannerState& s) {
  const ReturnSpec& r = cfg().robot.ret;
  const double floor_z = cfg().touchdown_from_contact ? -cfg().touchdown_depth : 0.0;
  require(
      s.leg_count == n_, "leg_count",
      "must be the robot's " + std::to_string(n_) + " legs, not " + std::to_string(s.leg_count));
  bool is_group = s.returning == 0;
  for (int g = 0; g < gait_.group_count; ++g) {
    is_group = is_group || group_mask_[g] == s.returning;
  }
  // the free gait returns any allowed set of legs together (algorithm.md §16)
  is_group = is_group || (gait_.free && legs_in(s.returning) <= gait_.max_returning &&
                          gait_.may_lift(s.returning));
  require(is_group, "returning",
          gait_.free ? "must be no leg or a set of legs the free gait may have in the air"
                     : "must be no leg or the legs of one group of the gait");
  bool in_air = false, lifting = false, other = false;
  for (int i = 0; i < n_; ++i) {
    const PlannerLegState& leg = s.legs[i];
    const std::string f = "legs." + cfg().robot.legs[i].name + ".";
    require(leg.phase == Phase::kSupport || leg.phase == Phase::kLifting ||
                leg.phase == Phase::kSwinging || leg.phase == Phase::kPlacing,
            f + "phase", "is not a phase");
    require(std::isfinite(leg.foot.x) && std::isfinite(leg.foot.y), f + "foot", "must be finite");
    require(model_->sector(i).contains(leg.foot, 1e-9), f + "foot",
            "lies outside the leg's sector");
    require(std::isfinite(leg.swing_speed_factor) && leg.swing_speed_factor >= 0 &&
                leg.swing_speed_factor <= 1,
            f + "swing_speed_factor", "must be in [0, 1]");
    require(std::isfinite(leg.swing_elapsed) && leg.swing_elapsed >= 0 &&
                leg.swing_elapsed <= model_->swing_time_bound(),
            f + "swing_elapsed", "must be in [0, the swing time bound]");
    require(std::isfinite(leg.height), f + "height", "must be finite");
    switch (leg.phase) {
      case Phase::kSupport:
        require(leg.height == 0, f + "height", "must be 0 in support");
        break;
      case Phase::kLifting:
        require(leg.height >= 0 && leg.height < r.lift_height, f + "height",
                "must be in [0, lift height) while lifting");
        break;
      case Phase::kSwinging:
        require(leg.height == r.lift_height, f + "height",
                "must be the lift height while swinging");
        break;
      case Phase::kPlacing:
        require(leg.height > floor_z && leg.height <= r.lift_height, f + "height",
                "must be in (lowest touchdown, lift height] while placing");
        break;
    }
    require(!leg.lifted_again || (gait_.free && leg.phase != Phase::kSupport), f + "lifted_again",
            "is a return of the free gait off the ground");
    require(!leg.put_down_short || (gait_.free && leg.phase == Phase::kPlacing),
            f + "put_down_short", "is a foot of the free gait placing");
    if (leg.phase == Phase::kSupport) continue;
    in_air = true;
    require(has_leg(s.returning, i), f + "phase",
            "a leg off the ground must be one of the returning legs");
    (leg.phase == Phase::kLifting ? lifting : other) = true;
  }
  require(in_air == (s.returning != 0), "returning",
          in_air ? "must hold the legs off the ground" : "must be empty with every leg in support");
  // the free gait's legs return each on its own: the returning legs are those off the ground
  for (int i = 0; i < n_ && gait_.free; ++i) {
    require(!has_leg(s.returning, i) || s.legs[i].phase != Phase::kSupport,
            "legs." + cfg().robot.legs[i].name + ".phase",
            "a returning leg of the free gait is off the ground");
  }
  // a group lifts together and leaves lifting together (Table 2, rule 2)
  require(gait_.free || !(lifting && other), "legs", "a lifting group's legs must all be lifting");
  if (lifting && !gait_.free) {
    for (int i = 0; i < n_; ++i) {
      require(!has_leg(s.returning, i) || s.legs[i].phase == Phase::kLifting,
              "legs." + cfg().robot.legs[i].name + ".phase",
              "a lifting group's legs must all be lifting");
    }
  }
  require(std::isfinite(s.swing_elapsed) && s.swing_elapsed >= 0 &&
              s.swing_elapsed <= model_->swing_time_bound(),
          "swing_elapsed", "must be in [0, the swing time bound]");
  require(finite(s.executed) && std::abs(s.executed.v) <= cfg().robot.max_speed &&
              std::abs(s.executed.w) <= cfg().robot.max_yaw_rate,
          "executed", "must be finite and within the robot's absolute bounds");
  require(finite(s.last_direction) && (s.last_direction.v != 0 || s.last_direction.w != 0),
          "last_direction", "must be finite and non-zero");

  require(std::isfinite(s.hedge_left) && s.hedge_left >= 0 && s.hedge_left <= cfg().hedge_window,
          "hedge_left", "must be in [0, hedge_window]");
  require(std::isfinite(s.since_turn) && s.since_turn >= 0 &&
              s.since_turn <= PlannerState::kTurnClockMax,
          "since_turn", "must be in [0, 3600] s");

  // the direction of the last cycle, for the trajectories carried (as update_geometry has it)
  const FootMotion motion = foot_motion(s.last_direction);
  bool carried = false;
  for (int i = 0; i < n_; ++i) {
    const PlannerLegState& leg = s.legs[i];
    legs_[i] =
        LegState{leg.phase,         leg.foot,         leg.height,        leg.swing_speed_factor,
                 leg.swing_elapsed, leg.lifted_again, leg.put_down_short};
    // a carried trajectory is taken only where it is the foot's (NaN never is)
    geo_[i].valid = leg.has_trajectory && leg.phase == Phase::kSupport &&
                    same_trajectory(leg.trajectory,
                                    instantaneous_trajectory(model_->sector(i), motion, leg.foot),
                                    PlannerLegState::kTrajectoryTolerance);
    if (geo_[i].valid) geo_[i].traj = leg.trajectory;
    carried = carried || geo_[i].valid;
  }
  returning_ = s.returning;
  lift_pending_ = s.lift_pending;
  swing_elapsed_ = s.swing_elapsed;
  executed_ = s.executed;
  last_direction_ = s.last_direction;
  hedge_left_ = s.hedge_left;
  since_turn_ = s.since_turn;
  // the geometry of the cycle is computed anew from the state
  motion_ = motion;
  forget_trajectories();
  // carried trajectories hold for the same direction, as from the last cycle
  has_geometry_ = carried;
  has_targets_ = false;
}

}  // namespace pedgait
