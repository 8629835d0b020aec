#include "sweeps/runner/stop_signals.hpp"

#include <atomic>
#include <csignal>

namespace rs::runner {
namespace {

// Set by the handler, read by the intake and the solvers (other threads, hence a lock-free atomic
// rather than volatile sig_atomic_t): the only process-wide state, as a signal demands.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);
int g_depth = 0;  // guards alive (constructed and destroyed on the main thread only)
struct sigaction g_old_term {
}, g_old_int{}, g_old_usr1{};

extern "C" void on_stop_signal(int) {
  g_stop = true;
}

}  // namespace

StopSignals::StopSignals() {
  if (g_depth++ > 0) return;
  g_stop = false;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, &g_old_term);
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGUSR1, &sa, &g_old_usr1);
}

StopSignals::~StopSignals() {
  if (--g_depth > 0) return;
  sigaction(SIGTERM, &g_old_term, nullptr);
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGUSR1, &g_old_usr1, nullptr);
}

bool StopSignals::requested() {
  return g_stop;
}

}  // namespace rs::runner
