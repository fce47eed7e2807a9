// The time a run has taken over all its attempts: wall-clock time and the CPU time of the
// process (every thread, busy or spinning), each continuing from what a checkpoint carried.
// CPU time is the cost of a run that does not depend on what else the machine is doing
// while a single-threaded case waits for a core; wall time is what a user waits.
#pragma once

#include <chrono>

namespace fiberdem {

/// CPU time the process has used so far, s (CLOCK_PROCESS_CPUTIME_ID: all threads).
double process_cpu_seconds();

class RunClock {
 public:
  /// Starts now, as if `wall_before` s of wall time and `cpu_before` s of CPU time had
  /// already passed (the totals of earlier attempts, from a checkpoint).
  explicit RunClock(double wall_before = 0.0, double cpu_before = 0.0);

  double wall_seconds() const;  ///< since the first attempt started
  double cpu_seconds() const;   ///< of every attempt

 private:
  std::chrono::steady_clock::time_point wall_start_;
  double cpu_start_;  ///< process_cpu_seconds() at the start, less cpu_before
};

}  // namespace fiberdem
