#include "pedgait/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace pedgait {

// ---- sector

Sector::Sector(const LegSpec& leg)
    : base_(leg.base),
      r_in_(leg.workspace.inner_radius),
      r_out_(leg.workspace.outer_radius),
      lat_(leg.lateral_sign),
      end_(leg.end_sign) {
  edge_min_ = point_at(1.0, leg.workspace.angle_min) - base_;
  edge_max_ = point_at(1.0, leg.workspace.angle_max) - base_;
  // a point q (relative to the base) lies on the inner side of an edge when the distance
  // dot(n, q) to the edge's line is >= 0; the normals point into the sector
  const double orient = (cross(edge_min_, edge_max_) >= 0) ? 1.0 : -1.0;
  n_min_ = Vec2{-edge_min_.y, edge_min_.x} * orient;
  n_max_ = Vec2{edge_max_.y, -edge_max_.x} * orient;
  phi_min_ = leg.workspace.angle_min;
  phi_max_ = leg.workspace.angle_max;
  reference_ =
      point_at((r_in_ + r_out_) / 2, (leg.workspace.angle_min + leg.workspace.angle_max) / 2);
}

Vec2 Sector::point_at(double r, double phi) const {
  return base_ + Vec2{end_ * std::sin(phi), lat_ * std::cos(phi)} * r;
}

double Sector::angle_of(Vec2 p) const {
  const Vec2 q = p - base_;
  return std::atan2(q.x * end_, q.y * lat_);
}

bool Sector::contains(Vec2 p, double tol) const {
  const Vec2 q = p - base_;
  const double r2 = squared_norm(q);
  const double lo = std::max(0.0, r_in_ - tol);
  const double hi = r_out_ + tol;
  if (r2 < lo * lo || r2 > hi * hi) return false;
  return dot(n_min_, q) >= -tol && dot(n_max_, q) >= -tol;
}

Vec2 Sector::clamp(Vec2 p) const {
  if (contains(p)) return p;
  const double r = std::clamp(norm(p - base_), r_in_, r_out_);
  return point_at(r, std::clamp(angle_of(p), phi_min_, phi_max_));
}

double Sector::distance_outside(Vec2 p) const {
  if (contains(p)) return 0.0;
  const Vec2 q = p - base_;
  const double r = norm(q);
  // nearest point: on an edge segment, or radially on an arc when p is within the angle range
  double best = std::numeric_limits<double>::infinity();
  for (Vec2 e : {edge_min_, edge_max_}) {
    const double t = std::clamp(dot(q, e), r_in_, r_out_);
    best = std::min(best, norm(q - e * t));
  }
  const double phi = angle_of(p);
  if (phi >= phi_min_ && phi <= phi_max_) {
    best = std::min(best, r > r_out_ ? r - r_out_ : r_in_ - r);
  }
  return best;
}

// ---- foot motion, eq. (1)

FootMotion foot_motion(Twist u) {
  FootMotion m;
  if (u.v == 0 && u.w == 0) return m;
  m.moving = true;
  if (u.w != 0 && std::abs(u.v / u.w) <= 1e6) {
    m.turning = true;
    m.centre = {0.0, u.v / u.w};
    m.angular_dir = u.w > 0 ? -1.0 : 1.0;
  } else {
    m.line_dir = {u.v > 0 ? -1.0 : 1.0, 0.0};
  }
  return m;
}

double foot_speed(const FootMotion& m, Twist u, Vec2 p) {
  if (!m.moving) return 0.0;
  if (!m.turning) return std::abs(u.v);
  return std::abs(u.w) * norm(p - m.centre);
}

namespace {

constexpr double kOnFoot = 1e-9;  // crossings closer than this to the foot are "at the foot" [m]
constexpr double kSameCrossing = 1e-10;  // crossings closer than this are one [m]
constexpr double kInsideTol = 1e-9;      // a foot this close to the sector counts as inside [m]

// Crossings of the path with the sector's boundary, as arc lengths from the foot, forward.
struct Crossings {
  std::array<double, 8> s{};
  int n = 0;
  void add(double x) { s[n++] = x; }
};

// The path of a foot: a circle about the turning centre or a line, parametrised by arc length
// s from the foot in the direction of motion. On a circle of radius rho, with e the unit vector
// from the centre to the foot and t the unit tangent of motion, the point at angle th = s/rho is
//   x(th) = p + rho sin(th) t - 2 rho sin^2(th/2) e,
// which stays exact for turning radii of kilometres (no large centre coordinates cancel).
struct Path {
  const FootMotion& m;
  Vec2 p;             // the foot (arc length 0)
  Vec2 e, t;          // radial and tangent unit vectors at the foot (turning)
  double rho = 0;     // radius (turning)
  double period = 0;  // 2 pi rho (turning)

