// The planner's invariants, checked cycle by cycle on the records of the kinematic simulator:
// shared by the random invariant tests, the oscillating-command tests and the fuzz target.
//  - every output finite, every foot target reachable;
//  - no support foot outside its sector, support feet fixed in the world;
//  - the legs of a group lift together, at most one group off the ground (of the gait in force:
//    it may change during a run); with the free gait, at most max_returning legs, an allowed set,
//    and the support left holding the centre of mass by the gait's margin;
//  - the centre of mass inside the support polygon of the support feet and the wheels;
//  - no return longer than Planner::return_time_bound() of the gait in force (counted in
//    executed cycles); a foot lifted again from placing only by the free gait under the improved
//    rules, from placing, once in a return, and not put down short on purpose for the same
//    direction;
//  - u' within the command (no bounds) or within the band the acceleration bounds allow.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "pedgait/planner.hpp"
#include "pedgait/sim/metrics.hpp"
#include "pedgait/sim/run_log.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait::testing_support {

class InvariantChecker {
 public:
  explicit InvariantChecker(const Planner& planner)
      : planner_(planner),
        config_(planner.config()),
        n_(planner.leg_count()),
        bound_(planner.return_time_bound()) {
    for (int i = 0; i < n_; ++i) sectors_[i] = planner.sector(i);
    restart(planner);
  }

  // A fresh robot (after Planner::reset()).
  void restart(const Planner& planner) {
    last_ = {};
    for (int i = 0; i < n_; ++i) {
      phase_[i] = Phase::kSupport;
      was_[i] = Phase::kSupport;
      anchor_[i] = planner.sector(i).reference_point();
      air_cycles_[i] = 0;
      lifted_again_[i] = false;
      put_down_short_[i] = false;
    }
  }

