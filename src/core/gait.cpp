#include "pedgait/gait.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "pedgait/support.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait {

const char* limiter_name(LimiterPolicy p) {
  return p == LimiterPolicy::kEverySupportGroup ? "every-support-group" : "while-returning";
}

namespace {

GaitSpec make_gait(std::string name, int legs, std::initializer_list<int> groups,
                   LimiterPolicy limiter) {
  GaitSpec g;
  g.name = std::move(name);
  g.leg_count = legs;
  int i = 0;
  for (const int x : groups) {
    g.group_of_leg[i++] = x;
    g.group_count = std::max(g.group_count, x + 1);
  }
  g.limiter = limiter;
  return g;
}

// The legs on each side of the body, front to back (the side of a leg is that of its hip, or of
// its reference point for a hip on the centre line). Empty sides when the legs do not split into
// two sides of `per_side` legs each.
struct Sides {
  std::vector<int> left, right;
};
Sides split_sides(const Robot& robot, int per_side) {
  Sides s;
  for (int i = 0; i < robot.leg_count(); ++i) {
    const double y = robot.legs[i].base.y != 0 ? robot.legs[i].base.y
                                               : Sector(robot.legs[i]).reference_point().y;
    (y > 0 ? s.left : s.right).push_back(i);
  }
  if (static_cast<int>(s.left.size()) != per_side || static_cast<int>(s.right.size()) != per_side) {
    return {};
  }
  const auto front_first = [&](int a, int b) {
    return robot.legs[a].base.x > robot.legs[b].base.x;
  };
  std::stable_sort(s.left.begin(), s.left.end(), front_first);
  std::stable_sort(s.right.begin(), s.right.end(), front_first);
  return s;
}

// A gait of one leg per group, in the legs' order.
GaitSpec one_leg_per_group(std::string name, int legs) {
  GaitSpec g;
  g.name = std::move(name);
  g.leg_count = legs;
  g.group_count = legs;
  for (int i = 0; i < legs; ++i) g.group_of_leg[i] = i;
  g.limiter = LimiterPolicy::kEverySupportGroup;
  return g;
}

// Two groups; `in_first(side, rank)` tells whether the leg of that side (0 left, 1 right) and
// rank from the front goes with the group of the first leg's pair.
template <class F>
std::optional<GaitSpec> two_groups(std::string name, const Robot& robot, int per_side, F in_first) {
  const Sides s = split_sides(robot, per_side);
  if (s.left.empty()) return std::nullopt;
  GaitSpec g;
  g.name = std::move(name);
  g.leg_count = robot.leg_count();
  g.group_count = 2;
  g.limiter = LimiterPolicy::kWhileReturning;
  for (int k = 0; k < per_side; ++k) {
    g.group_of_leg[s.left[k]] = in_first(0, k) ? 0 : 1;
    g.group_of_leg[s.right[k]] = in_first(1, k) ? 0 : 1;
  }
  // group 0 is the one of the first leg, so that the numbering follows the file
  if (g.group_of_leg[0] != 0) {
    for (int i = 0; i < g.leg_count; ++i) g.group_of_leg[i] = 1 - g.group_of_leg[i];
  }
  return g;
}

}  // namespace

GaitSpec creep_gait() {
  return make_gait("creep", 4, {0, 1, 2, 3}, LimiterPolicy::kEverySupportGroup);
}
// Table 2, rule 1: trot pairs the diagonal legs, pace the legs of one side
GaitSpec trot_gait() {
  return make_gait("trot", 4, {0, 1, 1, 0}, LimiterPolicy::kWhileReturning);
}
GaitSpec pace_gait() {
  return make_gait("pace", 4, {0, 1, 0, 1}, LimiterPolicy::kWhileReturning);
}

std::optional<GaitSpec> gait_by_name(std::string_view name) {
  if (name == "creep") return creep_gait();
  if (name == "trot") return trot_gait();
  if (name == "pace") return pace_gait();
  return std::nullopt;
}

