// Leg workspace geometry: the instantaneous foot trajectory, l, l_max and the target landing
// point (algorithm.md §1.2, §2, §2.1; Fig. 4 of the paper).
#pragma once

#include "pedgait/robot.hpp"
#include "pedgait/vec2.hpp"

namespace pedgait {

// An annular sector A_i in the body frame, ready for fast geometric queries.
class Sector {
 public:
  Sector() = default;
  explicit Sector(const LegSpec& leg);

  Vec2 base() const { return base_; }
  double inner_radius() const { return r_in_; }
  double outer_radius() const { return r_out_; }
  // The point at radius r [m] and angle phi [rad] of the sector's own convention.
  Vec2 point_at(double r, double phi) const;
  // Angle phi [rad] of p in the sector's convention (atan2; not used on the real-time path).
  double angle_of(Vec2 p) const;
  // Reference point c_i: radial and angular midpoint.
  Vec2 reference_point() const { return reference_; }
  // True when p lies in the closed sector, within tol [m].
  bool contains(Vec2 p, double tol = 0.0) const;
  // The point of the sector nearest to p in polar terms about the base: the angle clamped to
  // [phi_min, phi_max], then the radius to [r_in, r_out]; p itself when inside.
  Vec2 clamp(Vec2 p) const;
  // Distance [m] by which p lies outside the sector (0 inside).
  double distance_outside(Vec2 p) const;

  // The greatest distance between two points of the sector [m]: the longest straight swing.
  double diameter() const;

  // Unit vectors along the two radial edges (angle_min, angle_max) in the body frame.
  Vec2 edge_min_dir() const { return edge_min_; }
  Vec2 edge_max_dir() const { return edge_max_; }

 private:
  Vec2 base_;
  double r_in_ = 0, r_out_ = 0;
  double lat_ = 1, end_ = 1;
  Vec2 edge_min_, edge_max_;
  // inward normals of the radial edges, so that contains() needs no trigonometry
  Vec2 n_min_, n_max_;
  Vec2 reference_;
  double phi_min_ = 0, phi_max_ = 0;
};

// How a support foot moves in the body frame under a twist (algorithm.md §2).
struct FootMotion {
  bool moving = false;     // false for a zero twist
  bool turning = false;    // circle about centre, else straight line
  Vec2 centre;             // turning centre O = (0, v/w) [m]
  double angular_dir = 0;  // sign of the foot's angular velocity about O (-sign w)
  Vec2 line_dir;           // unit direction of travel when straight: (-sign v, 0)
};

// Direction of foot motion for twist u. A turning radius above 1e12 m counts as straight
// (over a metre of travel such a circle departs from its tangent by less than a picometre).
FootMotion foot_motion(Twist u);

// Foot speed along its trajectory, eq. (1): |v| straight, rho |w| turning [m/s].
double foot_speed(const FootMotion& m, Twist u, Vec2 p);

// The connected part of the foot's path inside the sector, through p (algorithm.md §2).
struct Trajectory {
  bool inside = false;   // p lies in the sector (within tolerance)
  bool bounded = false;  // the path leaves the sector (there is a movable limit)
  double l = 0;          // arc length from the entry point Q to p [m]
  double l_max = 0;      // full length Q..R [m]
  Vec2 entry;            // Q
  Vec2 exit;             // R, the movable limit
  double remaining() const { return l_max - l; }
};

// Instantaneous foot trajectory of a foot at p moving as m inside sector s.
Trajectory instantaneous_trajectory(const Sector& s, const FootMotion& m, Vec2 p);

// The way a foot at p has left to its movable limit, l_max - l of its instantaneous trajectory
// (found walking forward alone, so it may differ from that difference in the last bits, and on a
// circle tangent to an edge at a corner it may find a way where the whole trajectory finds no
// limit): 0 outside the sector, infinity where the foot does not move or its path never leaves it.
double remaining_way(const Sector& s, const FootMotion& m, Vec2 p);

// Target landing point x_d (algorithm.md §2.1): entry point of the trajectory through c_i;
// c_i itself for a zero twist or a path with no entry point.
Vec2 target_landing_point(const Sector& s, const FootMotion& m);

// The target landing point hedged toward c_i (algorithm.md §15, rule 3, and §16, "Slow
// commands"): the point of the trajectory through c_i a fraction `hedge` in [0, 1] of the way
// from its entry point to c_i, along the path (0: target_landing_point, 1: c_i); c_i itself where
// x_d is.
Vec2 hedged_landing_point(const Sector& s, const FootMotion& m, double hedge);

}  // namespace pedgait
