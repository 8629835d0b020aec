#pragma once
// What the actuation costs and how strong it is, over one revolution: the jet power of all blades and
// the revolution-average jet momentum coefficient at the segment centre. Both follow from the signal
// and the flight condition alone (seed §2.2 bookkeeping, physics-defaults.md "AFC"), so they are
// computed from the configuration, not from the blade's response.
#include "engine/actuators/jet_command.hpp"
#include "engine/config/case_config.hpp"

namespace rs::actuators {

// The microflap (actuator.kind = microflap) is electromechanical: the seed compares its performance
// penalty through the rotor power alone, so its actuation power is reported as 0 (not modelled), and
// its C_mu and jet duty are 0; it reports its revolution-average deflection command instead.
struct ActuationSummary {
  bool active = false;           // an actuator that changes the case (nonzero jets, or a flap that deploys)
  double jet_power_kw = 0.0;     // all blades, revolution average
  double cmu_avg = 0.0;          // revolution average at the segment centre
  double duty = 0.0;             // fraction of the revolution with a jet on
  double mean_deflection = 0.0;  // microflap: revolution average of the command delta_c / c
};

// command: the case's u_cont(psi) (AfcModel::command()); the first form builds it from cfg (with
// actuator.discrete that loads the ROM table and runs the modulator).
ActuationSummary summarize_actuation(const CaseConfig& cfg, const JetCommand& command);
ActuationSummary summarize_actuation(const CaseConfig& cfg);

}  // namespace rs::actuators
