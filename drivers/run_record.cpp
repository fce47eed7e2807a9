#include "drivers/run_record.h"

#include <filesystem>

#include "fiberdem_version.h"

namespace fiberdem {

std::string result_path(const ExperimentConfig& config, const RunOptions& options) {
  const std::string dir =
      options.output_directory.empty() ? config.output.directory : options.output_directory;
  std::filesystem::create_directories(dir);
  return (std::filesystem::path(dir) / (config.name + ".h5")).string();
}

Provenance opening_provenance(const ExperimentConfig& config, int threads, double time_step,
                              std::size_t elements) {
  Provenance p;
  p.version = FIBERDEM_VERSION;
  p.git_hash = FIBERDEM_GIT_HASH;
  p.seed = config.seed;
  p.threads = threads;
  p.time_step = time_step;
  p.elements = elements;
  p.started = utc_timestamp();
  return p;
}

void close_record(ResultWriter& out, Provenance& p, RunSummary& summary, std::uint64_t steps,
                  const RunClock& clock, const std::string& status) {
  summary.wall_seconds = clock.wall_seconds();
  summary.cpu_seconds = clock.cpu_seconds();
  summary.steps = steps;
  p.steps = steps;
  p.wall_seconds = summary.wall_seconds;
  p.cpu_seconds = summary.cpu_seconds;
  p.finished = utc_timestamp();
  p.status = status;
  out.write_provenance(p);
}

bool state_is_finite(const ElementStore& s) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!s.position[i].allFinite() || !s.velocity[i].allFinite() ||
        !s.angular_velocity[i].allFinite())
      return false;
  return true;
}

}  // namespace fiberdem
