// Seeded random command sequences: the same options give the same table on every machine.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

#include "pedgait/sim/scenario.hpp"

namespace pedgait {

namespace {

// std::mt19937_64's output is fixed by the standard; the distributions of the standard library
// are not, so the draws below are derived from the raw 64-bit output.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}

  // uniform in [0, 1): the top 53 bits as the mantissa
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  // uniform integer in [0, n)
  int index(int n) { return std::min(n - 1, static_cast<int>(unit() * n)); }
  bool chance(double p) { return unit() < p; }
  double sign() { return chance(0.5) ? 1.0 : -1.0; }
  // a magnitude in [lo, hi] with a random sign; sign first, then magnitude, in this order
  // (the operands of a product are evaluated in an unspecified order)
  template <typename Magnitude>
  double signed_value(Magnitude&& magnitude) {
    const double s = sign();
    return s * magnitude();
  }

 private:
  std::mt19937_64 engine_;
};

// values on a 1 mm/s (1 mrad/s) grid keep the tables readable; the magnitude is rounded towards
// zero and clamped so that the bound holds
double to_grid(double x, double bound) {
  return std::clamp(std::trunc(x * 1000) / 1000, -bound, bound);
}

enum class Segment { kStep, kRamp, kHold, kReversal, kSpin, kCurve, kStop, kBeyond, kCount };

}  // namespace

Scenario random_scenario(const RandomCommandOptions& o) {
  if (!(std::isfinite(o.duration) && o.duration > 0 && o.duration <= kMaxScenarioDuration)) {
    throw std::invalid_argument("random_scenario: duration must be > 0 and at most 86400 s");
  }
  // bounded so that the draws (lo + (hi - lo) u with hi - lo = 2 max) stay finite
  if (!(o.max_speed >= 0 && o.max_speed <= kMaxRandomCommand && o.max_yaw_rate >= 0 &&
        o.max_yaw_rate <= kMaxRandomCommand)) {
    throw std::invalid_argument("random_scenario: max_speed and max_yaw_rate must be 0 to 1000");
  }
  if (!(std::isfinite(o.max_segment) && o.min_segment > 0 && o.min_segment <= o.max_segment)) {
    throw std::invalid_argument("random_scenario: need 0 < min_segment <= max_segment");
  }
  if (o.duration / o.min_segment > kMaxRandomSegments) {
    throw std::invalid_argument("random_scenario: duration / min_segment is too large");
  }

  Draw draw(o.seed);
  Scenario s;
  s.name = "random-" + std::to_string(o.seed);
  s.duration = o.duration;

  const double vmax = o.max_speed, wmax = o.max_yaw_rate;
  const auto speed = [&](double lo, double hi) { return to_grid(draw.uniform(lo, hi), vmax); };
  const auto yaw = [&](double lo, double hi) { return to_grid(draw.uniform(lo, hi), wmax); };

  // start at rest
  double t = 0, v = 0, w = 0;
  s.table.push_back({t, v, w});
  while (t < o.duration) {
    // the segment ends on a 10 ms grid where its length stays within the bounds
    const double length = draw.uniform(o.min_segment, o.max_segment);
    double end =
        std::clamp(std::round((t + length) * 100) / 100, t + o.min_segment, t + o.max_segment);
    // a remainder shorter than min_segment joins this segment, or this one leaves min_segment
    if (o.duration - end < o.min_segment) {
      const double rest = o.duration - t;
      const bool join = rest <= o.max_segment || rest < 2 * o.min_segment;
      end = join ? o.duration : o.duration - o.min_segment;
    }

    // the command the segment goes to, and whether it jumps there (a step) or ramps
    const auto kind = static_cast<Segment>(draw.index(static_cast<int>(Segment::kCount)));
    double nv = v, nw = w;
    bool jump = draw.chance(0.6);
    switch (kind) {
      case Segment::kStep:
        jump = true;
        nv = speed(-vmax, vmax);
        nw = yaw(-wmax, wmax);
        break;
      case Segment::kRamp:
        jump = false;
        nv = speed(-vmax, vmax);
        nw = yaw(-wmax, wmax);
        break;
      case Segment::kHold:
        jump = false;
        break;
      case Segment::kReversal:
        // the opposite sign of v at a new magnitude (from rest, either sign)
        if (v != 0) {
          nv = -std::copysign(1.0, v) * speed(0.2 * vmax, vmax);
        } else {
          nv = draw.signed_value([&] { return speed(0.2 * vmax, vmax); });
        }
        break;
      case Segment::kSpin:
        nv = 0;
        nw = draw.signed_value([&] { return yaw(0.2 * wmax, wmax); });
        break;
      case Segment::kCurve:
        nv = draw.signed_value([&] { return speed(0.2 * vmax, vmax); });
        nw = draw.signed_value([&] { return yaw(0.1 * wmax, wmax); });
        break;
      case Segment::kStop:
        nv = 0;
        nw = 0;
        break;
      case Segment::kBeyond:
        // the gaits limit the speed well below max_speed; go close to it
        nv = draw.signed_value([&] { return speed(0.75 * vmax, vmax); });
        nw = yaw(-0.2 * wmax, 0.2 * wmax);
        break;
      case Segment::kCount:
        break;
    }
    if (jump) s.table.push_back({t, nv, nw});
    s.table.push_back({end, nv, nw});
    t = end;
    v = nv;
    w = nw;
  }
  return s;
}

}  // namespace pedgait
