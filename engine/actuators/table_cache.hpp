#pragma once
// Actuator tables loaded once and shared by the cases of a sweep. Loading the jets' ROM schedule fits
// and tabulates twelve Kriging models (~20 ms), as much as a tenth of an open-loop case; a table is a
// pure function of its file, so every case that names the same file can read one copy. The sweep owns
// the cache (no global state); cases get it through CaseOptions::tables. Thread-safe.
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "engine/actuators/afc_schedule.hpp"
#include "engine/actuators/microflap_table.hpp"

namespace rs::actuators {

class TableCache {
 public:
  // path empty: the built-in table. A table that fails to load throws (rs::ConfigError) and is not kept.
  std::shared_ptr<const AfcSchedule> afc(const std::string& path);
  std::shared_ptr<const MicroflapTable> microflap(const std::string& path);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const AfcSchedule>> afc_;
  std::map<std::string, std::shared_ptr<const MicroflapTable>> microflap_;
};

}  // namespace rs::actuators
