// Tests of src/core/workspace.cpp: the sector A_i, the instantaneous foot trajectory (l, l_max,
// entry Q, exit R), foot_speed and the target landing point (algorithm.md §1.2, §2, §2.1).
//
// Expected values come from hand derivations (written above each test) or from an independent
// brute-force reference (a polar containment test and a march-and-bisect along the foot's path),
// never from the code under test.
#include "pedgait/workspace.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "chariot_legs.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/vec2.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// Chariot III (algorithm.md §1): every sector has r in [0.30, 0.60], phi in [-20 deg, 60 deg].
constexpr double kRin = 0.30;
constexpr double kRout = 0.60;
constexpr double kPhiMin = -20 * kDeg;
constexpr double kPhiMax = 60 * kDeg;

// Hips (algorithm.md §1.1) and the signs of the angle convention (§1.2): phi = 0 along the lateral
// outward direction (lat: +1 left, -1 right), positive toward the leg's own end (end: +1 fore, -1
// hind).
struct LegFrame {
  Vec2 base;
  double lat;
  double end;
};
constexpr LegFrame kFrames[kChariotLegs] = {{{0.46, 0.20}, +1, +1},
                                            {{0.46, -0.20}, -1, +1},
                                            {{-0.46, 0.20}, +1, -1},
                                            {{-0.46, -0.20}, -1, -1}};

// mirror of an FL point onto leg i: about the x axis for right legs, the y axis for hind legs
Vec2 mirror_from_fl(int leg, Vec2 p) {
  return {p.x * kFrames[leg].end, p.y * kFrames[leg].lat};
}

// ---- independent reference model of a sector (polar coordinates about the hip)

Vec2 ref_point(int leg, double r, double phi) {
  const LegFrame& f = kFrames[leg];
  return {f.base.x + f.end * r * std::sin(phi), f.base.y + f.lat * r * std::cos(phi)};
}
double ref_radius(int leg, Vec2 p) {
  return norm(p - kFrames[leg].base);
}
double ref_angle(int leg, Vec2 p) {
  const LegFrame& f = kFrames[leg];
  return std::atan2(f.end * (p.x - f.base.x), f.lat * (p.y - f.base.y));
}
bool ref_inside(int leg, Vec2 p) {
  const double r = ref_radius(leg, p), phi = ref_angle(leg, p);
  return r >= kRin && r <= kRout && phi >= kPhiMin && phi <= kPhiMax;
}

double dist_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / squared_norm(ab), 0.0, 1.0);
  return norm(p - (a + ab * t));
}
// distance from p to the arc of radius R (phi in [kPhiMin, kPhiMax]) about leg's hip
double dist_to_arc(int leg, Vec2 p, double radius) {
  const double phi = ref_angle(leg, p);
  if (phi >= kPhiMin && phi <= kPhiMax) return std::abs(ref_radius(leg, p) - radius);
  return std::min(norm(p - ref_point(leg, radius, kPhiMin)),
                  norm(p - ref_point(leg, radius, kPhiMax)));
}
// Euclidean distance from p to the boundary of the sector
double ref_boundary_distance(int leg, Vec2 p) {
  return std::min(
      {dist_to_arc(leg, p, kRin), dist_to_arc(leg, p, kRout),
       dist_to_segment(p, ref_point(leg, kRin, kPhiMin), ref_point(leg, kRout, kPhiMin)),
       dist_to_segment(p, ref_point(leg, kRin, kPhiMax), ref_point(leg, kRout, kPhiMax))});
}

// ---- independent reference of the foot path (algorithm.md §2): a support foot moves opposite to
// the body

struct RefPath {
  bool turning = false;
  Vec2 centre;          // O = (0, v/w)
  double rho = 0;       // |p - O|
  double ang_dir = 0;   // -sign(w): counter-clockwise +1
  double line_dir = 0;  // -sign(v) along x
  Vec2 p;
  // the point at arc length s (positive: direction of motion)
  Vec2 at(double s) const {
    if (!turning) return {p.x + line_dir * s, p.y};
    return centre + rotate(p - centre, ang_dir * s / rho);
  }
};
RefPath ref_path(Twist u, Vec2 p) {
  RefPath path;
  path.p = p;
  if (u.w != 0 && std::abs(u.v / u.w) <= 1e6) {
    path.turning = true;
    path.centre = {0, u.v / u.w};
    path.rho = norm(p - path.centre);
    path.ang_dir = u.w > 0 ? -1 : 1;
  } else {
    path.line_dir = u.v > 0 ? -1 : 1;
  }
  return path;
}

// arc length along the path from p, in direction sign, to the first point outside the sector
// (march with a small step, then bisect); the foot p must be inside
double ref_run_length(int leg, const RefPath& path, double sign) {
  const double step = 2e-4;
  double s = 0;
  while (ref_inside(leg, path.at(sign * (s + step)))) {
    s += step;
    if (s > 10.0) return std::numeric_limits<double>::infinity();
  }
  double lo = s, hi = s + step;
  for (int k = 0; k < 80; ++k) {
    const double mid = (lo + hi) / 2;
    (ref_inside(leg, path.at(sign * mid)) ? lo : hi) = mid;
  }
  return lo;
}

Sector sector_of(int leg) {
  return Sector(chariot3().legs[leg]);
}

// ---- hand-derived numbers of FL (hip b = (0.46, 0.20)) used throughout
//
// Reference point c: r = (0.30 + 0.60)/2 = 0.45, phi = (-20 + 60)/2 = 20 deg:
//   c = b + 0.45 (sin 20, cos 20) = (0.46 + 0.153909, 0.20 + 0.422862) = (0.613909, 0.622862).
const double kCOffX = 0.45 * std::sin(20 * kDeg);  // 0.153909, x of c from the hip
const double kD = 0.45 * std::cos(20 * kDeg);      // 0.422862, lateral offset of c from the hip
// Straight motion through c: the line y = c_y, i.e. lateral offset d = kD from the hip.
//  - it meets the outer circle where u^2 + d^2 = 0.6^2: u = +sqrt(0.36 - d^2) = 0.425662
//    (phi = atan(0.4257/0.4229) = 45.2 deg, inside the angle range);
//  - it meets the phi_min = -20 deg edge (direction (sin -20, cos -20)) at u = -d tan 20 =
//  -0.153909,
//    at radius d / cos 20 = 0.45, inside [0.30, 0.60];
//  - it misses the inner circle (d > 0.30) and the phi_max edge within the radius range (the edge
//    at offset d has u = d tan 60 = 0.732 > 0.4257, beyond the outer circle).
//  Stroke L = 0.425662 + 0.153909 = 0.579571 m.
const double kUOuter = std::sqrt(kRout * kRout - kD * kD);  // 0.425662
const double kUMin = -kD * std::tan(20 * kDeg);             // -0.153909
const double kStroke = kUOuter - kUMin;                     // 0.579571

constexpr double kTol = 1e-9;

// ---- Sector

TEST(Sector, ReferencePointsOfAllFourLegsAreMirrorImages) {
  // c of FL is (0.613909, 0.622862) (derivation above); the others by mirroring (algorithm.md §1.2)
  const Vec2 c_fl{0.46 + kCOffX, 0.20 + kD};
  EXPECT_NEAR(c_fl.x, 0.613909, 1e-6);
  EXPECT_NEAR(c_fl.y, 0.622862, 1e-6);
  for (int leg = 0; leg < kChariotLegs; ++leg) {
    SCOPED_TRACE(kChariotLegNames[leg]);
    const Sector s = sector_of(leg);
    const Vec2 expected = mirror_from_fl(leg, c_fl);
    EXPECT_NEAR(s.reference_point().x, expected.x, kTol);
    EXPECT_NEAR(s.reference_point().y, expected.y, kTol);
    EXPECT_EQ(s.base(), kFrames[leg].base);
    EXPECT_DOUBLE_EQ(s.inner_radius(), kRin);
    EXPECT_DOUBLE_EQ(s.outer_radius(), kRout);
  }
}

