#pragma once
// SIGTERM, SIGINT and SIGUSR1 (Slurm's --signal) ask a run to stop: the intake takes no more cases,
// the cases in flight are committed, and the run exits 10 for a resubmission with --resume. The
// handlers go in before the run reads its spec, so a signal at any moment after that is a stop,
// never a death half-way through making the outputs.
namespace rs::runner {

class StopSignals {
 public:
  // Installs the handlers (nested guards share them; the outermost restores the previous ones).
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // A stop signal arrived since the outermost guard was installed.
  static bool requested();
};

}  // namespace rs::runner
