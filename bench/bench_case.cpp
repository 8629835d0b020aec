// bench_case: cost of one trimmed baseline case (bo105 preset, propulsive trim, uniform inflow) at
// mu = 0.30, 0.20 and 0.35, and of the free-wake case at mu = 0.30 (inflow.model = "free_wake",
// default [wake]), relaxed and marched (wake.geometry = "time_marching"), and marched at mu = 0.15
// (where the relaxation does not converge), on one thread (oneTBB limited to one: the wake's steps are
// otherwise parallel). Best of N runs (--repeat N, default 3) with the spread of the N; ratios against the
// seed's AVINOR figure and the 1 s target. A timing program, not a test: it checks nothing beyond
// convergence and repeatability.
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "engine/case/run_case.hpp"
#include "engine/config/config_loader.hpp"
#include "rotorsweep/version.hpp"

namespace {

constexpr double kSeedSecondsPerRev = 34.0;    // seed section 4.5.1: AVINOR baseline, 8 cores
constexpr double kTargetSecondsPerCase = 1.0;  // the target per trimmed case

struct Row {
  double mu = 0.0;
  bool wake = false, marched = false;
  double best_s = 0.0, worst_s = 0.0;
  int revolutions = 0;
  long ode_steps = 0, rhs = 0;
  bool converged = true, repeatable = true;
};

Row time_case(double mu, int repeat, rs::InflowModel inflow = rs::InflowModel::uniform,
              rs::WakeGeometry geometry = rs::WakeGeometry::relaxation) {
  rs::CaseConfig cfg = rs::load_case_config("", {});
  cfg.flight.mu = mu;
  cfg.inflow.model = inflow;
  cfg.wake.geometry = geometry;
  rs::validate(cfg);
  Row row;
  row.mu = mu;
  row.wake = inflow == rs::InflowModel::free_wake;
  row.marched = row.wake && geometry == rs::WakeGeometry::time_marching;
  for (int k = 0; k < repeat; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const rs::CaseResult res = rs::run_case(cfg);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (k == 0) {
      row.best_s = row.worst_s = s;
      row.revolutions = res.revolutions;
      row.ode_steps = res.ode_steps;
      row.rhs = res.rhs_evaluations;
    } else {
      row.best_s = std::min(row.best_s, s);
      row.worst_s = std::max(row.worst_s, s);
      row.repeatable = row.repeatable && res.revolutions == row.revolutions &&
                       res.ode_steps == row.ode_steps && res.rhs_evaluations == row.rhs;
    }
    row.converged = row.converged && res.converged;
  }
  return row;
}

int usage(const char* argv0) {
  std::fprintf(stderr, "usage: %s [--repeat N]   (N >= 1, default 3)\n", argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::atoi(argv[++i]);
      if (repeat < 1) return usage(argv[0]);
    } else {
      return usage(argv[0]);
    }
  }
  std::printf(
      "bench_case: trimmed case, bo105 preset, propulsive trim, uniform inflow; 1 thread; best of %d "
      "(engine built from git %s)\n",
      repeat, rs::kGitRevision);
  std::vector<Row> rows;
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  try {
    for (double mu : {0.30, 0.20, 0.35}) rows.push_back(time_case(mu, repeat));
    rows.push_back(time_case(0.30, repeat, rs::InflowModel::free_wake));
    rows.push_back(time_case(0.30, repeat, rs::InflowModel::free_wake, rs::WakeGeometry::time_marching));
    rows.push_back(time_case(0.15, repeat, rs::InflowModel::free_wake, rs::WakeGeometry::time_marching));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_case: %s\n", e.what());
    return 1;
  }
  for (const Row& r : rows) {
    const double per_rev = r.best_s / r.revolutions;
    std::printf(
        "case mu=%.2f%s: %.3f s/case, %.2f ms/rev, %.2f us/RHS-eval (case time / RHS evaluations), "
        "%d rev, %ld ODE steps, %ld RHS evals; spread (worst-best)/best %.1f%%%s%s\n",
        r.mu,
        r.marched ? " free wake marched"
        : r.wake  ? " free wake"
                  : "",
        r.best_s, 1e3 * per_rev, 1e6 * r.best_s / static_cast<double>(r.rhs), r.revolutions, r.ode_steps,
        r.rhs, 100.0 * (r.worst_s - r.best_s) / r.best_s, r.converged ? "" : "; NOT CONVERGED",
        r.repeatable ? "" : "; COUNTS DIFFER BETWEEN RUNS");
  }
  std::printf(
      "ratio free wake / uniform inflow at mu=0.30 (same run, 1 thread): %.1fx; free wake / target 3 s = "
      "%.2f "
      "(%s)\n",
      rows[3].best_s / rows[0].best_s, rows[3].best_s / 3.0,
      rows[3].best_s <= 3.0 ? "target met" : "target missed");
  std::printf("ratio free wake marched / relaxed at mu=0.30 (same run, 1 thread): %.2fx\n",
              rows[4].best_s / rows[3].best_s);
  for (const Row& r : rows) {
    if (r.wake) continue;
    const double per_rev = r.best_s / r.revolutions;
    std::printf(
        "ratio mu=%.2f: seed 34 s/rev (AVINOR, 8 cores, another machine and code) / ours %.2f ms/rev "
        "(1 core) = %.0fx; ours / target 1 s per trimmed case = %.2f (%s)\n",
        r.mu, 1e3 * per_rev, kSeedSecondsPerRev / per_rev, r.best_s / kTargetSecondsPerCase,
        r.best_s <= kTargetSecondsPerCase ? "target met" : "target missed");
  }
  return 0;
}