  // One cycle: the command given, the record the simulator returned.
  void check(Twist u, const CycleRecord& r) {
    ++cycles_;
    const PlannerOutput& o = r.out;
    if (!std::isfinite(u.v) || !std::isfinite(u.w)) {
      ++rejected_;
      if (o.result != Result::kNonFiniteCommand) fail("non-finite command not rejected");
      if (o.limited.v != 0 || o.limited.w != 0) fail("body moved on a rejected command");
      last_ = {};
      return;
    }
    if (o.result != Result::kOk) fail("result not ok for a finite command");
    check_twist(u, o);
    if (cycles_ % 997 == 0) check_state();
    const double dt = config_.robot.cycle_time;
    const GaitSpec& gait = planner_.gait();
    // the bound of the gait in force: a return lies within one gait (a gait changes with every
    // leg on the ground)
    const double bound = planner_.return_time_bound();
    bound_ = std::max(bound_, bound);
    const PlannerState state = planner_.state();
    if (o.leg_count != n_) fail("output for " + std::to_string(o.leg_count) + " legs");
    LegArray<int> air{}, lifted{}, members{};
    for (int i = 0; i < n_; ++i) {
      const LegOutput& leg = o.legs[i];
      const int g = gait.group_of_leg[i];
      ++members[g];
      if (leg.phase != Phase::kSupport) ++air[g];
      if (leg.events & kEventLift) ++lifted[g];
      if (leg.events & kEventSwingTimeout) ++swing_timeouts_;
      // a foot goes back up from placing (the free gait under the improved rules) once in a
      // return, from placing in the cycle before
      if (leg.events & kEventLiftAgain) {
        ++lifts_again_;
        if (!planner_.lifts_placing_again())
          fail("leg " + name(i) + " lifted again by " + gait.name);
        if (phase_[i] != Phase::kPlacing) fail("leg " + name(i) + " lifted again, not placing");
        if (lifted_again_[i]) fail("leg " + name(i) + " lifted again twice in a return");
        if (leg.events & kEventLift) fail("leg " + name(i) + " lifted and lifted again");
        // a foot put down short on purpose goes back up only once the direction has turned
        if (put_down_short_[i] && state.since_turn != 0) {
          fail("leg " + name(i) + " lifted again, put down short for the same direction");
        }
        lifted_again_[i] = true;
      }
      if (leg.events & kEventLift) lifted_again_[i] = false;
      if ((leg.events & kEventTouchdown) && (leg.events & kEventLift)) {
        fail("leg " + name(i) + " lifted in the cycle it touched down");
      }
      if (!std::isfinite(leg.foot.x) || !std::isfinite(leg.foot.y) || !std::isfinite(leg.foot.z) ||
          std::isnan(leg.time_to_limit) || !std::isfinite(leg.normalized_position) ||
          !std::isfinite(leg.swing_speed_factor) || !std::isfinite(leg.target_landing_point.x) ||
          !std::isfinite(leg.target_landing_point.y)) {
        fail("NaN in the output of leg " + name(i));
      }
      for (double q : leg.joints) {
        if (!std::isfinite(q)) fail("NaN joint angle");
      }
      // x_d, hedged or not, is a point of the trajectory through c_i inside the sector
      if (sectors_[i].distance_outside(leg.target_landing_point) > 1e-9) {
        fail("the target of leg " + name(i) + " lies outside its sector");
      }
      if (!leg.joints_reachable) fail("unreachable foot target");
      if (leg.phase == Phase::kSupport) {
        const double out_by = sectors_[i].distance_outside({leg.foot.x, leg.foot.y});
        max_outside_ = std::max(max_outside_, out_by);
        if (out_by > 1e-9) {
          fail("support foot " + name(i) + " outside by " + std::to_string(out_by * 1e9) + " nm");
        }
        if (phase_[i] != Phase::kSupport) {
          anchor_[i] = r.foot_world[i];  // touched down in this cycle
          air_cycles_[i] = 0;
        } else if (norm(r.foot_world[i] - anchor_[i]) > 1e-9) {
          fail("support foot " + name(i) + " slid in the world");
        }
      } else {
        ++air_cycles_[i];
        longest_return_ = std::max(longest_return_, air_cycles_[i] * dt);
        // the cycles a leg ends in the air: fewer than the return lasts (it lifted at the start
        // of the first, it touches down within the one after the last)
        if (air_cycles_[i] * dt > bound + 1e-9) {
          fail("return of " + name(i) + " longer than the bound " + std::to_string(bound) + " s");
        }
      }
      was_[i] = phase_[i];
      phase_[i] = leg.phase;
    }
    for (int i = 0; i < n_; ++i) put_down_short_[i] = state.legs[i].put_down_short;
    check_lift_reason(o, gait);
    int groups_in_air = 0;
    for (int g = 0; g < gait.group_count; ++g) {
      groups_in_air += air[g] > 0;
      if (lifted[g] != 0 && lifted[g] != members[g]) fail("a group lifted partly");
      lifts_ += lifted[g] > 0;
    }
    const double margin = stability_margin(config_.robot, o);
    min_margin_ = std::min(min_margin_, margin);
    if (gait.free) {
      // the free gait: any allowed set of at most max_returning legs in the air, the support
      // left holding the centre of mass by the gait's margin (algorithm.md §16)
      LegMask in_air = 0;
      for (int i = 0; i < n_; ++i) {
        if (o.legs[i].phase != Phase::kSupport) in_air |= leg_bit(i);
      }
      const int count = __builtin_popcount(in_air);
      if (count > gait.max_returning) fail(std::to_string(count) + " legs in the air");
      if (in_air != 0 && !gait.may_lift(in_air)) fail("a set of legs in the air the gait forbids");
      if (in_air != 0 && margin < gait.min_stability_margin - 1e-12) {
        fail("stability margin " + std::to_string(margin) + " m under the free gait's minimum");
      }
    } else if (groups_in_air > 1) {
      fail("two groups off the ground");
    }
    if (!(margin > 0))
      fail("centre of mass outside the support polygon by " + std::to_string(-margin) + " m");
  }

  // [m] the smallest static stability margin seen
  double min_stability_margin() const { return min_margin_; }