TEST(Sector, PointAtFollowsTheAngleConvention) {
  // phi = 0 is lateral outward: FL (0.46, 0.20 + r), FR (0.46, -0.20 - r)
  // phi = 90 deg points to the leg's own end: FL (0.46 + r, 0.20), HL (-0.46 - r, 0.20)
  const double r = 0.5;
  EXPECT_NEAR(sector_of(0).point_at(r, 0).x, 0.46, kTol);
  EXPECT_NEAR(sector_of(0).point_at(r, 0).y, 0.70, kTol);
  EXPECT_NEAR(sector_of(1).point_at(r, 0).y, -0.70, kTol);
  EXPECT_NEAR(sector_of(0).point_at(r, kPi / 2).x, 0.96, kTol);
  EXPECT_NEAR(sector_of(0).point_at(r, kPi / 2).y, 0.20, kTol);
  EXPECT_NEAR(sector_of(2).point_at(r, kPi / 2).x, -0.96, kTol);
  EXPECT_NEAR(sector_of(3).point_at(r, kPi / 2).x, -0.96, kTol);
  EXPECT_NEAR(sector_of(3).point_at(r, 0).y, -0.70, kTol);
  // a grid of (r, phi) on every leg: the mirror image of FL's point
  for (int leg = 0; leg < kChariotLegs; ++leg) {
    const Sector s = sector_of(leg);
    for (double rr : {0.3, 0.41, 0.6}) {
      for (double phi : {-20.0, 0.0, 33.0, 60.0}) {
        const Vec2 expected = mirror_from_fl(leg, ref_point(0, rr, phi * kDeg));
        EXPECT_NEAR(s.point_at(rr, phi * kDeg).x, expected.x, kTol) << kChariotLegNames[leg];
        EXPECT_NEAR(s.point_at(rr, phi * kDeg).y, expected.y, kTol) << kChariotLegNames[leg];
        EXPECT_NEAR(s.angle_of(s.point_at(rr, phi * kDeg)), phi * kDeg, kTol)
            << kChariotLegNames[leg];
      }
    }
  }
}

TEST(Sector, ContainsHandPickedPoints) {
  const Sector fl = sector_of(0);
  // inside: c; just inside each boundary piece
  EXPECT_TRUE(fl.contains({0.46 + kCOffX, 0.20 + kD}));
  EXPECT_TRUE(fl.contains(ref_point(0, 0.301, 20 * kDeg)));
  EXPECT_TRUE(fl.contains(ref_point(0, 0.599, 20 * kDeg)));
  EXPECT_TRUE(fl.contains(ref_point(0, 0.45, -19.9 * kDeg)));
  EXPECT_TRUE(fl.contains(ref_point(0, 0.45, 59.9 * kDeg)));
  // outside: just beyond each boundary piece, the hip itself, behind the hip
  EXPECT_FALSE(fl.contains(ref_point(0, 0.299, 20 * kDeg)));
  EXPECT_FALSE(fl.contains(ref_point(0, 0.601, 20 * kDeg)));
  EXPECT_FALSE(fl.contains(ref_point(0, 0.45, -20.1 * kDeg)));
  EXPECT_FALSE(fl.contains(ref_point(0, 0.45, 60.1 * kDeg)));
  EXPECT_FALSE(fl.contains({0.46, 0.20}));
  EXPECT_FALSE(fl.contains(ref_point(0, 0.45, 200 * kDeg)));
  // corners belong to the closed sector
  EXPECT_TRUE(fl.contains(ref_point(0, 0.3, -20 * kDeg), 1e-12));
  EXPECT_TRUE(fl.contains(ref_point(0, 0.6, 60 * kDeg), 1e-12));
  // the tolerance widens the sector by tol metres
  EXPECT_FALSE(fl.contains(ref_point(0, 0.605, 20 * kDeg), 0.004));
  EXPECT_TRUE(fl.contains(ref_point(0, 0.605, 20 * kDeg), 0.006));
  // FL's reference point is not in FR's sector (the legs do not share ground)
  EXPECT_FALSE(sector_of(1).contains({0.46 + kCOffX, 0.20 + kD}));
}

TEST(Sector, ContainsAgreesWithThePolarDefinitionOnEveryLeg) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> ux(-1.3, 1.3), uy(-1.1, 1.1);
  for (int leg = 0; leg < kChariotLegs; ++leg) {
    const Sector s = sector_of(leg);
    int inside = 0;
    for (int k = 0; k < 20000; ++k) {
      const Vec2 p{ux(rng), uy(rng)};
      if (ref_boundary_distance(leg, p) < 1e-9) continue;  // too close to call
      const bool expected = ref_inside(leg, p);
      inside += expected;
      ASSERT_EQ(s.contains(p), expected)
          << kChariotLegNames[leg] << " at (" << p.x << ", " << p.y << ")";
      // mirror symmetry: leg's answer at the mirror of p equals FL's answer at p
      const Vec2 q = mirror_from_fl(leg, p);
      ASSERT_EQ(s.contains(q), sector_of(0).contains(p)) << kChariotLegNames[leg];
    }
    EXPECT_GT(inside, 100);  // the sample did reach the sector
  }
}

TEST(Sector, DistanceOutsideOfHandPickedPoints) {
  for (int leg = 0; leg < kChariotLegs; ++leg) {
    SCOPED_TRACE(kChariotLegNames[leg]);
    const Sector s = sector_of(leg);
    // inside: 0
    EXPECT_EQ(s.distance_outside(ref_point(leg, 0.45, 20 * kDeg)), 0.0);
    EXPECT_EQ(s.distance_outside(ref_point(leg, 0.59, -19 * kDeg)), 0.0);
    // radially beyond the outer circle, phi = 0: 0.70 - 0.60 = 0.10
    EXPECT_NEAR(s.distance_outside(ref_point(leg, 0.70, 0)), 0.10, kTol);
    // inside the inner circle: 0.30 - 0.20 = 0.10
    EXPECT_NEAR(s.distance_outside(ref_point(leg, 0.20, 10 * kDeg)), 0.10, kTol);
    // phi = 90 deg at r = 0.45: 30 deg past the 60 deg edge, the foot of the perpendicular on the
    // edge is at 0.45 cos 30 = 0.390 (inside [0.3, 0.6]), distance 0.45 sin 30 = 0.225
    EXPECT_NEAR(s.distance_outside(ref_point(leg, 0.45, 90 * kDeg)), 0.225, kTol);
    // phi = -30 deg at r = 0.5: 10 deg past the -20 deg edge, distance 0.5 sin 10 = 0.086824
    EXPECT_NEAR(s.distance_outside(ref_point(leg, 0.5, -30 * kDeg)), 0.5 * std::sin(10 * kDeg),
                kTol);
    // mirror symmetry with FL
    const Vec2 p{0.9, 0.3};
    EXPECT_NEAR(s.distance_outside(mirror_from_fl(leg, p)), sector_of(0).distance_outside(p), kTol);
  }
}

