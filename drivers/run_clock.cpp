#include "drivers/run_clock.h"

#include <ctime>

namespace fiberdem {

double process_cpu_seconds() {
  timespec t{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t) != 0) return 0.0;
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

RunClock::RunClock(double wall_before, double cpu_before)
    : wall_start_(std::chrono::steady_clock::now() -
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(wall_before))),
      cpu_start_(process_cpu_seconds() - cpu_before) {}

double RunClock::wall_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

double RunClock::cpu_seconds() const {
  return process_cpu_seconds() - cpu_start_;
}

}  // namespace fiberdem
