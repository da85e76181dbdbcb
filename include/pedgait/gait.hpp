// A gait as data: a partition of the legs into groups that return together, and a limiter
// policy (Table 2 of the paper). Creep, trot and pace are three values of one engine.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "pedgait/robot.hpp"

namespace pedgait {

enum class LimiterPolicy {
  // creep, eqs. (8)-(13): every support group i must satisfy t_m_i >= t'_r_{i-1}, always
  kEverySupportGroup,
  // trot/pace, eqs. (18)-(21): only while a group returns, the support group against it
  kWhileReturning,
};

struct GaitSpec {
  std::string_view name;
  int group_count = 0;                        // number of groups
  std::array<int, kLegCount> group_of_leg{};  // group index of each leg
  LimiterPolicy limiter = LimiterPolicy::kEverySupportGroup;
};

GaitSpec creep_gait();  // four groups of one leg
GaitSpec trot_gait();   // A = {FL, HR}, B = {FR, HL}
GaitSpec pace_gait();   // A = {FL, HL}, B = {FR, HR}

// "creep", "trot" or "pace"; nullopt for any other name.
std::optional<GaitSpec> gait_by_name(std::string_view name);

// Throws ConfigError unless every group is non-empty and every leg has a valid group.
void validate(const GaitSpec& gait);

}  // namespace pedgait
