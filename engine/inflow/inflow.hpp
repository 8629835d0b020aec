#pragma once
// The inflow interface (DESIGN.md §3: the inflow is updated ONCE PER REVOLUTION, outside the ODE
// integrator; during a revolution it is a cheap function of the blade's stations and the azimuth).
//
// A model owns a small state vector, what it builds the inflow from (uniform and linear momentum
// inflow: the thrust coefficient C_T; a wake: its circulation). The periodic solve iterates that state
// with the blade's (Anderson mixing: engine/dynamics/periodic_response.hpp): each revolution the model
// says which state the revolution implies (state_from, given what the revolution recorded), the solver
// mixes it with the state it used, and update() rebuilds the inflow from the mixed state.
//
// During a revolution the right-hand side asks once per evaluation for the induced velocity at all
// aerodynamic stations at one azimuth (induced): normal and in-plane components and their azimuth
// rates, written into caller-owned station-major arrays — one virtual call per evaluation, no
// allocation, exact rates.
//
// Conventions: nondimensional (R = 1, Omega = 1, velocities by Omega R, circulation by Omega R^2);
// the normal component lambda_i is positive DOWN through the disk; in-plane components are along
// x1 (aft) and y1 (starboard) of the hub frame; psi = 0 over the tail, rotor counter-clockwise seen
// from above (seed B.2).
#include <memory>
#include <span>

#include "engine/config/case_config.hpp"

namespace rs::inflow {

struct FlightState {
  double mu = 0.0;       // advance ratio, >= 0
  double alpha_R = 0.0;  // shaft forward tilt, rad; freestream component through the disk = mu tan(alpha_R)
};

// What one revolution of the reference blade did, sampled at `samples` azimuths psi_k = 2 pi k /
// samples, at the aerodynamic stations r (by R).
struct RevolutionRecord {
  double CT = 0.0;  // mean thrust coefficient T / (rho pi R^2 (Omega R)^2)
  int samples = 0;
  std::span<const double> r;
  // Bound circulation Gamma / (Omega R^2) = U c C_l / 2, [sample * stations + station]; recorded only
  // when the model asks for it (needs_circulation), else empty.
  std::span<const double> circulation;
  // Height of the deformed elastic axis above the hub plane (by R) at the same samples and stations,
  // recorded with the circulation: the blade positions a wake is released from (the tip path).
  std::span<const double> height;
};

// One relaxation of a model's own geometry (a free wake) between periodic solves.
struct GeometryStep {
  double change = 0.0;  // RMS change of the geometry's markers in this relaxation, by R
  int iterations = 0;   // relaxations so far
};

// Caller-owned, station-major outputs of Inflow::induced (each of length r.size()). The in-plane
// arrays are written only by a model with has_inplane().
struct InducedVelocity {
  double* normal = nullptr;       // lambda_i, positive down
  double* normal_rate = nullptr;  // d lambda_i / d psi at the fixed stations
  double* x = nullptr;            // in-plane, along x1
  double* x_rate = nullptr;
  double* y = nullptr;  // in-plane, along y1
  double* y_rate = nullptr;
};

class Inflow {
 public:
  virtual ~Inflow() = default;

  // Size of the model's state (>= 1) and its value before any revolution (the thrust coefficient
  // taken as CW: a rotor starts carrying its weight).
  virtual int state_size() const = 0;
  virtual void initial_state(double CW, double* state) const = 0;
  // Whether state_from needs the revolution's circulation.
  virtual bool needs_circulation() const { return false; }
  // The state the revolution implies (uniform, linear: its C_T).
  virtual void state_from(const RevolutionRecord& record, double* state) const = 0;
  // Once per revolution: rebuilds the inflow from a state. Throws std::invalid_argument for a
  // non-finite input, mu < 0 or |alpha_R| >= pi/2.
  virtual void update(const FlightState& flight, const double* state) = 0;

  // Induced velocity at stations r at azimuth psi (no allocation).
  virtual void induced(double psi, std::span<const double> r, const InducedVelocity& out) const = 0;
  // Whether induced() writes in-plane components (uniform and linear: no; they are zero).
  virtual bool has_inplane() const { return false; }

  // A model with a geometry of its own (a free wake) keeps it fixed during a periodic solve; the case
  // relaxes it between solves (relax_geometry, from the state of the last update) until the change
  // falls below its tolerance (engine/case/run_case.cpp says how this interleaves with the trim).
  virtual bool has_geometry() const { return false; }
  virtual GeometryStep relax_geometry(const FlightState& /*flight*/) { return {}; }

  // Total inflow mu tan(alpha_R) + lambda_i,mean (disk mean), and the disk (area-weighted) mean of the
  // induced part.
  virtual double lambda_mean() const = 0;
  virtual double lambda_induced_mean() const = 0;
};

struct WakeSetup;

// A model in its pre-update state (zero inflow) of the configured kind. The free wake needs its setup
// (engine/inflow/wake_setup.hpp; std::invalid_argument without one).
std::unique_ptr<Inflow> make_inflow(::rs::InflowModel kind, const WakeSetup* wake = nullptr);

}  // namespace rs::inflow