TEST(Sector, DistanceOutsideIsTheEuclideanDistanceBeyondACorner) {
  // "Distance [m] by which p lies outside the sector" (workspace.hpp). Beyond a corner the
  // nearest point of the sector is the corner itself:
  //  - p at r = 0.7, phi = 70 deg; nearest is the corner r = 0.6, phi = 60 deg:
  //    |p - corner| = sqrt(0.7^2 + 0.6^2 - 2 0.7 0.6 cos 10) = 0.150869
  //  - p behind the hip at r = 0.45, phi = 200 deg; nearest are the inner corners r = 0.3 at
  //    phi = -20 deg or 60 deg, both 140 deg away: sqrt(0.45^2 + 0.3^2 - 2 0.45 0.3 cos 140) =
  //    0.706634
  const Sector fl = sector_of(0);
  const double corner = std::sqrt(0.49 + 0.36 - 2 * 0.7 * 0.6 * std::cos(10 * kDeg));
  EXPECT_NEAR(corner, 0.150869, 1e-6);
  EXPECT_NEAR(fl.distance_outside(ref_point(0, 0.7, 70 * kDeg)), corner, 1e-9);
  const double behind = std::sqrt(0.2025 + 0.09 - 2 * 0.45 * 0.3 * std::cos(140 * kDeg));
  EXPECT_NEAR(behind, 0.706634, 1e-6);
  EXPECT_NEAR(fl.distance_outside(ref_point(0, 0.45, 200 * kDeg)), behind, 1e-9);
}

// ---- foot_motion and foot_speed, eq. (1)

// The diameter by hand for Chariot III (80 deg between the edges): the chord between the outer
// corners, 2 x 0.6 sin 40 deg = 0.77135 m, beats an inner corner to the far outer corner,
// sqrt(0.3^2 + 0.6^2 - 2 x 0.18 cos 80 deg) = 0.62251 m; and against brute force over points
// sampled on the boundary of random sectors.
TEST(Sector, DiameterIsTheLongestChord) {
  EXPECT_NEAR(sector_of(0).diameter(), 2 * 0.6 * std::sin(40 * kDeg), 1e-12);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int n = 0; n < 200; ++n) {
    LegSpec leg{"L", {0.3, 0.2}, {}, 1, 1};
    leg.workspace.inner_radius = 0.05 + 0.4 * unit(rng);
    leg.workspace.outer_radius = leg.workspace.inner_radius + 0.05 + 0.5 * unit(rng);
    leg.workspace.angle_min = -kPi / 2 + kPi * 0.5 * unit(rng);
    leg.workspace.angle_max = leg.workspace.angle_min + 0.1 + 3.0 * unit(rng);
    const Sector s(leg);
    std::vector<Vec2> pts;
    const SectorSpec& w = leg.workspace;
    for (int k = 0; k <= 400; ++k) {
      const double phi = w.angle_min + (w.angle_max - w.angle_min) * k / 400.0;
      pts.push_back(s.point_at(w.inner_radius, phi));
      pts.push_back(s.point_at(w.outer_radius, phi));
    }
    double best = 0;
    for (const Vec2& a : pts) {
      for (const Vec2& b : pts) best = std::max(best, norm(a - b));
    }
    // the samples fall short of the true extremes by at most the sampling step's sagitta
    EXPECT_GE(s.diameter(), best - 1e-9) << n;
    EXPECT_LE(s.diameter(), best + 1e-4) << n;
  }
}

TEST(FootMotion, DirectionOfTheSupportFootOpposesTheBody) {
  // straight forward: the foot moves along -x
  FootMotion m = foot_motion({0.4, 0});
  EXPECT_TRUE(m.moving);
  EXPECT_FALSE(m.turning);
  EXPECT_EQ(m.line_dir, (Vec2{-1, 0}));
  EXPECT_EQ(foot_motion({-0.4, 0}).line_dir, (Vec2{1, 0}));
  // turning left (w > 0): centre (0, v/w) = (0, 0.6), the foot turns clockwise (-sign w = -1)
  m = foot_motion({0.3, 0.5});
  EXPECT_TRUE(m.turning);
  EXPECT_NEAR(m.centre.x, 0.0, kTol);
  EXPECT_NEAR(m.centre.y, 0.6, kTol);
  EXPECT_EQ(m.angular_dir, -1.0);
  m = foot_motion({0.3, -0.5});
  EXPECT_NEAR(m.centre.y, -0.6, kTol);
  EXPECT_EQ(m.angular_dir, 1.0);
  // spin in place: centre at the body origin
  m = foot_motion({0, -1.0});
  EXPECT_TRUE(m.turning);
  EXPECT_EQ(m.centre, (Vec2{0, 0}));
  // zero twist: no motion
  EXPECT_FALSE(foot_motion({0, 0}).moving);
}

TEST(FootMotion, AVeryLargeTurningRadiusCountsAsStraight) {
  // v/w = 0.3 / 1e-13 = 3e12 m > 1e12 m: straight
  const FootMotion m = foot_motion({0.3, 1e-13});
  EXPECT_TRUE(m.moving);
  EXPECT_FALSE(m.turning);
  EXPECT_EQ(m.line_dir, (Vec2{-1, 0}));
  // 0.3 / 1e-8 = 3e7 m: still a circle (the body turns by it: treating it as straight would put
  // a support foot nanometres off its predicted path within a stroke)
  EXPECT_TRUE(foot_motion({0.3, 1e-8}).turning);
}

TEST(FootSpeed, StraightIsSpeedAndTurningIsRadiusTimesYawRate) {
  const Vec2 c{0.46 + kCOffX, 0.20 + kD};
  EXPECT_DOUBLE_EQ(foot_speed(foot_motion({0.4, 0}), {0.4, 0}, c), 0.4);
  EXPECT_DOUBLE_EQ(foot_speed(foot_motion({-0.25, 0}), {-0.25, 0}, c), 0.25);
  // turning about O = (0, 0.6): rho = |(0.613909, 0.022862)| = 0.614335, speed = 0.5 rho
  const double rho = std::hypot(c.x, c.y - 0.6);
  EXPECT_NEAR(rho, 0.614335, 1e-6);
  EXPECT_NEAR(foot_speed(foot_motion({0.3, 0.5}), {0.3, 0.5}, c), 0.5 * rho, kTol);
  // spin: rho = |c| = 0.874552
  EXPECT_NEAR(foot_speed(foot_motion({0, -1.2}), {0, -1.2}, c), 1.2 * norm(c), kTol);
  EXPECT_NEAR(norm(c), 0.874552, 1e-6);
  // zero twist, and a foot on the turning centre
  EXPECT_EQ(foot_speed(foot_motion({0, 0}), {0, 0}, c), 0.0);
  EXPECT_EQ(foot_speed(foot_motion({0.3, 0.5}), {0.3, 0.5}, {0, 0.6}), 0.0);
}

// ---- instantaneous trajectory, straight motion

TEST(Trajectory, StraightThroughTheReferencePointGivesTheHandDerivedStroke) {
  // derivation at kStroke: enters on the outer circle at u = +0.425662, leaves on the
  // phi_min edge at u = -0.153909 (u measured along x from the hip); L = 0.579571
  EXPECT_NEAR(kStroke, 0.5796, 1e-4);
  const Sector fl = sector_of(0);
  const Vec2 c = fl.reference_point();
  const Trajectory tr = instantaneous_trajectory(fl, foot_motion({0.3, 0}), c);
  EXPECT_TRUE(tr.inside);
  EXPECT_TRUE(tr.bounded);
  EXPECT_NEAR(tr.l_max, kStroke, kTol);
  // c lies at u = +0.153909: l = 0.425662 - 0.153909 = 0.271753
  EXPECT_NEAR(tr.l, kUOuter - kCOffX, kTol);
  EXPECT_NEAR(tr.remaining(), kCOffX - kUMin, kTol);
  EXPECT_NEAR(tr.entry.x, 0.46 + kUOuter, kTol);
  EXPECT_NEAR(tr.entry.y, 0.20 + kD, kTol);
  EXPECT_NEAR(tr.exit.x, 0.46 + kUMin, kTol);
  EXPECT_NEAR(tr.exit.y, 0.20 + kD, kTol);
}

