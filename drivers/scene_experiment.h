// `experiment: scene`: explicit fibers run for `duration` seconds, written as the
// contract's scene result (/timeseries/time, kinetic_energy, optional positions,
// /final/*, topology, config and provenance).
#pragma once

#include "drivers/run_options.h"
#include "io/config.h"

namespace fiberdem {

/// Runs the scene and writes <dir>/<name>.h5. Throws RunError on instability (the
/// partial file stays readable) and ConfigError on bad input found while building.
RunSummary run_scene_experiment(const ExperimentConfig& config, const RunOptions& options);

}  // namespace fiberdem
