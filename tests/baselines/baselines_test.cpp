// The baselines by name, with and without parameters, and the sweep grid.
#include "pedgait/baselines/baselines.hpp"

#include <gtest/gtest.h>

#include "pedgait/baselines/clock_trot.hpp"
#include "pedgait/baselines/intermittent_trot.hpp"

namespace pedgait::baselines {
namespace {

TEST(MakeBaseline, DefaultsAndParameters) {
  const Robot r = chariot3();
  for (std::string_view name : kBaselineNames) {
    EXPECT_NE(make_baseline(std::string(name), r), nullptr) << name;
  }
  EXPECT_EQ(make_baseline("trot", r), nullptr);
  const auto simple = make_baseline("simple-trot@2.4", r);
  const auto* st = dynamic_cast<const ClockTrot*>(simple.get());
  ASSERT_NE(st, nullptr);
  EXPECT_EQ(st->period_cycles(), 80);
  EXPECT_EQ(st->air_cycles(), 40);
  EXPECT_FALSE(st->config().retarget_every_cycle);
  const auto fixed = make_baseline("fixed-period@1.5/0.9", r);
  const auto* fp = dynamic_cast<const ClockTrot*>(fixed.get());
  ASSERT_NE(fp, nullptr);
  EXPECT_EQ(fp->period_cycles(), 80);
  EXPECT_EQ(fp->air_cycles(), 30);
  EXPECT_TRUE(fp->config().retarget_every_cycle);
  const auto inter = make_baseline("intermittent-trot@0.3", r);
  const auto* it = dynamic_cast<const IntermittentTrot*>(inter.get());
  ASSERT_NE(it, nullptr);
  EXPECT_EQ(it->config().stride, 0.3);
}

TEST(MakeBaseline, MalformedParametersNameTheGait) {
  const Robot r = chariot3();
  for (const char* bad : {"simple-trot@", "simple-trot@x", "fixed-period@1.5", "fixed-period@1/",
                          "intermittent-trot@0.3m", "simple-trot@0.5"}) {
    EXPECT_THROW(make_baseline(bad, r), ConfigError) << bad;
  }
}

TEST(SweepGaits, EveryPointOfTheGridIsAValidGait) {
  const std::vector<std::string> names = sweep_gaits();
  EXPECT_GT(names.size(), 20u);
  for (const std::string& n : names) EXPECT_NE(make_baseline(n, chariot3()), nullptr) << n;
}

}  // namespace
}  // namespace pedgait::baselines