std::optional<GaitSpec> builtin_gait(std::string_view name, const Robot& robot) {
  const int n = robot.leg_count();
  if (name == "free") return free_gait(robot);
  if (n == 4) {
    if (name == "creep") return one_leg_per_group("creep", 4);
    // diagonal pairs: front-left with hind-right
    if (name == "trot")
      return two_groups("trot", robot, 2, [](int side, int k) { return side == k; });
    if (name == "pace")
      return two_groups("pace", robot, 2, [](int side, int) { return side == 0; });
  }
  if (n == 6) {
    // alternating tripods: the front and hind legs of one side with the middle leg of the other
    if (name == "tripod") {
      return two_groups("tripod", robot, 3, [](int side, int k) { return (side + k) % 2 == 0; });
    }
    if (name == "wave") return one_leg_per_group("wave", 6);
  }
  return std::nullopt;
}

void set_allowed_sets(GaitSpec& gait, const Robot& robot) {
  gait.allowed.fill(0);
  const LegMask all = (1u << gait.leg_count) - 1;
  for (LegMask m = 1; m <= all; ++m) {
    if (legs_in(m) > gait.max_returning) continue;
    const double margin = stability_margin(robot, m);
    if (margin > 0 && margin >= gait.min_stability_margin)
      gait.allowed[m >> 6] |= 1ull << (m & 63u);
  }
}

GaitSpec free_gait(const Robot& robot, int max_returning, double min_stability_margin) {
  GaitSpec g = one_leg_per_group("free", robot.leg_count());
  g.free = true;
  g.max_returning = max_returning > 0 ? max_returning : std::max(1, robot.leg_count() / 2);
  g.min_stability_margin = min_stability_margin;
  set_allowed_sets(g, robot);
  return g;
}

std::vector<std::string> builtin_gait_names(const Robot& robot) {
  std::vector<std::string> names;
  for (const char* n : {"creep", "trot", "pace", "tripod", "wave", "free"}) {
    if (builtin_gait(n, robot)) names.emplace_back(n);
  }
  return names;
}

double stability_margin(const Robot& robot, LegMask lifted) {
  LegArray<Vec2> feet{};
  for (int i = 0; i < robot.leg_count(); ++i) feet[i] = Sector(robot.legs[i]).reference_point();
  return support_margin(robot, feet, first_legs(robot.leg_count()) & ~lifted);
}

void validate(const GaitSpec& gait) {
  if (gait.leg_count < kMinLegs || gait.leg_count > kMaxLegs) {
    throw ConfigError("gait.legs", "a gait is for 2 to " + std::to_string(kMaxLegs) +
                                       " legs, not " + std::to_string(gait.leg_count));
  }
  if (gait.group_count < 2 || gait.group_count > gait.leg_count) {
    throw ConfigError("gait.groups", "needs 2 to " + std::to_string(gait.leg_count) +
                                         " groups, got " + std::to_string(gait.group_count));
  }
  if (gait.limiter != LimiterPolicy::kEverySupportGroup &&
      gait.limiter != LimiterPolicy::kWhileReturning) {
    throw ConfigError("gait.limiter", "must be every-support-group or while-returning");
  }
  LegArray<int> members{};
  for (int i = 0; i < gait.leg_count; ++i) {
    const int g = gait.group_of_leg[i];
    if (g < 0 || g >= gait.group_count) {
      throw ConfigError("gait.group_of_leg." + std::to_string(i + 1),
                        "group " + std::to_string(g) + " does not exist");
    }
    ++members[g];
  }
  for (int g = 0; g < gait.group_count; ++g) {
    if (members[g] == 0) {
      throw ConfigError("gait.groups." + std::to_string(g + 1), "has no leg");
    }
  }
  if (gait.free) {
    if (gait.group_count != gait.leg_count) {
      throw ConfigError("gait.groups", "the free gait has one leg per group");
    }
    if (gait.max_returning < 1 || gait.max_returning >= gait.leg_count) {
      throw ConfigError("gait.max_returning",
                        "must be from 1 to " + std::to_string(gait.leg_count - 1) + " legs, not " +
                            std::to_string(gait.max_returning));
    }
  }
  if (!std::isfinite(gait.min_stability_margin) || gait.min_stability_margin < 0 ||
      gait.min_stability_margin > 1e3) {
    throw ConfigError("gait.min_stability_margin", "must be a number from 0 to 1000 m");
  }
  if (!gait.name.empty() && !text_problem(gait.name).empty()) {
    throw ConfigError("gait.name", text_problem(gait.name));
  }
  // the name is a cell of log.csv's gait column, written as it is: a comma would end the cell
  // and a double quote would be read as CSV quoting
  if (gait.name.find(',') != std::string::npos) {
    throw ConfigError("gait.name", "must not contain a comma (it names the gait in log.csv)");
  }
  if (gait.name.find('"') != std::string::npos) {
    throw ConfigError("gait.name",
                      "must not contain a double quote (it names the gait in log.csv)");
  }
}