TEST(Trajectory, StraightStrokeIsTheSameOnEveryLegByMirrorSymmetry) {
  // right legs: the mirror about x keeps the x motion, so the same l and l_max at c.
  // hind legs: the mirror about y reverses the motion: forward on HL is backward on FL, where
  // the foot at c has l = u_c - u_min = 0.153909 + 0.153909 = 0.307818.
  const double forward_l = kUOuter - kCOffX, backward_l = kCOffX - kUMin;
  for (int leg = 0; leg < kChariotLegs; ++leg) {
    SCOPED_TRACE(kChariotLegNames[leg]);
    const Sector s = sector_of(leg);
    const Trajectory tr = instantaneous_trajectory(s, foot_motion({0.3, 0}), s.reference_point());
    ASSERT_TRUE(tr.bounded);
    EXPECT_NEAR(tr.l_max, kStroke, kTol);
    EXPECT_NEAR(tr.l, kFrames[leg].end > 0 ? forward_l : backward_l, kTol);
    // the entry is the fore-most point of the line for every leg (the foot moves to -x)
    EXPECT_NEAR(tr.entry.x - tr.exit.x, kStroke, kTol);
    EXPECT_NEAR(tr.entry.y, s.reference_point().y, kTol);
  }
}

TEST(Trajectory, FootPartwayAlongALine) {
  const Sector fl = sector_of(0);
  const FootMotion fwd = foot_motion({0.3, 0});
  // foot at b + (0, 0.35) (phi = 0): outer circle at u = sqrt(0.36 - 0.1225) = 0.487340
  // (phi = 54.3 deg < 60), phi_min edge at u = -0.35 tan 20 = -0.127389 (r = 0.372 in range);
  // l = 0.487340, l_max = 0.614729
  {
    const Trajectory tr = instantaneous_trajectory(fl, fwd, {0.46, 0.55});
    ASSERT_TRUE(tr.bounded);
    const double u_out = std::sqrt(0.36 - 0.35 * 0.35), u_min = -0.35 * std::tan(20 * kDeg);
    EXPECT_NEAR(tr.l, u_out, kTol);
    EXPECT_NEAR(tr.l_max, u_out - u_min, kTol);
    EXPECT_NEAR(tr.l_max, 0.614729, 1e-6);
  }
  // lateral offset 0.20 (foot b + (0.30, 0.20)): on that line the sector is
  // phi <= 60 -> u <= 0.2 tan 60 = 0.346410 (r = 0.4), and r >= 0.3 -> u >= sqrt(0.09 - 0.04)
  // = 0.223607 (phi = 48 deg); the outer circle (u = 0.566) lies beyond the edge.
  // Entry on the phi_max edge, exit on the inner circle: l = 0.046410, l_max = 0.122803
  {
    const Trajectory tr = instantaneous_trajectory(fl, fwd, {0.76, 0.40});
    ASSERT_TRUE(tr.bounded);
    const double u_max = 0.2 * std::tan(60 * kDeg), u_in = std::sqrt(0.05);
    EXPECT_NEAR(tr.l, u_max - 0.30, kTol);
    EXPECT_NEAR(tr.l_max, u_max - u_in, kTol);
    EXPECT_NEAR(tr.entry.x, 0.46 + u_max, kTol);
    EXPECT_NEAR(tr.exit.x, 0.46 + u_in, kTol);
  }
}

TEST(Trajectory, OnlyThePieceOfTheLineThatHoldsTheFootCounts) {
  // lateral offset 0.29 from the hip: the inner circle cuts the line at u = +-sqrt(0.09 - 0.0841)
  // = +-0.076811, so the sector holds two pieces of the line:
  //   u in [-0.29 tan 20, -0.076811] = [-0.105551, -0.076811]   and
  //   u in [0.076811, 0.29 tan 60] = [0.076811, 0.502295]   (outer circle at 0.525262 is beyond).
  const Sector fl = sector_of(0);
  const FootMotion fwd = foot_motion({0.3, 0});
  const double e = 0.29, u_in = std::sqrt(0.09 - e * e);
  const double u_lo = -e * std::tan(20 * kDeg), u_hi = e * std::tan(60 * kDeg);
  // foot at u = -0.09 on the small piece: moving to -x, entry at -0.076811, exit at -0.105551
  Trajectory tr = instantaneous_trajectory(fl, fwd, {0.46 - 0.09, 0.20 + e});
  ASSERT_TRUE(tr.bounded);
  EXPECT_NEAR(tr.l, -u_in + 0.09, kTol);
  EXPECT_NEAR(tr.l_max, -u_in - u_lo, kTol);
  // foot at u = 0.3 on the long piece: entry at 0.502295, exit at 0.076811
  tr = instantaneous_trajectory(fl, fwd, {0.46 + 0.3, 0.20 + e});
  ASSERT_TRUE(tr.bounded);
  EXPECT_NEAR(tr.l, u_hi - 0.3, kTol);
  EXPECT_NEAR(tr.l_max, u_hi - u_in, kTol);
}

TEST(Trajectory, ReversingTheDirectionSwapsEntryAndExit) {
  const Sector fl = sector_of(0);
  const Vec2 c = fl.reference_point();
  const Trajectory f = instantaneous_trajectory(fl, foot_motion({0.3, 0}), c);
  const Trajectory b = instantaneous_trajectory(fl, foot_motion({-0.3, 0}), c);
  ASSERT_TRUE(f.bounded && b.bounded);
  EXPECT_NEAR(b.entry.x, f.exit.x, kTol);
  EXPECT_NEAR(b.entry.y, f.exit.y, kTol);
  EXPECT_NEAR(b.exit.x, f.entry.x, kTol);
  EXPECT_NEAR(b.exit.y, f.entry.y, kTol);
  EXPECT_NEAR(b.l_max, f.l_max, kTol);
  // backward the foot at c has u_c - u_min = 0.307818 behind it
  EXPECT_NEAR(b.l, kCOffX - kUMin, kTol);
  EXPECT_NEAR(b.l + f.l, kStroke, kTol);
  // the same for a turn: reversing (v, w) -> (-v, -w) keeps the circle, reverses the motion
  const Trajectory tf = instantaneous_trajectory(fl, foot_motion({0.3, 0.5}), c);
  const Trajectory tb = instantaneous_trajectory(fl, foot_motion({-0.3, -0.5}), c);
  ASSERT_TRUE(tf.bounded && tb.bounded);
  EXPECT_NEAR(tb.entry.x, tf.exit.x, kTol);
  EXPECT_NEAR(tb.entry.y, tf.exit.y, kTol);
  EXPECT_NEAR(tb.l_max, tf.l_max, kTol);
  EXPECT_NEAR(tb.l, tf.remaining(), kTol);
}