  Path(const FootMotion& motion, Vec2 foot) : m(motion), p(foot) {
    if (m.turning) {
      const Vec2 rel = p - m.centre;
      rho = norm(rel);
      if (rho > 0) {
        e = rel * (1.0 / rho);
        t = Vec2{-e.y, e.x} * m.angular_dir;
      }
      period = 2 * std::numbers::pi * rho;
    }
  }
  Vec2 at(double s) const {
    if (!m.turning) return p + m.line_dir * s;
    const double th = s / rho, half = std::sin(th / 2);
    return p + t * (rho * std::sin(th)) - e * (2 * rho * half * half);
  }
};

// at most eight values: insertion sort
void insertion_sort(std::array<double, 8>& a, int n) {
  for (int k = 1; k < n; ++k) {
    const double x = a[k];
    int j = k;
    for (; j > 0 && a[j - 1] > x; --j) a[j] = a[j - 1];
    a[j] = x;
  }
}

bool on_arc(const Sector& s, Vec2 x) {
  return s.contains(x, 1e-9);
}

// real roots of a2 x^2 + a1 x + a0 = 0, computed without cancellation; a root at infinity
// (a2 = 0) is returned as +inf
int solve_quadratic(double a2, double a1, double a0, double roots[2]) {
  const double disc = a1 * a1 - 4 * a2 * a0;
  if (disc < 0) return 0;
  const double q = -0.5 * (a1 + std::copysign(std::sqrt(disc), a1));
  if (q == 0) {
    roots[0] = 0;  // a1 = a0 = 0 (with disc = 0): the double root 0
    return a2 != 0 ? 1 : 0;
  }
  roots[0] = a2 != 0 ? q / a2 : std::numeric_limits<double>::infinity();
  roots[1] = a0 / q;
  return 2;
}

// turning: the circle condition written in tau = tan(th/2) (see Path), a quadratic with
// coefficients of the size of the workspace whatever the radius; returns the arc lengths
template <class Accept>
void circle_crossings(const Path& path, double a2, double a1, double a0, Accept&& accept) {
  double roots[2];
  const int n = solve_quadratic(a2, a1, a0, roots);
  for (int k = 0; k < n; ++k) accept(path.rho * 2 * std::atan(roots[k]));
}

// crossings of the path with the circle |x - b| = radius
void cross_circle(const Sector& sec, const Path& path, double radius, Crossings& out) {
  const Vec2 q = path.p - sec.base();
  const double c0 = squared_norm(q) - radius * radius;
  if (!path.m.turning) {
    const double qd = dot(q, path.m.line_dir);
    double roots[2];
    const int n = solve_quadratic(1.0, 2 * qd, c0, roots);
    for (int k = 0; k < n; ++k) {
      if (on_arc(sec, path.at(roots[k]))) out.add(roots[k]);
    }
    return;
  }
  // |q + rho sin(th) t - rho (1 - cos th) e|^2 = radius^2 gives
  // qt sin th + (rho - qe)(1 - cos th) + c0 / (2 rho) = 0
  const double rho = path.rho;
  const double qt = dot(q, path.t), qe = dot(q, path.e);
  const double k = c0 / (2 * rho);
  circle_crossings(path, 2 * (rho - qe) + k, 2 * qt, k, [&](double s) {
    if (on_arc(sec, path.at(s))) out.add(s);
  });
}

// crossings of the path with a radial edge b + t e, t in [r_in, r_out]
void cross_edge(const Sector& sec, const Path& path, Vec2 e, Crossings& out) {
  const Vec2 b = sec.base();
  const double lo = sec.inner_radius() - 1e-9, hi = sec.outer_radius() + 1e-9;
  const auto accept = [&](double s) {
    const double t = dot(path.at(s) - b, e);
    if (t >= lo && t <= hi) out.add(s);
  };
  if (!path.m.turning) {
    const Vec2 d = path.m.line_dir;
    const double den = cross(d, e);
    if (den != 0) accept(cross(b - path.p, e) / den);
    return;
  }
  // cross(e, x - b) = 0 on the circle: n0 + rho sin th n1 - rho (1 - cos th) n2 = 0
  const Vec2 q = path.p - b;
  const double n0 = cross(e, q) / path.rho, n1 = cross(e, path.t), n2 = cross(e, path.e);
  circle_crossings(path, n0 - 2 * n2, 2 * n1, n0, accept);
}

}  // namespace

