#include "pedgait/support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pedgait {

double hull_margin(SupportPoints& pts, int n, Vec2 c) noexcept {
  // at most kMaxSupportPoints points: insertion sort by x, then y
  for (int i = 1; i < n; ++i) {
    const Vec2 p = pts[i];
    int j = i;
    for (; j > 0 && (pts[j - 1].x > p.x || (pts[j - 1].x == p.x && pts[j - 1].y > p.y)); --j) {
      pts[j] = pts[j - 1];
    }
    pts[j] = p;
  }
  // Andrew's monotone chain, counter-clockwise
  std::array<Vec2, 2 * kMaxSupportPoints> h{};
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i];
  }
  const int m = k - 1;
  if (m < 3) return -std::numeric_limits<double>::infinity();
  double margin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < m; ++i) {
    const Vec2 a = h[i], b = h[i + 1];
    margin = std::min(margin, cross(b - a, c - a) / norm(b - a));
  }
  return margin;
}

double support_margin(const Robot& robot, const LegArray<Vec2>& feet, LegMask standing) noexcept {
  SupportPoints pts{};
  int n = 0;
  const auto wheels = robot.wheel_contacts();
  for (int k = 0; k < robot.wheel_count(); ++k) pts[n++] = wheels[k];
  for (int i = 0; i < robot.leg_count(); ++i) {
    if (has_leg(standing, i)) pts[n++] = feet[i];
  }
  return hull_margin(pts, n, robot.center_of_mass);
}

double stability_margin(const Robot& robot, const PlannerOutput& out) noexcept {
  LegArray<Vec2> feet{};
  LegMask standing = 0;
  for (int i = 0; i < robot.leg_count(); ++i) {
    feet[i] = {out.legs[i].foot.x, out.legs[i].foot.y};
    if (out.legs[i].phase == Phase::kSupport) standing |= leg_bit(i);
  }
  return support_margin(robot, feet, standing);
}

}  // namespace pedgait
