// Options of one `fiberdem run` that are not part of the experiment file.
#pragma once

#include <cstdint>
#include <string>

namespace fiberdem {

struct RunOptions {
  std::string output_directory;  ///< "" = output.directory of the config
  int threads = 0;               ///< 0 = the config's `threads` (0 there = all cores)
  bool quiet = false;            ///< no progress line
  /// Stop after this step as at SIGTERM (checkpoint, exit status 3); 0 = never. A
  /// deterministic interruption, for testing restarts.
  std::uint64_t stop_at_step = 0;
};

struct RunSummary {
  std::string result_path;
  std::uint64_t steps = 0;
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;  ///< of the whole process, every thread
  int threads = 1;
};

/// Thread count to use: the option, else the config's, else every core.
int resolve_threads(int option_threads, int config_threads);

}  // namespace fiberdem