TEST(Trajectory, FootOnTheBoundary) {
  const Sector fl = sector_of(0);
  const FootMotion fwd = foot_motion({0.3, 0});
  // at the exit point (phi_min edge, r = 0.45) moving outward: nothing left, l = l_max = L
  const Vec2 exit = ref_point(0, 0.45, kPhiMin);
  Trajectory tr = instantaneous_trajectory(fl, fwd, exit);
  EXPECT_TRUE(tr.inside);
  EXPECT_TRUE(tr.bounded);
  EXPECT_NEAR(tr.remaining(), 0.0, 1e-9);
  EXPECT_NEAR(tr.l_max, kStroke, 1e-9);
  // at the entry point (outer circle) moving inward: l = 0, l_max = L
  const Vec2 entry{0.46 + kUOuter, 0.20 + kD};
  tr = instantaneous_trajectory(fl, fwd, entry);
  EXPECT_TRUE(tr.inside);
  EXPECT_TRUE(tr.bounded);
  EXPECT_NEAR(tr.l, 0.0, 1e-9);
  EXPECT_NEAR(tr.l_max, kStroke, 1e-9);
  // on the outer circle moving outward (backward motion): remaining 0
  tr = instantaneous_trajectory(fl, foot_motion({-0.3, 0}), entry);
  EXPECT_NEAR(tr.remaining(), 0.0, 1e-9);
  EXPECT_NEAR(tr.l_max, kStroke, 1e-9);
  // on the inner circle at phi = 0, moving along -x: the line is tangent to the inner circle at
  // b + (0, 0.3); on that line the sector holds u in [-0.3 tan 20, 0.3 tan 60] = [-0.109191,
  // 0.519615] (outer circle at sqrt(0.36 - 0.09) = 0.519615 too: the corner). The tangent point
  // splits nothing: l = 0.519615, l_max = 0.628806.
  tr = instantaneous_trajectory(fl, fwd, {0.46, 0.50});
  ASSERT_TRUE(tr.bounded);
  EXPECT_NEAR(tr.l, std::sqrt(0.27), 1e-7);
  EXPECT_NEAR(tr.l_max, std::sqrt(0.27) + 0.3 * std::tan(20 * kDeg), 1e-7);
}

// ---- instantaneous trajectory, turning

// intersections of the circle |x - o| = rho with the circle |x - b| = radius
std::array<Vec2, 2> circle_circle(Vec2 o, double rho, Vec2 b, double radius) {
  const Vec2 ob = b - o;
  const double d = norm(ob);
  const double a = (rho * rho - radius * radius + d * d) / (2 * d);
  const double h = std::sqrt(rho * rho - a * a);
  const Vec2 u = ob * (1 / d), perp{-u.y, u.x};
  return {o + u * a - perp * h, o + u * a + perp * h};
}
// the one of two points whose angle lies in FL's range [-20, 60] deg
Vec2 in_fl_range(const std::array<Vec2, 2>& x) {
  const double a0 = ref_angle(0, x[0]);
  return (a0 >= kPhiMin && a0 <= kPhiMax) ? x[0] : x[1];
}
// counter-clockwise angle from a to b about o, in [0, 2 pi)
double ccw_angle(Vec2 o, Vec2 a, Vec2 b) {
  double t = std::atan2(cross(a - o, b - o), dot(a - o, b - o));
  return t < 0 ? t + 2 * kPi : t;
}

TEST(Trajectory, SpinInPlaceIntersectsTheCircleAboutTheBodyOrigin) {
  // spin to the right (v = 0, w = -0.8): the FL foot at c turns counter-clockwise about the body
  // origin on the circle of radius rho = |c| = 0.874552.
  //  - Entry on the phi_max edge b + t e, e = (sin 60, cos 60): |b + t e| = rho gives
  //    t = -(b.e) + sqrt((b.e)^2 - |b|^2 + rho^2) with b.e = 0.498372, |b|^2 = 0.2516:
  //    t = 0.374334 (in [0.3, 0.6]) -> Q = (0.784183, 0.387167).
  //  - Exit on the outer circle |x - b| = 0.6: of the two intersections, (0.368732, 0.793018)
  //    has phi = -8.8 deg (in range), the other phi = 99 deg.
  //  - l = rho * angle(Q -> c), l_max = rho * angle(Q -> R): 0.292123 and 0.592027.
  const Sector fl = sector_of(0);
  const Vec2 b = fl.base(), c = fl.reference_point();
  const double rho = norm(c);
  const Vec2 e{std::sin(kPhiMax), std::cos(kPhiMax)};
  const double be = dot(b, e);
  const double t = -be + std::sqrt(be * be - squared_norm(b) + rho * rho);
  const Vec2 q = b + e * t;
  const Vec2 r = in_fl_range(circle_circle({0, 0}, rho, b, kRout));
  EXPECT_NEAR(t, 0.374334, 1e-6);
  EXPECT_NEAR(q.x, 0.784183, 1e-6);
  EXPECT_NEAR(q.y, 0.387167, 1e-6);
  EXPECT_NEAR(r.x, 0.368732, 1e-6);
  EXPECT_NEAR(r.y, 0.793018, 1e-6);
  const double l = rho * ccw_angle({0, 0}, q, c), l_max = rho * ccw_angle({0, 0}, q, r);
  EXPECT_NEAR(l, 0.292123, 1e-6);
  EXPECT_NEAR(l_max, 0.592027, 1e-6);

  const Trajectory tr = instantaneous_trajectory(fl, foot_motion({0, -0.8}), c);
  ASSERT_TRUE(tr.bounded);
  EXPECT_NEAR(tr.entry.x, q.x, kTol);
  EXPECT_NEAR(tr.entry.y, q.y, kTol);
  EXPECT_NEAR(tr.exit.x, r.x, kTol);
  EXPECT_NEAR(tr.exit.y, r.y, kTol);
  EXPECT_NEAR(tr.l, l, kTol);
  EXPECT_NEAR(tr.l_max, l_max, kTol);

  // spin to the left: the same arc the other way
  const Trajectory left = instantaneous_trajectory(fl, foot_motion({0, 0.8}), c);
  ASSERT_TRUE(left.bounded);
  EXPECT_NEAR(left.entry.x, r.x, kTol);
  EXPECT_NEAR(left.exit.x, q.x, kTol);
  EXPECT_NEAR(left.l, l_max - l, kTol);
  EXPECT_NEAR(left.l_max, l_max, kTol);
}

TEST(Trajectory, CurveEntersOnTheOuterAndLeavesOnTheInnerCircle) {
  // curve to the left, v = 0.3, w = 0.5: O = (0, 0.6), the foot turns clockwise on the circle
  // through c, rho = |c - O| = 0.614335.
  //  - outer circle: intersections (0.585252, 0.786781) (phi = 12.0 deg) and (-0.104, -0.006)
  //    (phi = -110 deg): the entry is the first.
  //  - inner circle: intersections (0.599456, 0.465616) (phi = 27.7 deg) and (0.216, 0.025)
  //    (phi = -126 deg): the exit is the first.
  //  - clockwise from Q to c and to R: l = 0.166918, l_max = 0.325265.
  const Sector fl = sector_of(0);
  const Vec2 b = fl.base(), c = fl.reference_point(), o{0, 0.6};
  const double rho = norm(c - o);
  const Vec2 q = in_fl_range(circle_circle(o, rho, b, kRout));
  const Vec2 r = in_fl_range(circle_circle(o, rho, b, kRin));
  EXPECT_NEAR(q.x, 0.585252, 1e-6);
  EXPECT_NEAR(q.y, 0.786781, 1e-6);
  EXPECT_NEAR(r.x, 0.599456, 1e-6);
  EXPECT_NEAR(r.y, 0.465616, 1e-6);
  const double l = rho * ccw_angle(o, c, q), l_max = rho * ccw_angle(o, r, q);  // clockwise
  EXPECT_NEAR(l, 0.166918, 1e-6);
  EXPECT_NEAR(l_max, 0.325265, 1e-6);

  const Trajectory tr = instantaneous_trajectory(fl, foot_motion({0.3, 0.5}), c);
  ASSERT_TRUE(tr.bounded);
  EXPECT_NEAR(tr.entry.x, q.x, kTol);
  EXPECT_NEAR(tr.entry.y, q.y, kTol);
  EXPECT_NEAR(tr.exit.x, r.x, kTol);
  EXPECT_NEAR(tr.exit.y, r.y, kTol);
  EXPECT_NEAR(tr.l, l, kTol);
  EXPECT_NEAR(tr.l_max, l_max, kTol);
  // scaling the twist keeps the turning centre, hence the trajectory (algorithm.md §5.1)
  const Trajectory scaled = instantaneous_trajectory(fl, foot_motion({0.09, 0.15}), c);
  EXPECT_NEAR(scaled.l, l, kTol);
  EXPECT_NEAR(scaled.l_max, l_max, kTol);
}

