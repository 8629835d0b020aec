#pragma once
// One case: a pure function of its resolved configuration and of where it starts from (DESIGN.md §4):
// build the rotor model, trim it (propulsive or wind-tunnel) on top of the periodic response, and
// report hub loads and power.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "engine/actuators/table_cache.hpp"
#include "engine/case/case_result.hpp"
#include "engine/config/case_config.hpp"

namespace rs {

// Where a case starts when a converged neighbour is known (a sweep's shared prerequisite, DESIGN.md
// §3): its CaseResult::trim_rad, trim_jacobian and periodic_state. A supplied Jacobian replaces the
// initial finite-difference one (n trim solves of many revolutions each); solve_trim still refreshes
// it when it stops describing the residual. A part whose size does not fit this case's model (another
// trim mode, another number of modes or blades) is ignored, with one exception: a state without
// actuator states (the actuator-off baseline) starts an actuated case's blade and section states, and
// the actuator's start from rest.
struct CaseStart {
  Eigen::Matrix<double, 6, 1> trim_rad;  // CaseResult::trim_deg order, radians
  Eigen::MatrixXd jacobian;              // empty: finite differences
  std::vector<double> state;             // empty: the rest state
  // A free wake's converged geometry and circulation (CaseResult::wake_state); ignored by another
  // inflow model or a wake of another resolution.
  std::shared_ptr<const inflow::FreeWakeState> wake;
};

struct CaseOptions {
  bool loads_map = false;  // keep the azimuth x station fields of the final revolution
  bool wake = false;       // keep the free wake's geometry (CaseResult::wake_snapshot)
  // Floquet stability of the converged response, frozen inflow (CaseResult::stability; seconds more).
  bool stability = false;
  std::optional<CaseStart> start;  // none: the blade-element momentum guess and the rest state
  // Hold the controls at start->trim_rad (an open-loop study at the baseline's trim, seed §6.3): no
  // trim iterations, one periodic response; CaseResult::trim_residual then says how far the case is
  // from trim. Ignored without a start whose trim vector is finite.
  bool hold_trim = false;
  actuators::TableCache* tables = nullptr;  // loaded actuator tables to share (a sweep's); null: load
};

CaseResult run_case(const CaseConfig& cfg, const CaseOptions& opt = {});

}  // namespace rs
