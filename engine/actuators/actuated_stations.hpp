#pragma once
// Which aerodynamic stations an actuator on the blade segment acts on: those whose r/R lies in
// [segment_center - length / 2, segment_center + length / 2]. With the default 19 Gauss stations two
// lie in 0.69-0.81 R. Shared by the jets and the microflap, so both devices act on the same sections.
#include <vector>

#include "engine/config/case_config.hpp"

namespace rs::actuators {

// Indices into station_r, ascending. Throws rs::ConfigError naming actuator.segment_length when the
// segment holds no station.
std::vector<int> actuated_stations(const ActuatorConfig& cfg, const std::vector<double>& station_r);

}  // namespace rs::actuators
