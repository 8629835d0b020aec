#include "engine/actuators/delta_modulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/actuators/afc_gain_scaling.hpp"
#include "engine/actuators/afc_rom_standalone.hpp"
#include "engine/actuators/afc_signal.hpp"

namespace rs::actuators {

DeltaModulated delta_modulate(const CaseConfig& cfg, const AfcSchedule& schedule,
                              const DeltaModulationOptions& opt) {
  const int n = opt.samples_per_rev;
  const double U = opt.mach * cfg.flight.speed_of_sound;  // m/s
  const double b = 0.5 * cfg.rotor.chord;
  const double dpsi = 2.0 * std::numbers::pi / n;
  const double ds = U * (dpsi / cfg.rotor.omega) / b;  // semichords per sample
  AfcParams p;
  schedule.evaluate(opt.mach, opt.alpha_deg * std::numbers::pi / 180.0, p);
  apply_afc_gain_factors(afc_gain_factors(cfg.actuator), p);

  DeltaModulated out;
  out.psi.resize(n);
  out.level.assign(n, 0);
  out.dcl_cont.assign(n, 0.0);
  out.dcl_disc.assign(n, 0.0);
  for (int k = 0; k < n; ++k) out.psi[k] = dpsi * k;

  // The continuous signal's response, periodic after the settling revolutions.
  AfcRomState xc;
  for (int rev = 0; rev <= opt.settle_revolutions; ++rev)
    for (int k = 0; k < n; ++k) {
      if (rev == opt.settle_revolutions) out.dcl_cont[k] = afc_rom_outputs(p, xc, U).dcl;
      const JetInputs j = jet_inputs(afc_signal(cfg.actuator, out.psi[k]));
      afc_rom_step(p, xc, ds, j.ss, j.ps, U);
    }
  const auto [lo, hi] = std::minmax_element(out.dcl_cont.begin(), out.dcl_cont.end());
  out.band = opt.band_fraction * (*hi - *lo);

  // The modulator follows the (periodic) continuous response; its own ROM state and level carry over
  // from one revolution to the next, and the last revolution is the result.
  // Which jet raises the lift at the modulator's condition (the steady lift change of each is K_l u / U,
  // seed 3.5): the pressure-side one for the built-in table (the seed's rules); a table of other signs
  // swaps them.
  const int raise = p.K[afc_channel(0, 1)] >= p.K[afc_channel(0, 0)] ? -1 : 1;
  AfcRomState xd;
  int level = 0;
  for (int rev = 0; rev <= opt.settle_revolutions; ++rev)
    for (int k = 0; k < n; ++k) {
      const double now = afc_rom_outputs(p, xd, U).dcl;
      const double e = now - out.dcl_cont[k];
      if (e < -out.band)
        level = out.dcl_cont[k] >= 0.0 ? raise : 0;
      else if (e > out.band)
        level = out.dcl_cont[k] < 0.0 ? -raise : 0;
      if (rev == opt.settle_revolutions) {
        out.dcl_disc[k] = now;
        out.level[k] = level;
      }
      const JetInputs j = jet_inputs(opt.strength * level);
      afc_rom_step(p, xd, ds, j.ss, j.ps, U);
    }
  return out;
}

}  // namespace rs::actuators
