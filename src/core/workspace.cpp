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
    best = std::min(best, std::max({0.0, r - r_out_, r_in_ - r}));
  }
  return best;
}

// The farthest pairs lie on the convex hull: the outer arc and the two inner corners. Two points
// of the outer arc are at most 2 r_out sin(dphi/2) apart (2 r_out once the arc spans half a
// turn); an inner corner is farthest from the outer arc's far end, by the law of cosines.
double Sector::diameter() const {
  const double span = std::abs(phi_max_ - phi_min_);
  if (span >= std::numbers::pi) return 2 * r_out_;
  const double arc = 2 * r_out_ * std::sin(span / 2);
  const double corner = std::sqrt(
      std::max(0.0, r_in_ * r_in_ + r_out_ * r_out_ - 2 * r_in_ * r_out_ * std::cos(span)));
  return std::max(arc, corner);
}

// ---- foot motion, eq. (1)

FootMotion foot_motion(Twist u) {
  FootMotion m;
  if (u.v == 0 && u.w == 0) return m;
  m.moving = true;
  if (u.w != 0 && std::abs(u.v / u.w) <= 1e12) {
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

// Crossings of the path with the sector's boundary: the path parameter of each (arc length from
// the foot forward on a line, tau on a circle) and its point, computed once.
// (Plain doubles, left uninitialised until set: the arrays of them are on the hot path.)
struct Crossing {
  double u;
  double px, py;
  Vec2 x() const { return {px, py}; }
};
struct Crossings {
  std::array<Crossing, 8> c;
  int n = 0;
  void add(double u, Vec2 x) { c[n++] = {u, x.x, x.y}; }
};

// The path of a foot: a circle about the turning centre or a line. Points are found by a
// parameter u: the arc length on a line, tau = tan(th/2) on a circle (th = s / rho the angle
// travelled, -pi < th <= pi). With e the unit vector from the centre to the foot and t the unit
// tangent of motion,
//   x(tau) = p + rho sin(th) t - rho (1 - cos th) e,
//   sin th = 2 tau / (1 + tau^2), 1 - cos th = 2 tau^2 / (1 + tau^2),
// which needs no trigonometry and stays exact for turning radii of kilometres (no large centre
// coordinates cancel). tau = +-inf is the point opposite the foot.
struct Path {
  const FootMotion& m;
  Vec2 p;          // the foot (u = 0)
  Vec2 e, t;       // radial and tangent unit vectors at the foot (turning)
  double rho = 0;  // radius (turning)

  Path(const FootMotion& motion, Vec2 foot) : m(motion), p(foot) {
    if (m.turning) {
      const Vec2 rel = p - m.centre;
      rho = std::sqrt(squared_norm(rel));
      if (rho > 0) {
        e = rel * (1.0 / rho);
        t = Vec2{-e.y, e.x} * m.angular_dir;
      }
    }
  }
  Vec2 point(double u) const {
    if (!m.turning) return p + m.line_dir * u;
    if (std::isinf(u)) return p - e * (2 * rho);
    const double k = 2 * rho / (1 + u * u);
    return p + t * (k * u) - e * (k * u * u);
  }
  // arc length from the foot to u, forward (dir > 0) or backward (dir < 0)
  double length(double u, double dir) const {
    if (!m.turning) return std::abs(u);
    const double th = 2 * std::atan(u);
    const double away = dir * th;  // angle in the walking direction
    return rho * (away >= 0 ? away : 2 * std::numbers::pi + away);
  }
  // a parameter strictly inside the arc walked from a to b in direction dir (+1: increasing u)
  double between(double a, double b, double dir) const {
    if (!m.turning) return 0.5 * (a + b);
    const bool wraps = dir > 0 ? !(a < b) : !(b < a);
    return wraps ? std::numeric_limits<double>::infinity() : 0.5 * (a + b);
  }
};

// at most eight crossings: insertion sort by parameter, ascending (equal parameters have equal
// points, so their order does not matter)
void insertion_sort(std::array<Crossing, 8>& a, int n) {
  for (int k = 1; k < n; ++k) {
    const Crossing x = a[k];
    int j = k;
    for (; j > 0 && a[j - 1].u > x.u; --j) a[j] = a[j - 1];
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

// crossings of the path with the circle |x - b| = radius, as path parameters
void cross_circle(const Sector& sec, const Path& path, double radius, Crossings& out) {
  const Vec2 q = path.p - sec.base();
  const double c0 = squared_norm(q) - radius * radius;
  double roots[2];
  int n;
  if (!path.m.turning) {
    n = solve_quadratic(1.0, 2 * dot(q, path.m.line_dir), c0, roots);
  } else {
    // |q + rho sin(th) t - rho (1 - cos th) e|^2 = radius^2 gives
    // qt sin th + (rho - qe)(1 - cos th) + c0 / (2 rho) = 0, a quadratic in tau
    const double rho = path.rho, k = c0 / (2 * rho);
    n = solve_quadratic(2 * (rho - dot(q, path.e)) + k, 2 * dot(q, path.t), k, roots);
  }
  for (int j = 0; j < n; ++j) {
    const Vec2 x = path.point(roots[j]);
    if (on_arc(sec, x)) out.add(roots[j], x);
  }
}

// crossings of the path with a radial edge b + t e, t in [r_in, r_out]
void cross_edge(const Sector& sec, const Path& path, Vec2 e, Crossings& out) {
  const Vec2 b = sec.base();
  const double lo = sec.inner_radius() - 1e-9, hi = sec.outer_radius() + 1e-9;
  const Vec2 q = path.p - b;
  double roots[2];
  int n = 0;
  if (!path.m.turning) {
    const double den = cross(path.m.line_dir, e);
    if (den != 0) roots[n++] = cross(-q, e) / den;
  } else {
    // cross(e, x - b) = 0 on the circle: n0 + rho sin th n1 - rho (1 - cos th) n2 = 0
    const double n0 = cross(e, q) / path.rho, n1 = cross(e, path.t), n2 = cross(e, path.e);
    n = solve_quadratic(n0 - 2 * n2, 2 * n1, n0, roots);
  }
  for (int j = 0; j < n; ++j) {
    const Vec2 x = path.point(roots[j]);
    const double t = dot(x - b, e);
    if (t >= lo && t <= hi) out.add(roots[j], x);
  }
}

// every crossing of the path with the four boundary pieces
void gather_crossings(const Sector& sec, const Path& path, Crossings& c) {
  cross_circle(sec, path, sec.inner_radius(), c);
  cross_circle(sec, path, sec.outer_radius(), c);
  cross_edge(sec, path, sec.edge_min_dir(), c);
  cross_edge(sec, path, sec.edge_max_dir(), c);
}

// The crossings met walking forward and backward from the foot, leaving out those at the foot
// itself (on a circle forward is tau rising to +inf, then from -inf to 0); crossings at one point
// (a corner) count once, so that no interval is empty. Only the walks asked for are ordered.
struct Walks {
  std::array<Crossing, 8> fwd, bwd;
  int nf = 0, nb = 0;
};
template <bool forward, bool backward>
void order_crossings(const Crossings& c, const Path& path, Walks& w) {
  const bool turning = path.m.turning;
  const double at_foot = turning ? kOnFoot / (2 * path.rho) : kOnFoot;
  std::array<Crossing, 8> pos, neg;
  int np = 0, nn = 0;
  for (int k = 0; k < c.n; ++k) {
    if (c.c[k].u > at_foot) pos[np++] = c.c[k];
    if (c.c[k].u < -at_foot) neg[nn++] = c.c[k];
  }
  insertion_sort(pos, np);
  insertion_sort(neg, nn);
  const auto push = [&](std::array<Crossing, 8>& a, int& n, const Crossing& x) {
    if (n > 0 && squared_norm(x.x() - a[n - 1].x()) <= kSameCrossing * kSameCrossing) return;
    a[n++] = x;
  };
  if constexpr (forward) {
    for (int k = 0; k < np; ++k) push(w.fwd, w.nf, pos[k]);
    if (turning) {
      for (int k = 0; k < nn; ++k) push(w.fwd, w.nf, neg[k]);
    }
  }
  if constexpr (backward) {
    for (int k = nn - 1; k >= 0; --k) push(w.bwd, w.nb, neg[k]);
    if (turning) {
      for (int k = np - 1; k >= 0; --k) push(w.bwd, w.nb, pos[k]);
    }
  }
}

// Walks the intervals between crossings until the first one that lies outside; `at` is the index
// of the crossing that ends the way (-1: the foot itself). False when the walk comes back to the
// foot on a circle without leaving the sector.
bool walk(const Sector& sec, const Path& path, const std::array<Crossing, 8>& a, int n, double dir,
          int& at) {
  double prev = 0;
  for (int k = 0; k <= n; ++k) {
    // after the last crossing: back to the foot on a circle, on to infinity on a line
    const double next = k < n ? a[k].u : (path.m.turning ? 0.0 : prev + dir);
    if (!sec.contains(path.point(path.between(prev, next, dir)))) {
      at = k - 1;
      return true;
    }
    prev = next;
  }
  return !path.m.turning;
}

// The ends of the way through the foot (algorithm.md §2): the entry point Q and the exit R, the
// movable limit, each with its path parameter (0: the way ends at the foot itself); set only for
// the ends asked for (walk_ends).
struct Ends {
  double u_entry, u_exit;
  Vec2 entry, exit;
};

// The way through a moving foot (rho > 0 on a circle) from its crossings with the sector's edges
// and circles, walking from the foot backward to the entry and forward to the exit: false where it
// has no movable limit. Only the ends asked for are set, and only the walks they need are ordered
// and walked. On a line every walk leaves the sector (it runs on to infinity). On a circle the
// forward walk decides, for the entry too, whether the path leaves it: the two walks can disagree
// where near-duplicate crossings lie either side of the point opposite the foot (a circle tangent
// to an edge at a corner), as they are dropped in the order of each walk. So the entry alone
// (entry_of) is the whole trajectory's to the bit, and the exit alone (remaining_way), walking
// forward only, may find a way where the whole trajectory finds no limit.
template <bool with_entry, bool with_exit>
bool walk_ends(const Sector& sec, const Path& path, Ends& ends) {
  static_assert(with_entry || with_exit);
  const bool forward = with_exit || path.m.turning;
  Crossings c;
  gather_crossings(sec, path, c);
  Walks w;
  if (forward) {
    order_crossings<true, with_entry>(c, path, w);
  } else {
    order_crossings<false, with_entry>(c, path, w);
  }
  int k_entry = -1, k_exit = -1;
  if (with_entry && !walk(sec, path, w.bwd, w.nb, -1.0, k_entry)) return false;
  if (forward && !walk(sec, path, w.fwd, w.nf, +1.0, k_exit)) return false;
  if constexpr (with_entry) {
    ends.u_entry = k_entry < 0 ? 0.0 : w.bwd[k_entry].u;
    ends.entry = k_entry < 0 ? path.point(0.0) : w.bwd[k_entry].x();
  }
  if constexpr (with_exit) {
    ends.u_exit = k_exit < 0 ? 0.0 : w.fwd[k_exit].u;
    ends.exit = k_exit < 0 ? path.point(0.0) : w.fwd[k_exit].x();
  }
  return true;
}

}  // namespace

Trajectory instantaneous_trajectory(const Sector& sec, const FootMotion& m, Vec2 p) {
  Trajectory tr;
  tr.inside = sec.contains(p, kInsideTol);
  tr.entry = tr.exit = p;
  if (!m.moving) return tr;
  const Path path(m, p);
  if (m.turning && path.rho == 0) return tr;  // a foot on the turning centre does not move

  Ends ends;
  if (!walk_ends<true, true>(sec, path, ends)) {
    // the whole circle lies inside: no movable limit (algorithm.md §2, special cases)
    tr.bounded = false;
    tr.l = 0;
    tr.l_max = m.turning ? 2 * std::numbers::pi * path.rho : 0.0;
    return tr;
  }
  // a way ended by the foot itself (parameter 0) has length 0 and ends at the foot
  tr.bounded = true;
  tr.l = ends.u_entry == 0 ? 0.0 : path.length(ends.u_entry, -1.0);
  tr.l_max = tr.l + (ends.u_exit == 0 ? 0.0 : path.length(ends.u_exit, +1.0));
  tr.entry = ends.entry;
  tr.exit = ends.exit;
  return tr;
}

// The walk forward alone: the way is bounded when the forward walk leaves the sector (a line
// always leaves). On a circle the backward walk leaves it too, but where near-duplicate crossings
// lie either side of the point opposite the foot (a circle tangent to an edge at a corner; see
// walk_ends) the whole trajectory may find no limit where this finds a way.
double remaining_way(const Sector& sec, const FootMotion& m, Vec2 p) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!sec.contains(p, kInsideTol)) return 0.0;
  if (!m.moving) return kInf;  // as a trajectory with no movable limit
  const Path path(m, p);
  if (m.turning && path.rho == 0) return kInf;
  Ends ends;
  if (!walk_ends<false, true>(sec, path, ends)) return kInf;
  return ends.u_exit == 0 ? 0.0 : path.length(ends.u_exit, +1.0);
}

namespace {

// The entry point Q of a moving foot at p and, with `l`, the way from Q to p, by the same
// operations as instantaneous_trajectory (walk_ends, the exit R and l_max left out); false where
// that trajectory has no movable limit. On a circle the forward walk still decides whether the
// path leaves the sector (walk_ends).
bool entry_of(const Sector& sec, const FootMotion& m, Vec2 p, Vec2& entry, double* l) {
  const Path path(m, p);
  if (m.turning && path.rho == 0) return false;
  Ends ends;
  if (!walk_ends<true, false>(sec, path, ends)) return false;
  if (l != nullptr) *l = ends.u_entry == 0 ? 0.0 : path.length(ends.u_entry, -1.0);
  entry = ends.entry;
  return true;
}

}  // namespace

Vec2 target_landing_point(const Sector& s, const FootMotion& m) {
  const Vec2 c = s.reference_point();
  if (!m.moving) return c;
  Vec2 entry;
  return entry_of(s, m, c, entry, nullptr) ? entry : c;
}

Vec2 hedged_landing_point(const Sector& s, const FootMotion& m, double hedge) {
  const Vec2 c = s.reference_point();
  if (!m.moving || hedge >= 1) return c;  // the whole way: c_i itself, not its rounding
  Vec2 entry;
  double l = 0;
  if (!entry_of(s, m, c, entry, &l)) return c;
  // the way from the entry point Q toward c_i is the way the foot walks: forward along the line,
  // or about the turning centre in the foot's sense of rotation
  const double way = hedge * l;
  if (!m.turning) return entry + m.line_dir * way;
  // Q turned by th about the centre O, as Q + (cos th - 1) q + sin th perp(q) with q = Q - O and
  // cos th - 1 = -2 sin^2(th / 2): no large centre coordinates cancel for turning radii of
  // kilometres
  const Vec2 q = entry - m.centre;
  const double rho = norm(q);
  if (rho == 0) return c;
  const double th = m.angular_dir * way / rho;
  const double h = std::sin(th / 2);
  return entry + q * (-2 * h * h) + Vec2{-q.y, q.x} * std::sin(th);
}

}  // namespace pedgait
