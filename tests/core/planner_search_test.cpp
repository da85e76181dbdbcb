// The limiters' root searches (src/core/planner_search.hpp) on slacks whose roots are known by
// construction: a feasible answer within the width below a root, and the warm start's evaluations
// counted.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../../src/core/planner_search.hpp"

namespace pedgait::detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// a slack that falls through 0 at `root` and counts its evaluations
struct Linear {
  double root;
  int* calls;
  double operator()(double s) const {
    ++*calls;
    return root - s;
  }
};

TEST(LargestFeasible, FindsTheRootOfAFallingSlackToTheWidth) {
  int calls = 0;
  const Linear g{0.37, &calls};
  const double s = largest_feasible(0.0, g(0.0), 1.0, g(1.0), 1e-9, g);
  EXPECT_GE(g(s), 0.0);
  EXPECT_NEAR(s, 0.37, 1e-9);
}

TEST(LargestFeasibleNear, AGuessAtTheRootTakesTwoEvaluations) {
  int calls = 0;
  const Linear g{0.37, &calls};
  const double g_hi = g(1.0);
  calls = 0;
  // the root has not moved: the guess is feasible and half a width above it is not
  const double s = largest_feasible_near(0.0, kNaN, 1.0, g_hi, 1e-3, 0.3698, g);
  EXPECT_EQ(calls, 2);  // slack(0) not needed either
  EXPECT_DOUBLE_EQ(s, 0.3698);
  // just above the root: half a width below is feasible
  calls = 0;
  const double above = largest_feasible_near(0.0, kNaN, 1.0, g_hi, 1e-3, 0.3702, g);
  EXPECT_EQ(calls, 2);
  EXPECT_GE(0.37 - above, 0.0);
  EXPECT_LE(0.37 - above, 1e-3);
}

TEST(LargestFeasibleNear, AGuessFarFromTheRootStillEndsWithinTheWidth) {
  for (const double guess : {0.05, 0.2, 0.36, 0.38, 0.6, 0.95}) {
    int calls = 0;
    const Linear g{0.37, &calls};
    const double s = largest_feasible_near(0.0, kNaN, 1.0, g(1.0), 1e-6, guess, g);
    EXPECT_GE(0.37 - s, 0.0) << guess;
    EXPECT_LE(0.37 - s, 1e-6) << guess;
  }
}

TEST(LargestFeasibleNear, WithoutAGuessItIsTheColdSearch) {
  for (const double guess : {-1.0, 0.0, 1.0, 2.0, kNaN}) {
    int calls = 0;
    const Linear g{0.37, &calls};
    const double cold = largest_feasible(0.0, g(0.0), 1.0, g(1.0), 1e-9, g);
    const double warm = largest_feasible_near(0.0, kNaN, 1.0, g(1.0), 1e-9, guess, g);
    EXPECT_EQ(warm, cold) << guess;  // the same evaluations: the same bits
  }
}

TEST(LargestFeasibleNear, ALowEndThatFailsIsReported) {
  int calls = 0;
  const Linear g{-0.1, &calls};  // infeasible everywhere in [0, 1]
  EXPECT_EQ(largest_feasible_near(0.0, kNaN, 1.0, g(1.0), 1e-9, -1.0, g), -1.0);
  // a guess that fails narrows the bracket down to the low end, which fails too
  EXPECT_EQ(largest_feasible_near(0.0, kNaN, 1.0, g(1.0), 1e-9, 0.5, g), -1.0);
}

TEST(LargestFeasibleNear, OfSeveralRootsItFindsTheOneNearTheGuess) {
  // feasible on [0, 0.2] and on [0.5, 0.6]: roots at 0.2 and 0.6
  int calls = 0;
  const auto g = [&](double s) {
    ++calls;
    return s <= 0.2 ? 0.2 - s : s < 0.5 ? -0.1 : 0.6 - s;
  };
  const double s = largest_feasible_near(0.0, kNaN, 1.0, g(1.0), 1e-4, 0.58, g);
  EXPECT_GE(g(s), 0.0);
  EXPECT_NEAR(s, 0.6, 1e-4);
  // just above the lower root: half a width below it
  const double low = largest_feasible_near(0.0, kNaN, 1.0, g(1.0), 1e-4, 0.20002, g);
  EXPECT_GE(g(low), 0.0);
  EXPECT_NEAR(low, 0.2, 1e-4);
}

}  // namespace
}  // namespace pedgait::detail
