#pragma once
// Continuous jet signal -> discrete jets by linear delta modulation (seed §5.4): the standalone ROM
// at one flow condition (default M = 0.45, alpha = 5 deg) is driven by the continuous signal, and a
// discrete signal of levels -1 (pressure-side jet on: raises the lift), 0 (off), +1 (suction-side jet
// on: lowers it; a table whose jets act the other way round swaps the two) is chosen sample by sample so that
// its ROM lift follows the continuous one within a band of +-10 % of the continuous lift's range over a
// revolution. The rules are the seed's (§5.4, below Fig. 5.3): only when the discrete lift leaves the band
// does the level change,
//  - below the band (the lift must rise): the pressure-side jet where the continuous lift change is
//    positive, both jets off where it is negative;
//  - above the band (the lift must fall): the suction-side jet where it is negative, off where it is
//    positive;
// and inside the band the level is held. So the discrete lift swings across the whole band about
// the continuous one, and its low harmonics are the continuous signal's (a few % at 2-5/rev,
// tests/unit/actuators_delta_modulation.cpp). Switching off inside the band instead (this code until
// 2026-12-25) let the lift decay to the band's edge nearer zero and stay there: a bias of one band
// against the signal's sign, 27-29 % of the 2-5/rev harmonics, which cost the closed loop's discrete
// jets 6-18 points of vibration reduction.
//
// A case with actuator.discrete runs on these levels (jet_command.hpp).
#include <vector>

#include "engine/actuators/afc_schedule.hpp"
#include "engine/config/case_config.hpp"

namespace rs::actuators {

struct DeltaModulationOptions {
  double mach = 0.45;  // the standalone ROM's flow condition (seed §5.4)
  double alpha_deg = 5.0;
  double band_fraction = 0.10;  // half-width of the band / range of the continuous C_l change
  double strength = 1.0;        // jet strength u of a discrete jet that is on
  int samples_per_rev =
      3600;  // the modulator's clock: 0.1 deg; a full jet moves C_l ~13 % of the band a step
  int settle_revolutions = 3;  // revolutions run first so the ROM response is periodic
};

struct DeltaModulated {
  std::vector<double> psi;       // rad, samples over one revolution
  std::vector<int> level;        // -1, 0, +1, held from psi[k] to psi[k + 1]
  std::vector<double> dcl_cont;  // ROM lift change of the continuous signal at psi[k]
  std::vector<double> dcl_disc;  // ROM lift change of the discrete signal at psi[k]
  double band = 0.0;             // half-width of the band (C_l)
};

// The continuous signal is afc_signal(cfg.actuator, psi); Omega and the semichord come from cfg.rotor,
// the speed of sound from cfg.flight.
DeltaModulated delta_modulate(const CaseConfig& cfg, const AfcSchedule& schedule,
                              const DeltaModulationOptions& opt = {});

}  // namespace rs::actuators
