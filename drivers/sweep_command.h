// `fiberdem sweep`: the Cartesian product of `vary` times `replicas`, each case run as
// its own `fiberdem run` process (a crashing case cannot take the sweep down), written
// under a temporary name (DIR/.partial/<case>.h5), analysed there (/analysis, see
// docs/analysis.md) and renamed into DIR when complete, so an interrupted sweep loses at
// most the cases in flight, --resume skips finished ones, and a finished file is never
// written again. Cases run replica after replica (every point's first replica, then every
// point's second, ...). A case's process dies with the sweep (PR_SET_PDEATHSIG), so a killed
// sweep leaves no orphan writing into .partial. A failing case leaves DIR/<case>.log and
// DIR/<case>.failed (exit status and error) and the others go on. After every case that
// ends, and at the end, the sweep writes DIR/summary.csv (one row per case of the whole
// sweep, whatever the shard) and DIR/phase_diagram.csv (one row per parameter point), each
// atomically.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "analysis/triaxial_analysis.h"
#include "drivers/slurm_script.h"
#include "io/config.h"

namespace fiberdem {

struct SweepOptions {
  std::string sweep_path;
  std::string output_directory;  ///< "" = <base output.directory>/<sweep name>
  int jobs = 0;                  ///< 0 = 1
  int threads = 0;               ///< OpenMP threads per case; 0 = cores / jobs (at least 1)
  std::string shard;             ///< "I/N" or ""
  bool resume = false;
  bool collect = false;  ///< only write the tables of what is finished
  bool slurm = false;    ///< only write the SLURM scripts (drivers/slurm_script.h)
  SlurmOptions slurm_options;
  bool quiet = false;
  std::string argv0;
  analysis::AnalysisOptions analysis;
};

struct SweepCase {
  std::size_t index = 0;  ///< position in the full case list
  std::string name;       ///< encodes the varied values and the seed
  std::vector<std::pair<std::string, std::string>> values;  ///< key, YAML value
  std::uint64_t seed = 1;
  int replica = 0;        ///< 0 .. replicas-1 (seed = base seed + replica)
  std::size_t point = 0;  ///< parameter point (cases with the same values share it)
};

/// Every case of the sweep, in a fixed order: the first `vary` key varies slowest,
/// replicas fastest. base_seed is the base experiment's seed.
std::vector<SweepCase> expand_sweep(const SweepConfig& sweep, std::uint64_t base_seed);

/// Parses "I/N" (1 <= I <= N); throws ConfigError naming --shard otherwise.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text);

/// Cases of shard I of N: those whose index modulo N equals I-1.
std::vector<SweepCase> select_shard(const std::vector<SweepCase>& cases, std::size_t i,
                                    std::size_t n);

/// The wall time of cases of the given durations run `jobs` at a time in their order, each
/// started when a slot frees (what `fiberdem sweep --jobs` does), s.
double sweep_wall_seconds(const std::vector<double>& case_seconds, int jobs);

/// What `fiberdem check SWEEP.yaml` prints: every case with its estimated run time
/// (check_experiment with `threads` threads per case, calibrate = run the trials), the
/// total CPU time and the wall time at `jobs` cases at once, then the warnings of the cases
/// (check_warnings). threads 0 = cores / jobs, as `fiberdem sweep` chooses.
std::string format_sweep_plan(const SweepConfig& sweep, int jobs = 1, int threads = 0,
                              bool calibrate = true);

/// The one-line error of a failed case from its log: the last line the fiberdem binary
/// printed as `fiberdem: ...` (its error or run-failure message), else the last non-empty
/// line; "" for an empty log.
std::string case_error_from_log(const std::string& log_text);

/// Status of a case from the files in the sweep folder: "failed" when DIR/<case>.failed
/// exists (the latest attempt failed), else "completed" when DIR/<case>.h5 exists, else
/// "pending" (not run, in flight, or in another shard).
std::string case_status(const std::string& directory, const SweepCase& c);

/// Writes DIR/summary.csv and DIR/phase_diagram.csv for every case of the sweep, analysing
/// each completed result file (read-only). Column lists: docs/analysis.md.
void write_sweep_tables(const SweepConfig& sweep, const std::vector<SweepCase>& cases,
                        const std::string& directory, const analysis::AnalysisOptions& options);

int sweep_command(const SweepOptions& options);

}  // namespace fiberdem
