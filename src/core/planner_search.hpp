// Small algorithms the planner's limiters share (planner_limiter.cpp, planner_outlook.cpp,
// planner_free.cpp): the order of the groups by a key, the worst slack of a chain, and the largest
// feasible scale of a chain.
#pragma once

#include "pedgait/robot.hpp"

namespace pedgait::detail {

// Inserts group g with key k into the first n entries of order (kept sorted by key); equal keys
// keep their order of insertion, so that the order is deterministic.
inline void insert_in_order(LegArray<double>& key, LegArray<int>& order, int n, double k,
                            int g) noexcept {
  int j = n;
  while (j > 0 && key[j - 1] > k) {
    key[j] = key[j - 1];
    order[j] = order[j - 1];
    --j;
  }
  key[j] = k;
  order[j] = g;
}

// Keeps the smallest slack of a chain and the leg that has it.
inline void keep_worst(double slack, int leg, double& worst, int* failing) noexcept {
  if (slack < worst) {
    worst = slack;
    if (failing) *failing = leg;
  }
}

// The largest scale in [lo, hi] at which slack(s) >= 0, for a slack that falls as s rises, given
// slack(lo) = g_lo >= 0 and slack(hi) = g_hi < 0: a bracketed root search (Illinois variant of
// regula falsi) that keeps the feasible end, to a width of tol.
template <class Slack>
double largest_feasible(double lo, double g_lo, double hi, double g_hi, double tol,
                        const Slack& slack) noexcept {
  int side = 0;
  for (int it = 0; it < 60 && hi - lo > tol; ++it) {
    double mid = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
    const double g_mid = slack(mid);
    if (g_mid >= 0) {
      lo = mid;
      g_lo = g_mid;
      if (side == -1) g_hi *= 0.5;
      side = -1;
    } else {
      hi = mid;
      g_hi = g_mid;
      if (side == 1) g_lo *= 0.5;
      side = 1;
    }
  }
  return lo;
}

}  // namespace pedgait::detail
