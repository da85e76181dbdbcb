#include "pedgait/baselines/baselines.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "pedgait/baselines/clock_trot.hpp"
#include "pedgait/baselines/intermittent_trot.hpp"

namespace pedgait::baselines {

namespace {

// a finite number filling the whole text, else ConfigError naming the gait
double parse_parameter(const std::string& spec, std::string_view text) {
  double x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(x)) {
    throw ConfigError(spec, "parameter '" + std::string(text) + "' is not a number");
  }
  return x;
}

std::string number_text(double x) {
  std::string s = std::to_string(x);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

std::unique_ptr<GaitPlanner> make_baseline(const std::string& spec, const Robot& robot) {
  const std::size_t at = spec.find('@');
  const std::string name = spec.substr(0, at);
  const bool has = at != std::string::npos;
  const std::string_view params = has ? std::string_view(spec).substr(at + 1) : std::string_view();
  if (name == "simple-trot") {
    const double period = has ? parse_parameter(spec, params) : kSimpleTrotPeriod;
    return std::make_unique<ClockTrot>(simple_trot_config(robot, period));
  }
  if (name == "fixed-period") {
    double stance = kFixedPeriodStance, swing = kFixedPeriodSwing;
    if (has) {
      const std::size_t slash = params.find('/');
      if (slash == std::string_view::npos) {
        throw ConfigError(spec, "expected fixed-period@STANCE/SWING");
      }
      stance = parse_parameter(spec, params.substr(0, slash));
      swing = parse_parameter(spec, params.substr(slash + 1));
    }
    return std::make_unique<ClockTrot>(fixed_period_config(robot, stance, swing));
  }
  if (name == "intermittent-trot") {
    IntermittentTrotConfig c;
    c.robot = robot;
    c.min_four_leg_time = robot.ret.margin_time;
    if (has) c.stride = parse_parameter(spec, params);
    return std::make_unique<IntermittentTrot>(c);
  }
  return nullptr;
}

std::vector<std::string> sweep_gaits() {
  std::vector<std::string> names;
  // simple trot: period 1.6 to 4.4 s (half a period must hold T_up + T_down = 0.6 s)
  for (double t = 1.6; t <= 4.4 + 1e-9; t += 0.4) names.push_back("simple-trot@" + number_text(t));
  // fixed period: stance 0.9 to 2.4 s, swing 0.9 s to the stance
  for (double st = 0.9; st <= 2.4 + 1e-9; st += 0.3) {
    for (double sw = 0.9; sw <= st + 1e-9; sw += 0.3) {
      names.push_back("fixed-period@" + number_text(st) + "/" + number_text(sw));
    }
  }
  // intermittent trot: stride 0.2 to 0.55 m
  for (double s = 0.2; s <= 0.55 + 1e-9; s += 0.05) {
    names.push_back("intermittent-trot@" + number_text(s));
  }
  return names;
}

}  // namespace pedgait::baselines
