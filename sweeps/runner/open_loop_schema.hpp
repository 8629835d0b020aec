#pragma once
// The cube of an open-loop study (seed §6.3): the baseline study's variables for the actuated case,
// plus, per case, its baseline (the trimmed case of the same configuration without the actuator,
// sweeps/spec/prerequisites.hpp) and the changes against it. Names scripts rely on come from the
// flow-control issue: vibration_objective_change_pct, rotor_power_change_pct, CT_change_pct,
// jet_power_kw, cmu_avg, baseline_hub_loads_4p_nd, baseline_vibration_objective_nd.
#include <string>

#include "engine/case/case_result.hpp"
#include "engine/config/case_config.hpp"
#include "sweeps/runner/baseline_schema.hpp"

namespace rs::runner {

cube::Schema open_loop_schema(const sweep::Plan& plan);

// Adds the open-loop values of one case to its baseline record: NaN where the case or its baseline
// failed. actuation: actuation_text() of the case's configuration ("" when it never resolved).
void add_open_loop_record(CaseRecord& rec, int status, const CaseResult* r, const CaseResult* baseline,
                          const std::string& actuation);

// The actuation signal of a configuration in words and numbers, SI and degrees, e.g.
// "afc square: u = 0.5 sgn(cos(4 psi - 45 deg)), switching over 2 deg; segment 0.69-0.81 R".
std::string actuation_text(const ActuatorConfig& a);

}  // namespace rs::runner
