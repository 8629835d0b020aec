#pragma once
// Wall time of the runner's records (cube variable wall_time_s and the per-run times): the only
// values in a cube that are not a pure function of the configuration.
#include <chrono>

namespace rs::runner {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace rs::runner
