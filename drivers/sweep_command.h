// `fiberdem sweep`: the Cartesian product of `vary` times `replicas`, each case run as
// its own `fiberdem run` process (a crashing case cannot take the sweep down), written
// under a temporary name and renamed when complete, so an interrupted sweep loses at most
// the cases in flight and --resume skips finished ones.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/config.h"

namespace fiberdem {

struct SweepOptions {
  std::string sweep_path;
  std::string output_directory;  ///< "" = <base output.directory>/<sweep name>
  int jobs = 0;                  ///< 0 = 1
  std::string shard;             ///< "I/N" or ""
  bool resume = false;
  bool quiet = false;
  std::string argv0;
};

struct SweepCase {
  std::size_t index = 0;  ///< position in the full case list
  std::string name;       ///< encodes the varied values and the seed
  std::vector<std::pair<std::string, std::string>> values;  ///< key, YAML value
  std::uint64_t seed = 1;
};

/// Every case of the sweep, in a fixed order: the first `vary` key varies slowest,
/// replicas fastest. base_seed is the base experiment's seed.
std::vector<SweepCase> expand_sweep(const SweepConfig& sweep, std::uint64_t base_seed);

/// Parses "I/N" (1 <= I <= N); throws ConfigError naming --shard otherwise.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text);

/// Cases of shard I of N: those whose index modulo N equals I-1.
std::vector<SweepCase> select_shard(const std::vector<SweepCase>& cases, std::size_t i, std::size_t n);

/// What `fiberdem check SWEEP.yaml` prints: the case count and names.
std::string format_sweep_plan(const SweepConfig& sweep);

int sweep_command(const SweepOptions& options);

}  // namespace fiberdem