TEST(Trajectory, FootOnTheTurningCentreHasNoLimit) {
  // v = 0.3, w = 0.5: O = (0, 0.6); a foot there does not move (rho = 0)
  const Trajectory tr = instantaneous_trajectory(sector_of(0), foot_motion({0.3, 0.5}), {0, 0.6});
  EXPECT_FALSE(tr.inside);  // the y axis is outside FL's sector (x >= 0.46 - 0.6 sin 20 = 0.255)
  EXPECT_FALSE(tr.bounded);
  EXPECT_EQ(tr.l, 0.0);
}

TEST(Trajectory, ZeroTwistHasNoLimit) {
  const Sector fl = sector_of(0);
  const Vec2 c = fl.reference_point();
  const Trajectory tr = instantaneous_trajectory(fl, foot_motion({0, 0}), c);
  EXPECT_TRUE(tr.inside);
  EXPECT_FALSE(tr.bounded);
  EXPECT_EQ(tr.l, 0.0);
  EXPECT_EQ(tr.l_max, 0.0);
  EXPECT_EQ(tr.entry, c);
  EXPECT_EQ(tr.exit, c);
}

TEST(Trajectory, VeryLargeRadiusMatchesTheStraightStroke) {
  const Sector fl = sector_of(0);
  const Vec2 c = fl.reference_point();
  // radius 3e12 m: treated as straight, exactly the line
  Trajectory tr = instantaneous_trajectory(fl, foot_motion({0.3, 1e-13}), c);
  ASSERT_TRUE(tr.bounded);
  EXPECT_NEAR(tr.l_max, kStroke, kTol);
  EXPECT_NEAR(tr.l, kUOuter - kCOffX, kTol);
  // radius 3e7 m: a circle; the sagitta over the stroke is L^2 / (8 R) ~ 1e-9 m, and where the
  // circle meets the slanted edges moves by about that over the edges' slope: well under 1e-7
  tr = instantaneous_trajectory(fl, foot_motion({0.3, 1e-8}), c);
  ASSERT_TRUE(tr.bounded);
  EXPECT_NEAR(tr.l_max, kStroke, 1e-7);
  EXPECT_NEAR(tr.l, kUOuter - kCOffX, 1e-7);
  // radius 1e5 m: a circle; the sagitta over the stroke is L^2 / (8 R) = 4e-7 m, so l and l_max
  // differ from the line's by well under 1e-5
  tr = instantaneous_trajectory(fl, foot_motion({0.3, 3e-6}), c);
  ASSERT_TRUE(tr.bounded);
  EXPECT_NEAR(tr.l_max, kStroke, 1e-5);
  EXPECT_NEAR(tr.l, kUOuter - kCOffX, 1e-5);
}

TEST(Trajectory, AFootOutsideIsReportedAsNotInside) {
  const Trajectory tr =
      instantaneous_trajectory(sector_of(0), foot_motion({0.3, 0}), ref_point(0, 0.7, 20 * kDeg));
  EXPECT_FALSE(tr.inside);
}

// ---- properties over random feet and twists

struct RandomCase {
  int leg;
  Vec2 p;
  Twist u;
};

RandomCase random_case(std::mt19937& rng) {
  std::uniform_int_distribution<int> leg(0, kChariotLegs - 1), kind(0, 9);
  std::uniform_real_distribution<double> r(kRin, kRout), phi(kPhiMin, kPhiMax), v(-1, 1),
      w(-1.5, 1.5);
  RandomCase rc;
  rc.leg = leg(rng);
  rc.p = ref_point(rc.leg, r(rng), phi(rng));
  const int k = kind(rng);
  rc.u = {v(rng), w(rng)};
  if (k == 0) rc.u.w = 0;  // straight
  if (k == 1) rc.u.v = 0;  // spin in place
  return rc;
}

TEST(TrajectoryProperties, RandomFeetAndTwistsAgreeWithTheBruteForceReference) {
  std::mt19937 rng(20240501);
  const int count = 1500;
  for (int n = 0; n < count; ++n) {
    const RandomCase rc = random_case(rng);
    const Sector s = sector_of(rc.leg);
    const std::string where = std::string(kChariotLegNames[rc.leg]) + " p=(" +
                              std::to_string(rc.p.x) + ", " + std::to_string(rc.p.y) + ") u=(" +
                              std::to_string(rc.u.v) + ", " + std::to_string(rc.u.w) + ")";
    SCOPED_TRACE(where);
    const FootMotion m = foot_motion(rc.u);
    const Trajectory tr = instantaneous_trajectory(s, m, rc.p);
    ASSERT_TRUE(tr.inside);
    // no circle lies wholly inside a sector of Chariot III (every circle about a point of the
    // y axis passes through x <= 0, where no sector is)
    ASSERT_TRUE(tr.bounded);
    EXPECT_GE(tr.l, 0.0);
    EXPECT_LE(tr.l, tr.l_max);

    const RefPath path = ref_path(rc.u, rc.p);
    const double ahead = ref_run_length(rc.leg, path, +1),
                 behind = ref_run_length(rc.leg, path, -1);
    EXPECT_NEAR(tr.remaining(), ahead, 1e-7);
    EXPECT_NEAR(tr.l, behind, 1e-7);

    // entry and exit on the boundary, and just beyond them outside
    EXPECT_LT(s.distance_outside(tr.entry), 1e-9);
    EXPECT_LT(s.distance_outside(tr.exit), 1e-9);
    EXPECT_LT(ref_boundary_distance(rc.leg, tr.entry), 1e-9);
    EXPECT_LT(ref_boundary_distance(rc.leg, tr.exit), 1e-9);
    EXPECT_NEAR(norm(tr.entry - path.at(-behind)), 0.0, 1e-7);
    EXPECT_NEAR(norm(tr.exit - path.at(ahead)), 0.0, 1e-7);
    EXPECT_FALSE(ref_inside(rc.leg, path.at(tr.remaining() + 1e-6)));
    EXPECT_FALSE(ref_inside(rc.leg, path.at(-tr.l - 1e-6)));
    EXPECT_GT(s.distance_outside(path.at(tr.remaining() + 1e-6)), 0.0);
    EXPECT_GT(s.distance_outside(path.at(-tr.l - 1e-6)), 0.0);

    // the world-fixed foot under the rigid motion stays inside until t_m = (l_max - l) / speed
    const double speed = foot_speed(m, rc.u, rc.p);
    ASSERT_GT(speed, 0.0);
    const double t_m = tr.remaining() / speed;
    constexpr double eps = 1e-6;
    for (int k = 0; k <= 20; ++k) {
      const Vec2 x = world_fixed_point_after(rc.p, rc.u, t_m * (1 - eps) * k / 20.0);
      EXPECT_TRUE(s.contains(x, 1e-9)) << "step " << k;
    }
    // and back in time until it was at the entry point
    const Vec2 back = world_fixed_point_after(rc.p, rc.u, -tr.l / speed * (1 - eps));
    EXPECT_TRUE(s.contains(back, 1e-9));
    // at t_m it is at the exit
    const Vec2 at_limit = world_fixed_point_after(rc.p, rc.u, t_m);
    EXPECT_NEAR(norm(at_limit - tr.exit), 0.0, 1e-7);
  }
}