Trajectory instantaneous_trajectory(const Sector& sec, const FootMotion& m, Vec2 p) {
  Trajectory tr;
  tr.inside = sec.contains(p, kInsideTol);
  tr.entry = tr.exit = p;
  if (!m.moving) return tr;
  const Path path(m, p);
  if (m.turning && path.rho == 0) return tr;  // a foot on the turning centre does not move

  // all crossings with the four boundary pieces
  Crossings c;
  cross_circle(sec, path, sec.inner_radius(), c);
  cross_circle(sec, path, sec.outer_radius(), c);
  cross_edge(sec, path, sec.edge_min_dir(), c);
  cross_edge(sec, path, sec.edge_max_dir(), c);

  // forward and backward distances to the crossings, without those at the foot itself
  std::array<double, 8> fwd{}, bwd{};
  int nf = 0, nb = 0;
  for (int k = 0; k < c.n; ++k) {
    const double s = c.s[k];
    if (m.turning) {
      // s lies in [-period/2, period/2]: forward and backward distances around the circle
      if (s > kOnFoot) {
        fwd[nf++] = s;
        bwd[nb++] = path.period - s;
      } else if (s < -kOnFoot) {
        fwd[nf++] = path.period + s;
        bwd[nb++] = -s;
      }
    } else if (s > kOnFoot) {
      fwd[nf++] = s;
    } else if (s < -kOnFoot) {
      bwd[nb++] = -s;
    }
  }
  insertion_sort(fwd, nf);
  insertion_sort(bwd, nb);
  const auto dedupe = [](std::array<double, 8>& a, int& n) {
    int w = 0;
    for (int k = 0; k < n; ++k) {
      if (w == 0 || a[k] - a[w - 1] > kSameCrossing) a[w++] = a[k];
    }
    n = w;
  };
  dedupe(fwd, nf);
  dedupe(bwd, nb);

  // walk the intervals between crossings until the first one that lies outside
  const double end = m.turning ? path.period : 0.0;
  const auto walk = [&](const std::array<double, 8>& a, int n, double dir, bool& closed) {
    double prev = 0;
    for (int k = 0; k <= n; ++k) {
      const double next = k < n ? a[k] : (m.turning ? end : prev + 1.0);
      if (!sec.contains(path.at(dir * (prev + next) / 2))) {
        closed = true;
        return prev;
      }
      if (k == n) break;
      prev = next;
    }
    closed = !m.turning;
    return prev;
  };
  bool closed_fwd = false, closed_bwd = false;
  const double to_exit = walk(fwd, nf, +1.0, closed_fwd);
  const double from_entry = walk(bwd, nb, -1.0, closed_bwd);
  if (!closed_fwd || !closed_bwd) {
    // the whole circle lies inside: no movable limit (spec §2, special cases)
    tr.bounded = false;
    tr.l = 0;
    tr.l_max = m.turning ? path.period : 0.0;
    return tr;
  }
  tr.bounded = true;
  tr.l = from_entry;
  tr.l_max = from_entry + to_exit;
  tr.entry = path.at(-from_entry);
  tr.exit = path.at(to_exit);
  return tr;
}

Vec2 target_landing_point(const Sector& s, const FootMotion& m) {
  const Vec2 c = s.reference_point();
  if (!m.moving) return c;
  const Trajectory tr = instantaneous_trajectory(s, m, c);
  return tr.bounded ? tr.entry : c;
}

}  // namespace pedgait
