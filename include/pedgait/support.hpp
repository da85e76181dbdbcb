// The support polygon: the convex hull of the points a robot stands on, and how far a point lies
// inside it (algorithm.md §13, static stability of a gait).
#pragma once

#include <array>

#include "pedgait/robot.hpp"
#include "pedgait/vec2.hpp"

namespace pedgait {

// Every foot and both wheels.
inline constexpr int kMaxSupportPoints = kMaxLegs + 2;
using SupportPoints = std::array<Vec2, kMaxSupportPoints>;

// Signed distance [m] from c to the boundary of the convex hull of the first n points (positive
// inside, negative outside; -infinity when the hull has no area). Reorders pts; allocates nothing.
double hull_margin(SupportPoints& pts, int n, Vec2 c) noexcept;

}  // namespace pedgait