// remaining_way walks forward alone: the brute-force way ahead, as the full trajectory's l_max - l
TEST(RemainingWay, RandomFeetAndTwistsAgreeWithTheBruteForceWayAhead) {
  std::mt19937 rng(20261224);
  for (int n = 0; n < 1500; ++n) {
    const RandomCase rc = random_case(rng);
    const Sector s = sector_of(rc.leg);
    SCOPED_TRACE(std::string(kChariotLegNames[rc.leg]) + " p=(" + std::to_string(rc.p.x) + ", " +
                 std::to_string(rc.p.y) + ") u=(" + std::to_string(rc.u.v) + ", " +
                 std::to_string(rc.u.w) + ")");
    const FootMotion m = foot_motion(rc.u);
    const double way = remaining_way(s, m, rc.p);
    EXPECT_NEAR(way, ref_run_length(rc.leg, ref_path(rc.u, rc.p), +1), 1e-7);
    EXPECT_NEAR(way, instantaneous_trajectory(s, m, rc.p).remaining(), 1e-12);
  }
}

// Straight ahead from the reference point of FL: the way to the phi_min edge by hand, as in
// StraightThroughTheReferencePointGivesTheHandDerivedStroke; outside the sector, 0; at rest, no
// limit.
TEST(RemainingWay, StraightByHandAndTheSpecialCases) {
  const Sector fl = sector_of(0);
  const Vec2 c = fl.reference_point();
  EXPECT_NEAR(remaining_way(fl, foot_motion({0.3, 0}), c), kCOffX - kUMin, kTol);
  EXPECT_EQ(remaining_way(fl, foot_motion({0.3, 0}), {0.0, 0.0}), 0.0);  // the body's centre
  EXPECT_EQ(remaining_way(fl, foot_motion({0.0, 0.0}), c), std::numeric_limits<double>::infinity());
}

TEST(TrajectoryProperties, FeetOnTheBoundaryHaveNothingAheadOrNothingBehind) {
  // a foot on one of the four boundary pieces (not at a corner): moving outward it is at its
  // movable limit (l_max - l = 0), moving inward it is at its entry point (l = 0) (algorithm.md §2)
  std::mt19937 rng(555);
  std::uniform_int_distribution<int> leg_of(0, kChariotLegs - 1), piece_of(0, 3);
  std::uniform_real_distribution<double> r(kRin + 0.01, kRout - 0.01),
      phi(kPhiMin + 1 * kDeg, kPhiMax - 1 * kDeg), v(-1, 1), w(-1.5, 1.5);
  int outward = 0, inward = 0;
  for (int n = 0; n < 2000; ++n) {
    const int leg = leg_of(rng), piece = piece_of(rng);
    Vec2 p;
    if (piece == 0) p = ref_point(leg, kRin, phi(rng));
    if (piece == 1) p = ref_point(leg, kRout, phi(rng));
    if (piece == 2) p = ref_point(leg, r(rng), kPhiMin);
    if (piece == 3) p = ref_point(leg, r(rng), kPhiMax);
    const Twist u{v(rng), n % 5 == 0 ? 0.0 : w(rng)};
    const RefPath path = ref_path(u, p);
    const bool ahead_in = ref_inside(leg, path.at(1e-6)),
               behind_in = ref_inside(leg, path.at(-1e-6));
    if (ahead_in == behind_in) continue;  // tangent to the boundary: neither case
    const Trajectory tr = instantaneous_trajectory(sector_of(leg), foot_motion(u), p);
    SCOPED_TRACE(std::string(kChariotLegNames[leg]) + " piece " + std::to_string(piece) + " p=(" +
                 std::to_string(p.x) + ", " + std::to_string(p.y) + ") u=(" + std::to_string(u.v) +
                 ", " + std::to_string(u.w) + ")");
    ASSERT_TRUE(tr.inside);
    ASSERT_TRUE(tr.bounded);
    if (!ahead_in) {
      ++outward;
      EXPECT_NEAR(tr.remaining(), 0.0, 1e-8);
      EXPECT_NEAR(tr.l, ref_run_length(leg, path, -1), 1e-7);
    } else {
      ++inward;
      EXPECT_NEAR(tr.l, 0.0, 1e-8);
      EXPECT_NEAR(tr.l_max, ref_run_length(leg, path, +1), 1e-7);
    }
  }
  EXPECT_GT(outward, 500);
  EXPECT_GT(inward, 500);
}

TEST(TrajectoryProperties, MirroredFeetHaveTheSameStrokes) {
  // the foot velocity (-v + w p_y, -w p_x) (algorithm.md §2) mirrored about x (p_y -> -p_y) is that
  // of the twist (v, -w); mirrored about y (p_x -> -p_x) that of (-v, -w). With the twist mapped
  // so, the mirrored foot runs along the mirrored path in the same sense: the same l and l_max.
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> r(kRin, kRout), phi(kPhiMin, kPhiMax), v(-1, 1),
      w(-1.5, 1.5);
  const Sector fl = sector_of(0);
  for (int n = 0; n < 300; ++n) {
    const Vec2 p = ref_point(0, r(rng), phi(rng));
    const Twist u{v(rng), w(rng)};
    const Trajectory a = instantaneous_trajectory(fl, foot_motion(u), p);
    for (int leg = 1; leg < kChariotLegs; ++leg) {
      const Twist um{u.v * kFrames[leg].end, u.w * kFrames[leg].lat * kFrames[leg].end};
      const Trajectory b =
          instantaneous_trajectory(sector_of(leg), foot_motion(um), mirror_from_fl(leg, p));
      SCOPED_TRACE(kChariotLegNames[leg]);
      EXPECT_NEAR(b.l_max, a.l_max, 1e-9);
      EXPECT_NEAR(b.l, a.l, 1e-9);
    }
  }
}

// ---- target landing point, algorithm.md §2.1

TEST(TargetLandingPoint, StraightForwardIsTheForeMostPointOnTheLineThroughC) {
  // entry of the line y = c_y for forward motion: (0.46 + 0.425662, 0.622862) = (0.885662, ...)
  for (int leg = 0; leg < kChariotLegs; ++leg) {
    SCOPED_TRACE(kChariotLegNames[leg]);
    const Sector s = sector_of(leg);
    const Vec2 c = s.reference_point();
    const Vec2 xd = target_landing_point(s, foot_motion({0.4, 0}));
    EXPECT_NEAR(xd.y, c.y, kTol);
    // fore legs: the outer circle ahead of the hip; hind legs: the phi_min edge ahead of the hip
    const double expected_x = kFrames[leg].end > 0 ? 0.46 + kUOuter : -0.46 - kUMin;
    EXPECT_NEAR(xd.x, expected_x, kTol);
    EXPECT_LT(ref_boundary_distance(leg, xd), 1e-9);
    EXPECT_TRUE(s.contains(xd, 1e-9));
    // backward motion: the rear-most point of the line
    const Vec2 xb = target_landing_point(s, foot_motion({-0.4, 0}));
    EXPECT_NEAR(xb.y, c.y, kTol);
    EXPECT_NEAR(xb.x, kFrames[leg].end > 0 ? 0.46 + kUMin : -0.46 - kUOuter, kTol);
  }
  EXPECT_NEAR(0.46 + kUOuter, 0.885662, 1e-6);
}

