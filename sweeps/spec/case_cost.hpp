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

// A case's cost relative to a trimmed uniform-inflow case at low speed, from its advance ratio,
// inflow model and far-wake trailers (axis values where they are axes, else the base configuration)
// and the study: an estimate, used only to order and split the work, never to change it. Fitted to
// per-case times of sweeps on this VM, one thread (tests/unit/sweep_case_cost.cpp holds them):
//  - uniform inflow: 1 + (mu / 0.35)^7 (12 cases over mu = 0.15-0.40, within 20 %: 0.24 s at 0.15,
//    0.84 s at 0.40);
//  - free wake: 6.7 min(10, max(1, (0.2 / mu)^3.5)), flat from mu = 0.2 (1.50-1.62 s at 0.20-0.35
//    against 0.233 s uniform at 0.05-0.20) and steep below it, where the relaxation needs 2-8x the
//    revolutions or fails only after its 60 relaxations (0.15: 4.1 s, 0.10: 19.2 s, 0.05: 12.8 s);
//    times 1 + 0.22 N with N = wake.far_wake_trailers (mu = 0.30, 2 threads: 1.8 s rolled up, 2.8 s
//    at 4, 8.2 s at 16 trailers, README, "Free wake: the far wake's inboard sheet"; the slope from the
//    16, 21 % high at 4);
//  - a closed-loop case (its HHC iterations) 3.6x the baseline case at its mu (0.71-1.72 s against
//    0.23-0.41 s, mu = 0.20-0.35, classical and adaptive, uniform inflow).
// Not modelled: failing cases of uniform inflow, the open loop's and the sensitivity study's own
// costs.
double relative_case_cost(const Plan& plan, const CasePoint& point);

// A shared prerequisite's cost, in cases of its group (their mean cost): its trim is about one case,
// and a closed-loop study adds the identification of its sensitivity matrix T (1.7: the prerequisite
// 1.69-2.39 s against its cases' 0.73-1.57 s mean at mu = 0.20-0.35, uniform inflow).
double prerequisite_cost_share(const Plan& plan);

// Indices of groups, costliest first (a group: its cases, and its prerequisite when shared,
// prerequisite_cost_share cases more); equal costs keep the groups' order. Deterministic: a function
// of the plan and the groups alone.
std::vector<std::size_t> costliest_first(const Plan& plan, const PrerequisiteGroups& groups);

}  // namespace rs::sweep