  const std::vector<std::string>& failures() const { return failures_; }
  long cycles() const { return cycles_; }
  long lifts() const { return lifts_; }
  long rejected() const { return rejected_; }
  long swing_timeouts() const { return swing_timeouts_; }
  double longest_return() const { return longest_return_; }  // [s] in whole cycles
  double return_bound() const { return bound_; }     // [s] the largest of the gaits in force
  long lifts_again() const { return lifts_again_; }  // feet lifted again from placing

 private:
  // The planner's state is one that a planner of its robot and gait takes (set_state): a swing
  // clock or a twist rounded an ulp past its bound was refused, so a saved state could not be
  // restored
  void check_state() {
    try {
      // a planner of the gait in force, built again only when the gait changes (building one
      // weighs every set of legs the free gait may lift)
      if (!mirror_ || mirror_->gait().name != planner_.gait().name) {
        PlannerConfig c = planner_.config();
        c.gait = planner_.gait();
        mirror_ = std::make_unique<Planner>(c);
      }
      mirror_->set_state(planner_.state());
    } catch (const std::exception& e) {
      fail(std::string("the planner's own state is refused: ") + e.what());
    }
  }

  void fail(const std::string& what) {
    if (failures_.size() < 10)
      failures_.push_back("cycle " + std::to_string(cycles_) + ": " + what);
  }

  // The leg that set a lift off and why: given exactly in the cycles with a lift, a leg that
  // stood before the cycle, a rule of the gait in force; the trigger of the free gait's own rules
  // lifts itself, "idle" only with every leg on the ground before the cycle, and "make_room"
  // too, the trigger alone.
  void check_lift_reason(const PlannerOutput& o, const GaitSpec& gait) {
    bool any = false, trigger_lifted = false;
    for (int i = 0; i < n_; ++i) {
      if (!(o.legs[i].events & kEventLift)) continue;
      any = true;
      trigger_lifted = trigger_lifted || i == o.lift_trigger;
    }
    if (!any) {
      if (o.lift_trigger != -1 || o.lift_reason != LiftReason::kNone) {
        fail("a lift reason in a cycle without a lift");
      }
      return;
    }
    const int t = o.lift_trigger;
    if (t < 0 || t >= n_ || o.lift_reason == LiftReason::kNone) {
      fail("a lift without the leg and the rule that set it off");
      return;
    }
    if (was_[t] != Phase::kSupport) fail("lift set off by " + name(t) + ", in the air");
    const LiftReason r = o.lift_reason;
    const bool overlap_rule = r == LiftReason::kAtLimit || r == LiftReason::kMayNotWait ||
                              r == LiftReason::kIdle || r == LiftReason::kMakeRoom;
    if (gait.free) {
      // one leg after another the free gait lifts by creep's rules (chain, first in line)
      if (overlap_rule && !trigger_lifted) fail("free gait: the trigger " + name(t) + " stayed");
      if (r == LiftReason::kIdle || r == LiftReason::kMakeRoom) {
        for (int i = 0; i < n_; ++i) {
          if (was_[i] != Phase::kSupport) {
            fail(std::string(lift_reason_name(r)) + " lift while " + name(i) + " was in the air");
          }
        }
      }
      if (r == LiftReason::kMakeRoom) {
        for (int i = 0; i < n_; ++i) {
          if (i != t && (o.legs[i].events & kEventLift))
            fail("make_room lifted " + name(i) + " too");
        }
      }
      ++free_reasons_[static_cast<int>(r)];
    } else if (overlap_rule) {
      fail(std::string("group gait lift by rule ") + lift_reason_name(r));
    }
  }

 public:
  // lifts of the free gait by LiftReason
  const std::array<long, 7>& free_lift_reasons() const { return free_reasons_; }

