#pragma once
// Shared prerequisites (docs/sweep-spec.md): the prerequisite of a case is a trimmed case the runner
// computes once and starts every case of its group from; `rotorsweep plan` counts them. Both use the
// functions below, so what the plan prints is what the runner does.
//  - baseline study: the base configuration with only the case's flight.* axis values applied (its
//    flight condition), shared when several cases have it;
//  - open_loop study: the case's configuration without its actuator (every axis but the actuator.*
//    ones applied, actuator.kind = "none"): the baseline its changes are measured against, always
//    computed, and stored in the cube beside each case;
//  - sensitivity study: the point's configuration at its base control, trimmed: the runs perturbing
//    each control harmonic start from it at its trim;
//  - closed_loop study: the point's configuration but its control.* axes (HHC settings), trimmed at
//    its base control, with T identified about it: every point of that configuration starts its loop
//    from them.
#include <cstddef>
#include <string>
#include <vector>

#include "sweeps/spec/sweep_spec.hpp"

namespace rs::sweep {

// An axis of the flight condition: its key is in the [flight] table.
bool is_flight_axis(const Axis& axis);
// An axis of the actuation: its key is in the [actuator] table.
bool is_actuator_axis(const Axis& axis);
// An axis whose value the prerequisite of a case takes from the case (else from the base): flight
// axes (baseline study), every axis but the actuation's (open_loop), every axis (sensitivity), every
// axis but the control.* ones (closed_loop).
bool is_prerequisite_axis(const Plan& plan, const Axis& axis);

// What identifies the prerequisite of a case: its assignments of prerequisite axes in axis order,
// "flight.mu=0.3 flight.CW=0.005"; "" when there are none (one prerequisite, the base case).
std::string prerequisite_key(const Plan& plan, const CasePoint& point);

// The configuration of a case's prerequisite; ok = false for an impossible one, like any point.
Resolved resolve_prerequisite(const Plan& plan, const CasePoint& point);

// Whether a case's configuration is its prerequisite's. Baseline study: every other axis value is
// the base value of its key, compared as the TOML text a resolved configuration records (so 0.0 and
// -0.0 differ). Open loop: the case's actuator is off (rs::actuator_is_off: an AFC signal that is
// zero everywhere is no actuator, bit for bit).
bool is_own_prerequisite(const Plan& plan, const CasePoint& point);

// Case ids grouped by prerequisite: group g holds cases[starts[g]] .. cases[starts[g + 1] - 1],
// ascending; groups come in the order of their first case. plan_cases[g] counts the cases of the
// whole plan that share group g's prerequisite, so what is shared does not depend on what a resumed
// run has left. About 24 bytes per case; no key is kept.
struct PrerequisiteGroups {
  std::vector<std::size_t> cases;
  std::vector<std::size_t> starts{0};
  std::vector<std::size_t> plan_cases;
  std::size_t size() const { return starts.size() - 1; }
  // Trimmed once for several cases. A prerequisite of one case is not computed: that case alone
  // starts from the default guess (a trim from scratch and a second one from it would cost more).
  // Open loop and sensitivity: always (the baseline of the changes; the point's trim).
  bool every = false;
  bool shared(std::size_t g) const { return every || plan_cases[g] > 1; }
};
// case_ids: ascending ids of the plan (all of them, or those a run still has to compute).
PrerequisiteGroups group_by_prerequisite(const Plan& plan, const std::vector<std::size_t>& case_ids);

}  // namespace rs::sweep
