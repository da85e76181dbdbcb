#include "pedgait/workspace.hpp"

#include <algorithm>
#include <cmath>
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
  const Vec2 q = p - base_;
  const double r = norm(q);
  return std::max({0.0, r - r_out_, r_in_ - r, -dot(n_min_, q), -dot(n_max_, q)});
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

// The path of a foot: a circle about the turning centre or a line, parametrised by arc length.
struct Path {
  const FootMotion& m;
  Vec2 p;             // the foot (arc length 0)
  Vec2 rel;           // p - centre (turning)
  double rho = 0;     // radius (turning)
  double period = 0;  // 2 pi rho (turning)

  Path(const FootMotion& motion, Vec2 foot) : m(motion), p(foot) {
    if (m.turning) {
      rel = p - m.centre;
      rho = norm(rel);
      period = 2 * std::numbers::pi * rho;
    }
  }
  Vec2 at(double s) const {
    if (!m.turning) return p + m.line_dir * s;
    return m.centre + rotate(rel, m.angular_dir * s / rho);
  }
  // forward arc length from the foot to the point x on the path
  double arc_to(Vec2 x) const {
    if (!m.turning) return dot(x - p, m.line_dir);
    const Vec2 q = x - m.centre;
    double th = std::atan2(cross(rel, q), dot(rel, q)) * m.angular_dir;
    if (th < 0) th += 2 * std::numbers::pi;
    return th * rho;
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

// crossings of the path with the circle |x - b| = radius
void cross_circle(const Sector& sec, const Path& path, double radius, Crossings& out) {
  const Vec2 b = sec.base();
  if (!path.m.turning) {
    const Vec2 q = path.p - b;
    const double qd = dot(q, path.m.line_dir);
    const double disc = qd * qd - squared_norm(q) + radius * radius;
    if (disc < 0) return;
    const double root = std::sqrt(disc);
    for (double s : {-qd - root, -qd + root}) {
      if (on_arc(sec, path.p + path.m.line_dir * s)) out.add(s);
    }
    return;
  }
  const Vec2 o = path.m.centre;
  const Vec2 ob = b - o;
  const double d = norm(ob);
  const double rho = path.rho;
  if (d == 0 || d > rho + radius || d < std::abs(rho - radius)) return;
  const double a = (rho * rho - radius * radius + d * d) / (2 * d);
  const double h = std::sqrt(std::max(0.0, rho * rho - a * a));
  const Vec2 u = ob * (1.0 / d);
  const Vec2 perp{-u.y, u.x};
  for (double sign : {-1.0, 1.0}) {
    const Vec2 x = o + u * a + perp * (sign * h);
    if (on_arc(sec, x)) out.add(path.arc_to(x));
  }
}

// crossings of the path with a radial edge b + t e, t in [r_in, r_out]
void cross_edge(const Sector& sec, const Path& path, Vec2 e, Crossings& out) {
  const Vec2 b = sec.base();
  const double lo = sec.inner_radius() - 1e-9, hi = sec.outer_radius() + 1e-9;
  if (!path.m.turning) {
    const Vec2 d = path.m.line_dir;
    const double den = cross(d, e);
    if (den == 0) return;
    const double s = cross(b - path.p, e) / den;
    const double t = dot(path.p + d * s - b, e);
    if (t >= lo && t <= hi) out.add(s);
    return;
  }
  const Vec2 bo = b - path.m.centre;
  const double be = dot(e, bo);
  const double disc = be * be - squared_norm(bo) + path.rho * path.rho;
  if (disc < 0) return;
  const double root = std::sqrt(disc);
  for (double t : {-be - root, -be + root}) {
    if (t >= lo && t <= hi) out.add(path.arc_to(b + e * t));
  }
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
      if (s > kOnFoot && s < path.period - kOnFoot) {
        fwd[nf++] = s;
        bwd[nb++] = path.period - s;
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
