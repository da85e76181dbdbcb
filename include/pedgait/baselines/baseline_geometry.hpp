// What every baseline gait shares: the state of a leg, the stop-at-edge rule of a robot whose
// planner does not know the workspace, the stance of a clock gait (landing point and speed caps)
// and the planner outputs (algorithm.md §8; workspace geometry of algorithm.md §2).
#pragma once

#include <array>

#include "pedgait/gait.hpp"
#include "pedgait/gait_planner.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/vec2.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait::baselines {

// State of one leg of a baseline gait.
struct BaselineLeg {
  Phase phase = Phase::kSupport;
  Vec2 p;        // horizontal foot position, body frame [m]
  double z = 0;  // height above the ground [m]
  Vec2 target;   // landing point the planner aims at, body frame [m]
};

// The scale s in [0, 1] of twist u under which no support foot crosses its sector's edge within
// dt, and the leg that sets it (-1 when s = 1). The robot cannot move a support foot past its
// movable limit, so a baseline stops the body where the first foot reaches it.
struct EdgeStop {
  double scale = 1;
  int leg = -1;
};
EdgeStop edge_stop(const LegArray<Sector>& sectors, const LegArray<BaselineLeg>& legs,
                   int leg_count, Twist u, double dt) noexcept;

// The point of the closed sector nearest to p: where a leg that cannot reach p puts its foot.
Vec2 nearest_point_in_sector(const Sector& s, Vec2 p) noexcept;

// Landing point of a stance of duration stance_time centred on c under twist u: the point that
// the body's motion carries to c in half the stance (Raibert's rule, exact rigid motion).
inline Vec2 stance_landing_point(Vec2 c, Twist u, double stance_time) noexcept {
  return world_fixed_point_after(c, u, -stance_time / 2);
}

// The largest k >= 0 for which a stance of duration stance_time centred on every leg's
// reference point under twist k * direction stays inside the sector, and the swing between its
// ends takes at most swing_time at the robot's swing speed v_r (swing_time <= 0: no swing bound).
// Returns at most max_scale. Used to derive the static caps of the clock gaits.
double stance_fit_scale(const Robot& robot, Twist direction, double stance_time, double swing_time,
                        double max_scale);

// Fills the planner outputs of a baseline: phases, foot targets (z), x_d, joint angles, and for
// support legs l, l_max, l / l_max along the trajectory of `direction` and t_m at the twist
// `intended` (what the body would do without the stop-at-edge rule).
void write_leg_outputs(const Robot& robot, const LegArray<Sector>& sectors,
                       const LegArray<BaselineLeg>& legs, Twist direction,
                       Twist intended, PlannerOutput& out) noexcept;

// The start of a baseline's cycle: clears the events, and rejects a non-finite command (the
// outputs of a stopped robot in the present state, result kNonFiniteCommand; the state is kept).
// Returns true when the command was rejected.
bool reject_non_finite(const PlannerInput& in, const Robot& robot,
                       const LegArray<Sector>& sectors,
                       const LegArray<BaselineLeg>& legs, Twist direction,
                       PlannerOutput& out) noexcept;

// The two groups that alternate in a baseline trot: the robot's built-in trot (four legs) or
// tripod (six legs) when `gait` is unset (no legs), else `gait`, which must have two groups and
// fit the robot. Throws ConfigError.
GaitSpec alternating_pairs(const Robot& robot, const GaitSpec& gait);

// Scales u uniformly (keeping the turning centre) so that |v| <= max_v and |w| <= max_w;
// returns the scale.
double cap_twist(Twist& u, double max_v, double max_w) noexcept;

}  // namespace pedgait::baselines
