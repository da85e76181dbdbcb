// Plane vectors, twists and the exact rigid motion of the body (algorithm.md §1, §2).
#pragma once

#include <cmath>
#include <limits>

namespace pedgait {

// A point or vector in the ground plane [m].
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr bool operator==(const Vec2&) const = default;
};

constexpr double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
constexpr double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm(Vec2 a) {
  return std::sqrt(a.x * a.x + a.y * a.y);
}
constexpr double squared_norm(Vec2 a) {
  return a.x * a.x + a.y * a.y;
}
// Rotation of a by angle [rad], counter-clockwise.
inline Vec2 rotate(Vec2 a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

// A point in 3-D [m]; for a foot target in the body frame, z is the height above the ground.
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  constexpr bool operator==(const Vec3&) const = default;
};

// The body's velocity: forward speed v [m/s] along body x and yaw rate w [rad/s] (algorithm.md §1).
struct Twist {
  double v = 0.0;
  double w = 0.0;
  constexpr bool operator==(const Twist&) const = default;
};

// Pose of the body in the world: position [m] and heading [rad].
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

// Displacement of the body over time tau under a constant twist, in the body frame at the start:
// dtheta = w tau, dx = v tau sin(dtheta)/dtheta, dy = v tau (1 - cos(dtheta))/dtheta.
// Written with the series near dtheta = 0 so that straight motion is exact.
struct BodyDisplacement {
  Vec2 translation;  // [m], start body frame
  double rotation;   // [rad]
};

// sin(th)/th and (1 - cos th)/th from th and its sine and cosine, with the series near th = 0.
inline void turn_ratios(double th, double s, double c, double& sinc, double& versc) {
  if (std::abs(th) < 1e-4) {
    const double th2 = th * th;
    sinc = 1.0 - th2 / 6.0 + th2 * th2 / 120.0;
    versc = th / 2.0 - th * th2 / 24.0;
  } else {
    sinc = s / th;
    versc = (1.0 - c) / th;
  }
}

inline BodyDisplacement body_displacement(Twist u, double tau) {
  const double th = u.w * tau;
  const double d = u.v * tau;
  double sinc, versc;
  turn_ratios(th, std::sin(th), std::cos(th), sinc, versc);
  return {{d * sinc, d * versc}, th};
}

// Where a point fixed in the world, at p in the body frame, is in the body frame after the body
// has moved for tau under twist u: p' = R(-dtheta) (p - translation) (algorithm.md §2, exact rigid
// motion). The sine and cosine of the turn serve both the translation and the rotation
// (cos(-x) = cos x and sin(-x) = -sin x hold exactly).
// FixedPointMotion is that motion for one (u, tau), computed once for several points (the feet of
// a group lifting together): the same operations, so the same bits, as world_fixed_point_after.
struct FixedPointMotion {
  double c = 1, s = 0;    // cosine and sine of the turn
  double dx = 0, dy = 0;  // the translation [m]
  FixedPointMotion() = default;
  FixedPointMotion(Twist u, double tau) {
    const double th = u.w * tau;
    const double d = u.v * tau;
    c = std::cos(th);
    s = std::sin(th);
    double sinc, versc;
    turn_ratios(th, s, c, sinc, versc);
    dx = d * sinc;
    dy = d * versc;
  }
  Vec2 operator()(Vec2 p) const {
    const Vec2 a = p - Vec2{dx, dy};
    return {c * a.x - (-s) * a.y, (-s) * a.x + c * a.y};
  }
};

inline Vec2 world_fixed_point_after(Vec2 p, Twist u, double tau) {
  return FixedPointMotion(u, tau)(p);
}

// world_fixed_point_after for one twist and points asked one after another, the motion computed
// again only when tau changes (the feet of a group that have stood as long share it): the same
// bits.
class FixedPointMotions {
 public:
  explicit FixedPointMotions(Twist u) : u_(u) {}
  Vec2 after(Vec2 p, double tau) {
    if (!(tau == tau_)) {
      motion_ = FixedPointMotion(u_, tau);
      tau_ = tau;
    }
    return motion_(p);
  }

 private:
  Twist u_;
  double tau_ = std::numeric_limits<double>::quiet_NaN();  // none computed yet
  FixedPointMotion motion_;
};

// The body pose after moving for tau under twist u from pose.
inline Pose2 advance_pose(Pose2 pose, Twist u, double tau) {
  const BodyDisplacement m = body_displacement(u, tau);
  const Vec2 t = rotate(m.translation, pose.yaw);
  return {pose.x + t.x, pose.y + t.y, pose.yaw + m.rotation};
}

// A body-frame point expressed in the world for the given body pose.
inline Vec2 body_to_world(Pose2 pose, Vec2 p) {
  const Vec2 r = rotate(p, pose.yaw);
  return {pose.x + r.x, pose.y + r.y};
}

}  // namespace pedgait
