// The support polygon: the convex hull of the points a robot stands on, and how far a point lies
// inside it (algorithm.md §13, static stability of a gait).
#pragma once

#include <array>

#include "pedgait/gait_planner.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/vec2.hpp"

namespace pedgait {

// Every foot and both wheels.
inline constexpr int kMaxSupportPoints = kMaxLegs + 2;
using SupportPoints = std::array<Vec2, kMaxSupportPoints>;

// Signed distance [m] from c to the boundary of the convex hull of the first n points (positive
// inside, negative outside; -infinity when the hull has no area). Reorders pts; allocates nothing.
double hull_margin(SupportPoints& pts, int n, Vec2 c) noexcept;

// The stability margin [m]: signed distance from the robot's centre of mass to the edge of the
// polygon of its wheel contacts and the feet of the legs in `standing`, at `feet` (body frame);
// positive inside, -infinity with fewer than three points. The one margin of the project: the
// gaits' (feet at their reference points), the free gait's lift rule (where the feet are) and the
// run's metrics and log (the feet of a cycle) all call it.
double support_margin(const Robot& robot, const LegArray<Vec2>& feet, LegMask standing) noexcept;

// The stability margin of a cycle's output: its support feet where they stand, and the wheels.
double stability_margin(const Robot& robot, const PlannerOutput& out) noexcept;

}  // namespace pedgait
