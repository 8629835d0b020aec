#include "engine/actuators/table_cache.hpp"

namespace rs::actuators {

// Loading under the lock: a second case asking for a table that is being loaded waits for it rather
// than loading it again.
std::shared_ptr<const AfcSchedule> TableCache::afc(const std::string& path) {
  const std::lock_guard lock(mutex_);
  auto& slot = afc_[path];
  if (!slot) {
    try {
      slot = std::make_shared<const AfcSchedule>(AfcSchedule::load(path));
    } catch (...) {
      afc_.erase(path);
      throw;
    }
  }
  return slot;
}

std::shared_ptr<const MicroflapTable> TableCache::microflap(const std::string& path) {
  const std::lock_guard lock(mutex_);
  auto& slot = microflap_[path];
  if (!slot) {
    try {
      slot = std::make_shared<const MicroflapTable>(MicroflapTable::load(path));
    } catch (...) {
      microflap_.erase(path);
      throw;
    }
  }
  return slot;
}

}  // namespace rs::actuators