 private:
  void check_twist(Twist u, const PlannerOutput& o) {
    const Twist ul = o.limited;
    if (!std::isfinite(ul.v) || !std::isfinite(ul.w)) fail("non-finite limited twist");
    const double dt = config_.robot.cycle_time;
    const double a = config_.max_acceleration, b = config_.max_yaw_acceleration;
    if (a > 0 || b > 0) {
      // u' grows by at most the bound in a cycle, and keeps its sign unless it passes through the
      // band the bound allows around zero; it may fall at once, for the workspace or the free
      // gait's stability margin only
      const auto within = [&](double now, double before, double rate) {
        return rate <= 0 || (now <= std::max(0.0, before + rate * dt) + 1e-12 &&
                             now >= std::min(0.0, before - rate * dt) - 1e-12);
      };
      if (!within(ul.v, last_.v, a) || !within(ul.w, last_.w, b)) {
        fail("limited twist left the band the acceleration bounds allow");
      }
      // the (absolutely bounded) command the planner ramps toward
      const Robot& rb = config_.robot;
      const double s_abs =
          std::min({1.0, rb.max_speed / std::abs(u.v), rb.max_yaw_rate / std::abs(u.w)});
      const Twist wanted{u.v * s_abs, u.w * s_abs};
      // step of u' from the last cycle in units of bound x dt, the larger bounded component
      const auto units = [&](double change, double rate) {
        return rate > 0 ? std::abs(change) / (rate * dt) : 0.0;
      };
      const double step = std::max(units(ul.v - last_.v, a), units(ul.w - last_.w, b));
      const bool held = o.limit_reason == LimitReason::kWorkspace ||
                        o.limit_reason == LimitReason::kStability;
      if (!held && step > 1 + 1e-9) {
        fail("limited twist jumped without a workspace or stability limit");
      }
      if (o.limit_reason == LimitReason::kAcceleration) {
        // ramping: a whole step each cycle (never held back), straight toward the command
        if (step < 1 - 1e-9) fail("ramp slower than the acceleration bounds");
        const Twist d{ul.v - last_.v, ul.w - last_.w}, e{wanted.v - last_.v, wanted.w - last_.w};
        const double size = std::hypot(d.v, d.w) * std::hypot(e.v, e.w);
        if (std::abs(d.v * e.w - d.w * e.v) > 1e-9 * size || d.v * e.v + d.w * e.w < 0) {
          fail("ramp not on the line toward the command");
        }
      }
      // not ramping and not limited: exactly the (absolutely bounded) command
      if ((o.limit_reason == LimitReason::kNone || o.limit_reason == LimitReason::kAbsoluteBound) &&
          (ul.v != wanted.v || ul.w != wanted.w)) {
        fail("limited twist differs from the command without a reason");
      }
    } else {
      // |v'| <= |v|, |w'| <= |w|, same signs, same turning centre
      if (std::abs(ul.v) > std::abs(u.v) + 1e-12 || std::abs(ul.w) > std::abs(u.w) + 1e-12) {
        fail("limited twist above the command");
      }
      if (ul.v * u.v < 0 || ul.w * u.w < 0) fail("limited twist changed sign");
      if (std::abs(ul.v * u.w - ul.w * u.v) > 1e-9 * (1 + std::abs(u.v) + std::abs(u.w))) {
        fail("turning centre changed");
      }
    }
    last_ = ul;
  }

  std::string name(int leg) const { return config_.robot.legs[leg].name; }

  const Planner& planner_;
  std::unique_ptr<Planner> mirror_;  // check_state's
  PlannerConfig config_;
  int n_;
  double bound_;
  double min_margin_ = 1e300;
  LegArray<Sector> sectors_;
  LegArray<Phase> phase_{};
  LegArray<Phase> was_{};  // phase_ before the cycle being checked
  std::array<long, 7> free_reasons_{};  // by LiftReason, kNone to kMakeRoom
  static_assert(static_cast<int>(LiftReason::kMakeRoom) == 6);
  LegArray<Vec2> anchor_{};
  LegArray<long> air_cycles_{};
  Twist last_{};
  long cycles_ = 0, lifts_ = 0, rejected_ = 0, swing_timeouts_ = 0, lifts_again_ = 0;
  LegArray<bool> lifted_again_{};    // per leg: its return went back up from placing
  LegArray<bool> put_down_short_{};  // per leg, after the last cycle: PlannerLegState's
  double longest_return_ = 0, max_outside_ = 0;
  std::vector<std::string> failures_;
};

}  // namespace pedgait::testing_support
