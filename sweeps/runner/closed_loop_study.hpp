#pragma once
// The points of a closed-loop study (seed §6.5, docs/sweep-spec.md "Closed-loop studies"). Their
// shared prerequisite is the configuration without the control.* axes, trimmed at its base control,
// with T = dz/du identified about it (the finite-difference runs in parallel, each a held-trim run
// from the trimmed state); every point of that configuration runs its HHC loop
// (engine/case/closed_loop.hpp) from that baseline and T. A point is a function of its configuration
// and its prerequisite's, as in every study.
#include <cstddef>
#include <memory>

#include "engine/actuators/table_cache.hpp"
#include "sweeps/runner/prerequisites.hpp"

namespace rs::runner {

// After compute_prerequisite: T about p's trimmed result, into p.sensitivity (p.error on failure).
void identify_sensitivity(Prerequisite& p, actuators::TableCache* tables);

// One point: its loop from p's baseline and T.
Outcome compute_closed_loop_case(const sweep::Plan& plan, std::size_t case_id,
                                 const std::shared_ptr<Prerequisite>& p);

}  // namespace rs::runner
