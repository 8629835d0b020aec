#pragma once
// The runs of one point of a sensitivity study (seed §6.4, docs/sweep-spec.md "Sensitivity studies"):
// its prerequisite is the point trimmed at its base control u0 (actuator.u2c ... u5s); each run
// perturbs the control to one of engine/control's finite-difference points and integrates, at the
// prerequisite's trim and from its periodic state, to the periodic response: z(u), the 12 N_b/rev hub
// loads. The runs are independent tasks of the sweep's graph; the writer assembles T = dz/du when the
// last one is in. Like every case, a point is a function of its configuration alone (its prerequisite
// is its own configuration): thread count and order do not change its bits.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "engine/control/sensitivity_fd.hpp"
#include "sweeps/runner/prerequisites.hpp"
#include "sweeps/spec/sensitivity_points.hpp"

namespace rs::runner {

struct RunOutcome {
  std::size_t run = 0;
  bool ok = false;
  std::string error;
  Eigen::VectorXd z;  // 12, hub_harmonics_nd
  int revolutions = 0;
  double wall_s = 0.0;
};

// Run `run` (0-based over the perturbed points) of case_id from its prerequisite p.
// tables: the sweep's loaded actuator tables.
RunOutcome compute_sensitivity_run(std::size_t case_id, const Prerequisite& p, std::size_t run,
                                   actuators::TableCache* tables);

// The runs of one point as they come in (the writer's alone), and T once all are.
class SensitivityPoint {
 public:
  explicit SensitivityPoint(std::size_t runs) : z_(runs), errors_() {}
  void add(RunOutcome o);
  bool complete() const { return received_ == z_.size(); }
  // From the prerequisite's result (z at u0) and the runs: T and its diagnostics, or the first error.
  // ok false: error says which run failed and why.
  struct Assembled {
    bool ok = false;
    std::string error;
    control::FdSensitivity fd;
    Eigen::MatrixXd determinants;  // 4 x 6, seed 6.6-6.7
    int revolutions = 0;           // of the runs
    double wall_s = 0.0;           // of the runs, summed (CPU time, not elapsed)
  };
  Assembled assemble(const CaseConfig& cfg, const CaseResult* prerequisite) const;

 private:
  std::vector<Eigen::VectorXd> z_;
  std::vector<std::string> errors_;
  std::size_t received_ = 0;
  int revolutions_ = 0;
  double wall_s_ = 0.0;
};

}  // namespace rs::runner
