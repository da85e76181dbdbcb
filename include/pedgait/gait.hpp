// A gait as data: a partition of the legs into groups that return together, and a limiter
// policy (Table 2 of the paper; algorithm.md §13). Creep, trot, pace, tripod and wave are values
// of one engine; a gait file gives any other.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pedgait/robot.hpp"

namespace pedgait {

enum class LimiterPolicy {
  // creep, eqs. (8)-(13): every support group i must satisfy t_m_i >= t'_r_{i-1}, always
  kEverySupportGroup,
  // trot/pace, eqs. (18)-(21): only while a group returns, the support group against it
  kWhileReturning,
};
// "every-support-group" or "while-returning"
const char* limiter_name(LimiterPolicy p);

// Smallest distance [m] by which the centre of mass must lie inside the support polygon of the
// feet that stay down (at their reference points) and the wheels while a group is lifted.
inline constexpr double kDefaultStabilityMargin = 0.02;
// The free gait's default margin (algorithm.md §16).
inline constexpr double kDefaultFreeStabilityMargin = 0.05;

struct GaitSpec {
  std::string name;
  int leg_count = 0;             // legs of the robot it was made for
  int group_count = 0;           // number of groups
  LegArray<int> group_of_leg{};  // group index of each leg (the first leg_count)
  LimiterPolicy limiter = LimiterPolicy::kEverySupportGroup;
  double min_stability_margin = kDefaultStabilityMargin;  // [m]
  // The free gait (algorithm.md §16): one leg per group, and the planner chooses at run time
  // which legs return together, any set of up to `max_returning` legs whose lifting leaves the
  // centre of mass at least `min_stability_margin` inside the support (bit m of `allowed`: the
  // legs of mask m may be in the air together).
  bool free = false;
  int max_returning = 1;
  std::array<std::uint64_t, (1u << kMaxLegs) / 64> allowed{};

  bool may_lift(LegMask m) const noexcept {
    return m < (1u << kMaxLegs) && ((allowed[m >> 6] >> (m & 63u)) & 1u) != 0;
  }
  LegMask group_legs(int group) const {
    LegMask m = 0;
    for (int i = 0; i < leg_count; ++i) {
      if (group_of_leg[i] == group) m |= leg_bit(i);
    }
    return m;
  }
};

// Built-in gaits of Chariot III's four legs, in the order FL, FR, HL, HR.
GaitSpec creep_gait();  // four groups of one leg
GaitSpec trot_gait();   // A = {FL, HR}, B = {FR, HL}
GaitSpec pace_gait();   // A = {FL, HL}, B = {FR, HR}

// The free gait of a robot (algorithm.md §16): up to `max_returning` legs in the air (0: half
// the legs), each set of them allowed when lifting it leaves the centre of mass at least
// `min_stability_margin` inside the support polygon of the other feet and the wheels.
GaitSpec free_gait(const Robot& robot, int max_returning = 0,
                   double min_stability_margin = kDefaultFreeStabilityMargin);
// Fills gait.allowed for the robot from gait.max_returning and gait.min_stability_margin.
void set_allowed_sets(GaitSpec& gait, const Robot& robot);

// The gaits built in for a robot: creep, trot and pace for four legs; tripod and wave for six;
// free for any.
// The groups come from the legs' places (left or right of the body, front to back), so they
// fit any leg order. Empty for other leg counts.
std::vector<std::string> builtin_gait_names(const Robot& robot);
// The built-in gait of that name for the robot, or nullopt.
std::optional<GaitSpec> builtin_gait(std::string_view name, const Robot& robot);
// For Chariot III's leg order: "creep", "trot" or "pace"; nullopt for any other name.
std::optional<GaitSpec> gait_by_name(std::string_view name);

// Throws ConfigError unless every group is non-empty and every leg has a valid group.
void validate(const GaitSpec& gait);
// Also checks the gait against the robot: its leg count, and for every group the stability
// margin of the support left when it is lifted (field "gait.groups.N", the margin in the message).
void validate(const GaitSpec& gait, const Robot& robot);

// Signed distance [m] from the centre of mass to the edge of the support polygon (convex hull
// of the other legs' reference points and the wheel contacts) while `lifted` is in the air:
// positive inside, negative outside, -infinity with fewer than three points.
double stability_margin(const Robot& robot, LegMask lifted);

// A gait file: name, groups by leg names, limiter (algorithm.md §13). Throws InputError naming
// the file, line and field.
GaitSpec parse_gait_yaml(const std::string& text, const std::string& file_name, const Robot& robot);
GaitSpec load_gait_yaml(const std::string& path, const Robot& robot);
// Whether a gait's name is a file path: it ends in .yaml/.yml or contains '/'.
bool names_gait_file(const std::string& name_or_file) noexcept;
// A built-in name or a file path (names_gait_file).
GaitSpec resolve_gait(const std::string& name_or_file, const Robot& robot);

}  // namespace pedgait
