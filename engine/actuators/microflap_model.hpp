#pragma once
// The microflap of one blade as a module of the coupled case (DESIGN.md §3): a deployable Gurney flap
// of 1.5 %c on the actuated segment (seed §5.3, Fig. 5.1), driven by the same signal u_cont(psi) as the
// jets (afc_signal.hpp), so an open-loop study swaps the device with actuator.kind alone.
//
// Command (seed 5.18-5.19, our reading): delta_c(psi) = clip(delta_0 + (delta_max / 2) u_cont(psi),
// 0, delta_max). With the seed's delta_0 = delta_max / 2 = 0.75 %c, u_cont in [-1, 1] spans the whole
// travel [0, 1.5 %c], and the harmonic signal u_Nc, u_Ns (seed 5.23) is eq. 5.18 with
// delta_Nc = (delta_max / 2) u_Nc: one linear map, so the superposition HHC relies on holds while the
// flap is within its travel. The clip is the travel limit; the square wave keeps its switch ramp.
//
// Lag (physics-defaults.md, E): the deployed deflection follows the command with a first-order lag in
// reduced time s = int U dt / b (semichords travelled, as the jet ROM, seed 3.2):
//   d delta / ds = (delta_c - delta) / tau.
// Loads (physics-defaults.md, E): C_l += (delta / delta_max) dC_l,full(M), likewise C_m, C_d, the full
// deployment increments from MicroflapTable; lift and moment get the reverse-flow factor of the section
// model (seed 4.35), as the jets' increments do (seed 4.61-4.63).
//
// States: one per actuated station, the normalised deflection x = delta / delta_max (of order 1, which
// suits the integrator's absolute tolerance better than delta / c ~ 0.01). The lag keeps x within the
// command's range [0, 1]; the state is not clipped (that would make the right-hand side non-smooth).
// Nondimensional like the rotor: U / (Omega R), b / R, psi as time, so ds/dpsi = U / b.
#include <memory>
#include <vector>

#include "engine/actuators/microflap_table.hpp"
#include "engine/actuators/table_cache.hpp"
#include "engine/config/case_config.hpp"

namespace rs::actuators {

// delta_c(psi) / c, in [0, microflap_max] (see above).
double microflap_command(const ActuatorConfig& a, double psi);

// True when the flap never deploys: microflap_delta0 = 0 and a zero signal. The case is then run as
// the baseline (no states at all, bit for bit). A zero signal alone is NOT the baseline: the static
// deflection delta_0 remains.
bool microflap_is_zero(const ActuatorConfig& a);

class MicroflapModel {
 public:
  MicroflapModel() = default;  // no microflap
  // station_r: r/R of every aerodynamic station; semichord b/R. Throws rs::ConfigError when the segment
  // holds no station or the table is bad.
  // tables: loaded tables to share (a sweep's); null: load the increment table here.
  MicroflapModel(const ActuatorConfig& cfg, const std::vector<double>& station_r, double semichord,
                 TableCache* tables = nullptr);

  bool active() const { return !stations_.empty(); }
  int count() const { return static_cast<int>(stations_.size()); }
  int state_size() const { return count(); }
  const std::vector<int>& stations() const { return stations_; }  // indices into the aero stations
  const ActuatorConfig& config() const { return cfg_; }
  const MicroflapTable& table() const { return *table_; }
  double semichord() const { return b_; }

 private:
  ActuatorConfig cfg_;
  std::vector<int> stations_;
  std::shared_ptr<const MicroflapTable> table_;
  double b_ = 0.0;
};

// Per-evaluation work space (owned by the right-hand side, sized once: nothing is allocated while
// integrating).
class MicroflapEvaluator {
 public:
  MicroflapEvaluator() = default;
  explicit MicroflapEvaluator(const MicroflapModel& m);

  // Station values are indexed like the aerodynamic stations (the actuated ones are picked out).
  // Computes the load increments from the states x and, when xdot is not null, the lag's derivatives
  // d x / d psi at blade azimuth psi.
  void evaluate(double psi, const double* U, const double* mach, const double* x, double* xdot);
  // Adds the increments of the last evaluate() to the section coefficients; lift and moment get the
  // reverse-flow factor rlm (seed 4.35), drag does not.
  void add_increments(const double* rlm, double* cl, double* cm, double* cd) const;
  // The settled state x = delta_c(psi) / delta_max.
  void initial_state(double psi, double* x) const;

 private:
  const MicroflapModel* m_ = nullptr;
  std::vector<double> dc_;  // dC_l, dC_m, dC_d per actuated station, [load * n + j]
};

}  // namespace rs::actuators