void validate(const GaitSpec& gait, const Robot& robot) {
  validate(gait);
  if (gait.leg_count != robot.leg_count()) {
    throw ConfigError("gait", "is for " + std::to_string(gait.leg_count) + " legs; the robot " +
                                  robot.name + " has " + std::to_string(robot.leg_count()));
  }
  for (int g = 0; g < gait.group_count; ++g) {
    const LegMask lifted = gait.group_legs(g);
    const double margin = stability_margin(robot, lifted);
    // strictly inside even with a margin of 0: on the edge, the feet's first motion tips it
    if (margin > 0 && margin >= gait.min_stability_margin) continue;
    std::string legs;
    for (int i = 0; i < robot.leg_count(); ++i) {
      if (has_leg(lifted, i)) legs += (legs.empty() ? "" : ", ") + robot.legs[i].name;
    }
    const std::string others = std::string("the other feet at their reference points") +
                               (robot.wheel_count() > 0 ? " and the wheels" : "");
    char buf[160];
    if (!std::isfinite(margin)) {
      std::snprintf(buf, sizeof buf, "leaves fewer than three points of support (%s)",
                    others.c_str());
    } else if (margin == 0) {
      std::snprintf(buf, sizeof buf, "leaves the centre of mass on the edge of the polygon of %s",
                    others.c_str());
    } else {
      std::snprintf(buf, sizeof buf, "leaves the centre of mass %.3f m %s the polygon of %s",
                    std::abs(margin), margin > 0 ? "inside" : "outside", others.c_str());
    }
    char need[64];
    if (gait.min_stability_margin > 0) {
      std::snprintf(need, sizeof need, "%.3f m", gait.min_stability_margin);
    } else {
      std::snprintf(need, sizeof need, "more than 0 m");
    }
    if (gait.free) {
      // one leg per group: each leg must be able to return on its own
      throw ConfigError("gait.min_stability_margin",
                        "the free gait cannot lift " + legs + " alone on " + robot.name + ": it " +
                            buf + ", and min_stability_margin is " + need +
                            " (every leg must be able to return on its own)");
    }
    throw ConfigError("gait.groups." + std::to_string(g + 1),
                      "lifting {" + legs + "} " + buf + "; the gait needs a stability margin of " +
                          need + " (not statically stable)");
  }
  // the free gait's sets: each leg alone (a leg that may not return would stand at its limit for
  // ever, and the robot with it), none larger than max_returning, none that tips the robot
  if (gait.free) {
    for (int i = 0; i < gait.leg_count; ++i) {
      if (!gait.may_lift(leg_bit(i))) {
        throw ConfigError("gait.allowed", "must allow " + robot.legs[i].name +
                                              " to return alone (set_allowed_sets fills it)");
      }
    }
    const LegMask all = (1u << gait.leg_count) - 1;
    for (LegMask m = 1; m <= all; ++m) {
      if (!gait.may_lift(m)) continue;
      const double margin = stability_margin(robot, m);
      if (legs_in(m) > gait.max_returning || !(margin > 0) ||
          margin < gait.min_stability_margin) {
        throw ConfigError("gait.allowed",
                          "allows a set of legs in the air that is larger than "
                          "max_returning or leaves less than the margin");
      }
    }
  }
}

}  // namespace pedgait
