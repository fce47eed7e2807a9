// The checkpoint file DIR/<name>.checkpoint.h5 of a run: what it needs to go on exactly as
// if it had never stopped (docs/cluster.md, "Checkpoints" and "Restart";
// the command line in docs/file-format.md).
//
// Layout: root attributes format, version, git_hash, config (the YAML that ran), result
// (the result file's name, in the checkpoint's folder), started, wall_seconds, cpu_seconds,
// restarts; /simulation (io/simulation_state.h); /result (the result file's position:
// /result/objects as newline-separated paths, /result/series_names and
// /result/series_rows); and a group of the experiment's own (e.g. /triaxial), written by
// its driver through `extra`.
//
// Atomic: the file is written under DIR/<name>.checkpoint.h5.tmp, closed, then renamed over
// the old one (rename(2) on one file system), so a process killed at any moment, even by
// SIGKILL, leaves the last complete checkpoint in place.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "io/h5_file.h"
#include "io/result_writer.h"
#include "io/simulation_state.h"

namespace fiberdem {

inline constexpr const char* kCheckpointFormat = "fiberdem-checkpoint-1";

struct CheckpointHeader {
  std::string format = kCheckpointFormat;
  std::string version, git_hash;  ///< of the binary that wrote it
  std::string config_yaml;        ///< the config that ran (after --set overrides)
  std::string result_file;        ///< file name of the result, next to the checkpoint
  std::string started;            ///< when the first attempt started, ISO 8601 UTC
  double wall_seconds = 0.0;      ///< wall time of every attempt up to the checkpoint
  double cpu_seconds = 0.0;       ///< CPU time (all threads) of every attempt up to it
  std::uint64_t restarts = 0;     ///< restarts before the attempt that wrote it
};

/// DIR/<name>.checkpoint.h5 for the result file DIR/<name>.h5.
std::string checkpoint_path_for(const std::string& result_path);

/// Writes the checkpoint atomically (see above); `extra` adds the experiment's own group.
void write_checkpoint(const std::string& path, const CheckpointHeader& header,
                      const SimulationState& state, const ResultPosition& result,
                      const std::function<void(h5::File&)>& extra);

/// Reads the header only. Throws h5::H5Error for a file that is not a checkpoint.
CheckpointHeader read_checkpoint_header(const h5::File& file);
SimulationState read_checkpoint_state(const h5::File& file);
ResultPosition read_checkpoint_result(const h5::File& file);

/// The first difference between two experiment YAML texts: its dotted key (e.g.
/// "triaxial.final_strain", "(top level)" for a different kind of document) and the two
/// values as text ("(not set)" for a missing key); an empty key when both hold the same
/// keys and values.
struct ConfigDifference {
  std::string key, first, second;
};
ConfigDifference config_difference(const std::string& yaml_a, const std::string& yaml_b);

}  // namespace fiberdem
