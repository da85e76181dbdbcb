#include "pedgait/gait.hpp"

#include <string>

namespace pedgait {

GaitSpec creep_gait() {
  return {"creep", 4, {0, 1, 2, 3}, LimiterPolicy::kEverySupportGroup};
}
// Table 2, rule 1: trot pairs the diagonal legs, pace the legs of one side
GaitSpec trot_gait() {
  return {"trot", 2, {0, 1, 1, 0}, LimiterPolicy::kWhileReturning};
}
GaitSpec pace_gait() {
  return {"pace", 2, {0, 1, 0, 1}, LimiterPolicy::kWhileReturning};
}

std::optional<GaitSpec> gait_by_name(std::string_view name) {
  if (name == "creep") return creep_gait();
  if (name == "trot") return trot_gait();
  if (name == "pace") return pace_gait();
  return std::nullopt;
}

void validate(const GaitSpec& gait) {
  if (gait.group_count < 2 || gait.group_count > kLegCount) {
    throw ConfigError("gait.group_count",
                      "must be between 2 and 4, got " + std::to_string(gait.group_count));
  }
  std::array<int, kLegCount> members{};
  for (int i = 0; i < kLegCount; ++i) {
    const int g = gait.group_of_leg[i];
    if (g < 0 || g >= gait.group_count) {
      throw ConfigError(std::string("gait.group_of_leg.") + kLegNames[i],
                        "group " + std::to_string(g) + " does not exist");
    }
    ++members[g];
  }
  for (int g = 0; g < gait.group_count; ++g) {
    if (members[g] == 0) {
      throw ConfigError("gait.group_of_leg", "group " + std::to_string(g) + " has no leg");
    }
  }
}

}  // namespace pedgait
