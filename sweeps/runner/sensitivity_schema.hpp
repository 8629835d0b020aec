#pragma once
// The cube of a sensitivity study (seed §6.4): per point the baseline study's variables at the base
// control (its trim, hub loads z0, power), and T = dz/du with string coordinates `output` (Fx4c ...
// Mz4s) and `input` (u2c ... u5s), the steps, the linearity diagnostic and the determinants of T's
// 2 x 2 blocks (seed 6.6-6.7, Fig. 6.11). Scripts rely on the name T (..., output, input).
#include "sweeps/runner/baseline_schema.hpp"
#include "sweeps/runner/sensitivity_runs.hpp"

namespace rs::runner {

cube::Schema sensitivity_schema(const sweep::Plan& plan);

// Adds T and its diagnostics to a point's record (NaN when it failed).
void add_sensitivity_record(CaseRecord& rec, const SensitivityPoint::Assembled& a);

}  // namespace rs::runner
