// Small algorithms the planner's limiters share (planner_limiter.cpp, planner_outlook.cpp,
// planner_free.cpp): the order of the groups by a key, the worst slack of a chain, and the largest
// feasible scale of a chain.
#pragma once

#include "pedgait/gait.hpp"
#include "pedgait/robot.hpp"

namespace pedgait::detail {

// Rule 2 (algorithm.md §15) takes a landing short of the targets when it lets the chain hold at a
// higher speed than the present plan: any higher with one leg in the air at a time (creep, and
// the free gait); 20 % higher with groups in the air by turns (trot, pace, tripod), whose strides
// are long, as a swing cut short costs stroke in the strides after. The free gait's feet lifted
// again from placing (planner_free.cpp) ask the same gain.
constexpr double kBetter = 1e-6;  // a tie keeps the present return
inline double required_gain(const GaitSpec& gait) noexcept {
  return gait.limiter == LimiterPolicy::kEverySupportGroup ? 1.0 : 1.2;
}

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

// largest_feasible started from a guess (the scale found in the last cycle): where the root has not
// moved by more than the search's width, a bracket of that width about the guess holds it, and two
// evaluations find it; else the search goes on from the bracket narrowed by them. A guess outside
// (lo, hi) is not used. g_lo may be NaN: slack(lo) is then evaluated only if the search needs it,
// and where it is < 0 the answer is -1 (not feasible at lo). Else the answer's slack was evaluated
// >= 0 (or is lo's), within tol of a scale whose slack is < 0; where the slack has several roots,
// it is the one nearest the guess.
template <class Slack>
double largest_feasible_near(double lo, double g_lo, double hi, double g_hi, double tol,
                             double guess, const Slack& slack) noexcept {
  if (guess > lo && guess < hi && hi - lo > tol) {
    const double step = 0.5 * tol;
    const double g = slack(guess);
    if (g >= 0) {
      lo = guess;
      g_lo = g;
      const double up = guess + step;
      if (!(up < hi)) return lo;
      const double g_up = slack(up);
      if (g_up < 0) return lo;
      lo = up;
      g_lo = g_up;
    } else {
      hi = guess;
      g_hi = g;
      const double down = guess - step;
      if (down > lo) {
        const double g_down = slack(down);
        if (g_down >= 0) return down;
        hi = down;
        g_hi = g_down;
      }
    }
  }
  if (g_lo != g_lo) {  // NaN: not evaluated yet
    g_lo = slack(lo);
    if (g_lo < 0) return -1.0;
  }
  return largest_feasible(lo, g_lo, hi, g_hi, tol, slack);
}

}  // namespace pedgait::detail
