// Contact sensors for the tests of touchdown from contact: each leg's sensor reports a touchdown
// early (the ground higher than expected), on time, late (softer or lower ground, up to the
// margin depth d), never (stuck off), always (stuck on) or at random in any phase.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "pedgait/planner.hpp"

namespace pedgait::testing_support {

enum class Sensor : std::uint8_t { kOnTime, kEarly, kLate, kStuckOff, kStuckOn, kNoisy, kCount };

class ContactSensors {
 public:
  explicit ContactSensors(int legs) : legs_(legs) {}

  // A new random sensor for every leg (and new heights), drawn from rng.
  void draw(std::mt19937_64& rng, double lift_height, double depth) {
    std::uniform_int_distribution<int> kind(0, static_cast<int>(Sensor::kCount) - 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < legs_; ++i) {
      sensor_[i] = static_cast<Sensor>(kind(rng));
      // the height at which the foot meets the ground: above it, on it, or below (within d)
      height_[i] = sensor_[i] == Sensor::kEarly  ? unit(rng) * lift_height
                   : sensor_[i] == Sensor::kLate ? -unit(rng) * depth
                                                 : 0.0;
      noise_[i] = unit(rng);
    }
  }

  // The flags for the next cycle, from the planner's output of the last one.
  LegArray<bool> flags(const PlannerOutput& last, std::mt19937_64& rng) const {
    LegArray<bool> c{};
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < legs_; ++i) {
      const LegOutput& leg = last.legs[i];
      const bool down = leg.phase != Phase::kSupport && leg.foot.z <= height_[i];
      switch (sensor_[i]) {
        case Sensor::kOnTime:
        case Sensor::kEarly:
        case Sensor::kLate:
          c[i] = down || leg.phase == Phase::kSupport;
          break;
        case Sensor::kStuckOff:
          c[i] = false;
          break;
        case Sensor::kStuckOn:
          c[i] = true;
          break;
        case Sensor::kNoisy:
        case Sensor::kCount:
          c[i] = unit(rng) < noise_[i];
          break;
      }
    }
    return c;
  }

  Sensor sensor(int leg) const { return sensor_[leg]; }

 private:
  int legs_;
  LegArray<Sensor> sensor_{};
  LegArray<double> height_{};
  LegArray<double> noise_{};
};

}  // namespace pedgait::testing_support
