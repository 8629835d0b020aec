#include "engine/actuators/actuated_stations.hpp"

#include <string>

#include "engine/config/config_error.hpp"

namespace rs::actuators {

std::vector<int> actuated_stations(const ActuatorConfig& cfg, const std::vector<double>& station_r) {
  const double lo = cfg.segment_center - 0.5 * cfg.segment_length;
  const double hi = cfg.segment_center + 0.5 * cfg.segment_length;
  std::vector<int> stations;
  for (int i = 0; i < static_cast<int>(station_r.size()); ++i)
    if (station_r[i] >= lo && station_r[i] <= hi) stations.push_back(i);
  if (stations.empty())
    throw ConfigError("actuator.segment_length: the segment [" + std::to_string(lo) + ", " +
                      std::to_string(hi) +
                      "] R holds no aerodynamic station; lengthen it or raise aero.stations");
  return stations;
}

}  // namespace rs::actuators