TEST(TargetLandingPoint, ZeroTwistGivesTheReferencePoint) {
  for (int leg = 0; leg < kChariotLegs; ++leg) {
    const Sector s = sector_of(leg);
    EXPECT_EQ(target_landing_point(s, foot_motion({0, 0})), s.reference_point());
  }
}

TEST(TargetLandingPoint, SpinIsTheEntryOnThePhiMaxEdge) {
  // from the spin derivation above: Q = (0.784183, 0.387167) for a right spin
  const Vec2 xd = target_landing_point(sector_of(0), foot_motion({0, -0.8}));
  EXPECT_NEAR(xd.x, 0.784183, 1e-6);
  EXPECT_NEAR(xd.y, 0.387167, 1e-6);
  EXPECT_LT(ref_boundary_distance(0, xd), 1e-9);
}

TEST(TargetLandingPoint, RandomTwistsGiveBoundaryPointsFromWhichTheFootReachesC) {
  // after touchdown at x_d under the same twist, the support foot passes through c (algorithm.md
  // §2.1)
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> v(-1, 1), w(-1.5, 1.5);
  for (int n = 0; n < 400; ++n) {
    const Twist u{v(rng), w(rng)};
    for (int leg = 0; leg < kChariotLegs; ++leg) {
      const Sector s = sector_of(leg);
      const Vec2 c = s.reference_point();
      const Vec2 xd = target_landing_point(s, foot_motion(u));
      EXPECT_LT(ref_boundary_distance(leg, xd), 1e-9);
      // the distance back from c along the reversed path to the first exit is |c - x_d| along
      // the path: go back from c by the reference run length and land on x_d
      const RefPath path = ref_path(u, c);
      const double behind = ref_run_length(leg, path, -1);
      EXPECT_NEAR(norm(path.at(-behind) - xd), 0.0, 1e-7)
          << kChariotLegNames[leg] << " u=(" << u.v << ", " << u.w << ")";
    }
  }
}

// The target walks backward alone (target_landing_point): the same point, to the bit, as the
// entry point of the whole trajectory through c, which walks both ways; c itself where that
// trajectory has no limit. Straight lines, spins in place and turning radii up to kilometres.
TEST(TargetLandingPoint, TheWalkBackwardAloneFindsTheWholeTrajectorysEntry) {
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<double> v(-1, 1), w(-1.5, 1.5), tiny(-1e-3, 1e-3);
  std::uniform_int_distribution<int> kind(0, 4);
  int bounded = 0;
  for (int n = 0; n < 3000; ++n) {
    Twist u{v(rng), w(rng)};
    const int k = kind(rng);
    if (k == 0) u.w = 0;                // straight
    if (k == 1) u.v = 0;                // a spin in place
    if (k == 2) u.w = tiny(rng) * u.v;  // a turning radius of a kilometre or more
    for (int leg = 0; leg < kChariotLegs; ++leg) {
      const Sector s = sector_of(leg);
      const Vec2 c = s.reference_point();
      const FootMotion m = foot_motion(u);
      const Trajectory tr = instantaneous_trajectory(s, m, c);
      bounded += tr.bounded;
      const Vec2 want = tr.bounded ? tr.entry : c;
      const Vec2 got = target_landing_point(s, m);
      EXPECT_EQ(got.x, want.x) << kChariotLegNames[leg] << " u=(" << u.v << ", " << u.w << ")";
      EXPECT_EQ(got.y, want.y) << kChariotLegNames[leg] << " u=(" << u.v << ", " << u.w << ")";
    }
  }
  EXPECT_GT(bounded, 3000);  // most of the cases have an entry point to find
}

// A circle through c tangent to an edge at the inner corner opposite c: two near-duplicate
// crossings lie either side of the point opposite c, the forward and backward walks drop
// different ones, and the backward walk alone would find an entry point where the whole
// trajectory through c finds no limit. The target and the hedged point follow the whole
// trajectory: c, in both senses of motion. (The case was found by a differential test of millions
// of random sectors and twists.)
TEST(TargetLandingPoint, ACircleTangentToAnEdgeAtACornerFollowsTheWholeTrajectory) {
  LegSpec leg;
  leg.base = {-0.25065058859050093, 0.25};
  leg.workspace = {0.3, 0.6, 1.1519173063162575, 2.8340546474521178};
  const Sector s(leg);
  const Vec2 c = s.reference_point();
  for (const double sense : {1.0, -1.0}) {
    const FootMotion m = foot_motion({sense * 0.0074210026841151251, sense * 0.5});
    const Trajectory tr = instantaneous_trajectory(s, m, c);
    const Vec2 want = tr.bounded ? tr.entry : c;
    const Vec2 got = target_landing_point(s, m);
    EXPECT_EQ(got.x, want.x) << sense;
    EXPECT_EQ(got.y, want.y) << sense;
    if (!tr.bounded) {
      EXPECT_EQ(hedged_landing_point(s, m, 0.25), c) << sense;
    }
  }
}

// ---- hedged landing point, algorithm.md §15 rule 3

// The hedged point lies on the path through c, a fraction `hedge` of the way from x_d to c: going
// back from c along the path (the reference path, marched independently) by (1 - hedge) times
// the way from x_d to c lands on it.
TEST(HedgedLandingPoint, AFractionOfTheWayFromTheTargetToCAlongThePath) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> v(-1, 1), w(-1.5, 1.5);
  for (int n = 0; n < 300; ++n) {
    const Twist u{v(rng), n % 5 == 0 ? 0.0 : w(rng)};
    for (int leg = 0; leg < kChariotLegs; ++leg) {
      const Sector s = sector_of(leg);
      const Vec2 c = s.reference_point();
      const RefPath path = ref_path(u, c);
      const double behind = ref_run_length(leg, path, -1);
      for (const double hedge : {0.25, 0.5, 0.9}) {
        const Vec2 h = hedged_landing_point(s, foot_motion(u), hedge);
        EXPECT_NEAR(norm(path.at(-behind * (1 - hedge)) - h), 0.0, 1e-7)
            << kChariotLegNames[leg] << " u=(" << u.v << ", " << u.w << ") hedge " << hedge;
        EXPECT_TRUE(s.contains(h, 1e-9));
      }
      EXPECT_EQ(hedged_landing_point(s, foot_motion(u), 0.0),
                target_landing_point(s, foot_motion(u)));
    }
  }
}

TEST(HedgedLandingPoint, StraightByHandAndTheSpecialCases) {
  // forward at 0.4 m/s, FL: x_d = (0.885662, c_y) (above); a quarter of the way to c along the line
  const Sector s = sector_of(0);
  const Vec2 c = s.reference_point();
  const Vec2 h = hedged_landing_point(s, foot_motion({0.4, 0}), 0.25);
  EXPECT_NEAR(h.x, 0.885662 + 0.25 * (c.x - 0.885662), 1e-6);
  EXPECT_NEAR(h.y, c.y, kTol);
  // no motion: c; the whole way: c
  EXPECT_EQ(hedged_landing_point(s, foot_motion({0, 0}), 0.25), c);
  EXPECT_NEAR(norm(hedged_landing_point(s, foot_motion({0.3, 0.7}), 1.0) - c), 0.0, 1e-9);
  // a turning radius of ten million kilometres: the straight line's point, to a micrometre
  const Vec2 far = hedged_landing_point(s, foot_motion({0.4, 0.4e-10}), 0.25);
  EXPECT_NEAR(norm(far - h), 0.0, 1e-6);
}

}  // namespace
}  // namespace pedgait
