#pragma once
// The cube of a closed-loop study (seed §6.5): the baseline study's variables describe the final,
// controlled case (retrimmed with control.retrim); beside them the baseline, the control, the
// reductions and the power penalty, continuous and discrete side by side. Names scripts rely on come
// from the HHC issue: vibration_reduction_pct, vibration_reduction_discrete_pct, control (...,
// control_input), jet_power_kw, power_penalty_drag_pct, power_penalty_actuation_pct, control_updates.
#include "sweeps/runner/baseline_schema.hpp"

namespace rs {
struct ClosedLoopResult;
}

namespace rs::runner {

cube::Schema closed_loop_schema(const sweep::Plan& plan);

// NaN where the point failed (cl null, or not ok).
void add_closed_loop_record(CaseRecord& rec, int status, const ClosedLoopResult* cl);

}  // namespace rs::runner
