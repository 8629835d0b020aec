#pragma once
// The order in which a sweep starts its work: the costliest first. With a pool of m threads that each
// take the next job as they finish, longest-processing-time-first order bounds the makespan to
// (4/3 - 1/(3m)) of the optimum (Graham, SIAM J. Appl. Math. 17, 1969); in plan order a sweep whose
// slow cases come last (mu ascending) ends with one thread running them while the others idle.
#include <cstddef>
#include <vector>

#include "sweeps/spec/prerequisites.hpp"
#include "sweeps/spec/sweep_spec.hpp"

namespace rs::sweep {

// A case's cost relative to a trimmed uniform-inflow case at low speed, from its advance ratio and
// inflow model (axis values where they are axes, else the base configuration): an estimate, used only
// to order the work, never to change it. 1 + (mu / 0.35)^7 was fitted to the per-case times of a
// 12-case baseline sweep over mu = 0.15-0.40 (within 20 %, this VM, one thread: 0.24 s at 0.15,
// 0.84 s at 0.40); a free wake costs ~5x at the same mu (0.30: 1.9 s against 0.38 s for `rotorsweep
// case`), and the far wake's inboard sheet 1 + 0.22 N times that with N = wake.far_wake_trailers
// (mu = 0.30, 2 threads: 1.8 s rolled up, 2.8 s at 4, 8.2 s at 16 trailers, README, "Free wake:
// the far wake's inboard sheet"; the slope from the 16, 21 % high at 4). Not modelled: the free wake's slower cases at mu <= 0.15, closed-loop
// updates, failing cases.
double relative_case_cost(const Plan& plan, const CasePoint& point);

// Indices of groups, costliest first (a group: its cases, and its prerequisite when shared, which
// costs about one case more); equal costs keep the groups' order. Deterministic: a function of the
// plan and the groups alone.
std::vector<std::size_t> costliest_first(const Plan& plan, const PrerequisiteGroups& groups);

}  // namespace rs::sweep
