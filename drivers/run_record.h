// What every experiment run shares: where its result file goes, the provenance it opens
// and closes the file with, and the check that the state is still finite.
#pragma once

#include <string>

#include "core/element_store.h"
#include "drivers/run_clock.h"
#include "drivers/run_options.h"
#include "io/config.h"
#include "io/result_writer.h"

namespace fiberdem {

/// DIR/<name>.h5 with DIR = the --out option or output.directory (created if missing).
std::string result_path(const ExperimentConfig& config, const RunOptions& options);

/// The provenance written when the run starts (version, git hash, seed, threads, ...).
Provenance opening_provenance(const ExperimentConfig& config, int threads, double time_step,
                              std::size_t elements);

/// Closes a run's record: steps, the wall and CPU time of `clock`, finish time and status,
/// written to the file and to the summary.
void close_record(ResultWriter& out, Provenance& provenance, RunSummary& summary,
                  std::uint64_t steps, const RunClock& clock, const std::string& status);

/// False when any position, velocity or angular velocity is not finite.
bool state_is_finite(const ElementStore& store);

}  // namespace fiberdem
