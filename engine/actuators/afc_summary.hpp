#pragma once
// What the actuation costs and how strong it is, over one revolution: the jet power of all blades and
// the revolution-average jet momentum coefficient at the segment centre. Both follow from the signal
// and the flight condition alone (seed §2.2 bookkeeping, physics-defaults.md "AFC"), so they are
// computed from the configuration, not from the blade's response.
#include "engine/actuators/jet_command.hpp"
#include "engine/config/case_config.hpp"

namespace rs::actuators {

struct ActuationSummary {
  bool active = false;        // an actuator with a nonzero signal
  double jet_power_kw = 0.0;  // all blades, revolution average
  double cmu_avg = 0.0;       // revolution average at the segment centre
  double duty = 0.0;          // fraction of the revolution with a jet on
};

// command: the case's u_cont(psi) (AfcModel::command()); the first form builds it from cfg (with
// actuator.discrete that loads the ROM table and runs the modulator).
ActuationSummary summarize_actuation(const CaseConfig& cfg, const JetCommand& command);
ActuationSummary summarize_actuation(const CaseConfig& cfg);

}  // namespace rs::actuators
