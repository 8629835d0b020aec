#pragma once
// The shared prerequisite of a group of cases (docs/sweep-spec.md, "Shared prerequisites") and the
// cases computed from it. A case's result is a function of its configuration and its prerequisite's
// configuration only: nothing is read from timing, the thread count or the order cases ran in, so a
// resumed sweep, which trims again the prerequisites its remaining cases need, gets the same bits.
#include <cstddef>
#include <memory>
#include <string>

#include "engine/case/case_result.hpp"
#include "engine/control/sensitivity_fd.hpp"
#include "sweeps/runner/baseline_schema.hpp"
#include "sweeps/spec/prerequisites.hpp"

namespace rs {
struct ClosedLoopResult;  // engine/case/closed_loop.hpp
}  // namespace rs

namespace rs::runner {

struct RunOutcome;  // sensitivity_runs.hpp

// One prerequisite and its cases still to run, shared by those cases while they are in flight. The
// sweep's graph passes it by plain pointer (trivially copied messages; tsan_annotations.hpp) and
// shares it from there.
struct Prerequisite : std::enable_shared_from_this<Prerequisite> {
  std::string key;      // sweep::prerequisite_key of its cases
  bool shared = false;  // sweep::PrerequisiteGroups::shared: else never computed
  const std::size_t *first = nullptr, *last = nullptr;  // its case ids, in sweep::PrerequisiteGroups
  sweep::Resolved config;
  std::shared_ptr<const CaseResult> result;  // null: not trimmed (impossible configuration, exception)
  std::string error;                         // why its cases cannot start from it; empty when they can
  double wall_s = 0.0;
  std::size_t written = 0;        // its outcomes written so far: the writer's alone
  std::size_t runs_per_case = 1;  // outcomes per case: a sensitivity point has one per perturbed run
  // Closed loop: T identified about the trimmed point (closed_loop_study.hpp); null otherwise.
  std::shared_ptr<const control::FdSensitivity> sensitivity;
  std::size_t cases() const { return static_cast<std::size_t>(last - first); }
};

// Resolves and trims a shared prerequisite from the default guess, with up to `retry` extra attempts
// like a case.
// tables: the sweep's loaded actuator tables (engine/actuators/table_cache.hpp), shared by every case.
void compute_prerequisite(const sweep::Plan& plan, Prerequisite& p, int retry, actuators::TableCache* tables);

struct Outcome {
  sweep::CasePoint point;
  int status = kStatusFailed;
  int start = kStartNone;  // where it started from (the case_start flag)
  std::string error;
  std::string note;       // why it did not start from its prerequisite
  std::string actuation;  // open loop: the case's actuation signal (open_loop_schema.hpp)
  double wall_s = 0.0;
  std::shared_ptr<const CaseResult> result;
  std::shared_ptr<Prerequisite> prerequisite;  // for the writer's count of what is left of it
  // Sensitivity study: the perturbed run this outcome is (sensitivity_runs.hpp); null otherwise.
  std::shared_ptr<const RunOutcome> run;
  // Closed loop: the loop's result (its final case is `result`); null otherwise.
  std::shared_ptr<const ClosedLoopResult> closed_loop;
};

// One case of p. Not shared: run_case from the default guess. Shared: p's result itself when the
// case's configuration is p's (no second solve), else run_case from p's trim, Jacobian and state, or,
// when p failed, from the default guess with a note. Open loop: from p's state at p's trim, held
// unless the spec re-trims; a case whose baseline failed fails too (nothing to compare it with).
//
// Hold trim and its bits: a held case integrates from p's periodic state with p's controls, so it
// is a function of its configuration and p's configuration, as the header above requires.
Outcome compute_case(const sweep::Plan& plan, std::size_t case_id, const std::shared_ptr<Prerequisite>& p,
                     int retry, actuators::TableCache* tables);

}  // namespace rs::runner
