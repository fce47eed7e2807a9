// The HDF5 result file of one run, laid out as docs/file-format.md, "Result file (HDF5)"
// says. The file is written as the run goes:
// config, provenance and topology at the start, time-series rows flushed at every
// sample, the final state and the closing provenance at the end, so a run that dies
// leaves a readable file with everything up to its last sample. The file is open without
// HDF5's lock (h5::Sharing::readable): other processes can read it while it is written and
// see it as of the last flush (docs/file-format.md, "Reading a running result").
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/element_store.h"
#include "io/h5_file.h"

namespace fiberdem {

struct Provenance {
  std::string version, git_hash;
  std::uint64_t seed = 0;
  int threads = 1;
  double time_step = 0.0;
  std::uint64_t elements = 0;
  std::string started;  ///< ISO 8601, UTC
  // Set when the run ends.
  std::uint64_t steps = 0;
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;        ///< CPU time of every thread and attempt
  std::string finished;            ///< ISO 8601, UTC; "" while running
  std::string status = "running";  ///< running | completed | interrupted | failed: <reason>
  std::uint64_t restarts = 0;      ///< times the run was continued from a checkpoint
};

/// Where a result file stood at a checkpoint: every group and dataset it held, and the
/// rows of each time series.
struct ResultPosition {
  std::vector<std::string> objects;  ///< full paths, sorted
  /// Rows of each time series, by the name it is appended under (append_scalar).
  std::vector<std::pair<std::string, std::uint64_t>> series;
};

/// Per-element data are written in the order of the stable element ids (id_order: the
/// set-up order), so a file does not depend on the store's reorderings.
class ResultWriter {
 public:
  /// Creates (truncates) the file and writes /config and the opening /provenance.
  ResultWriter(const std::string& path, const std::string& config_yaml, const Provenance& p);
  /// Opens an existing file to go on writing it from `position`: whatever was written
  /// after it (groups and datasets it does not list, rows past its counts) is removed.
  /// Throws h5::H5Error when the file holds less than the position says.
  ResultWriter(const std::string& path, const ResultPosition& position);

  /// Flushes and returns where the file stands now.
  ResultPosition position();

  /// /fibers/first_element, /elements/half_length, /elements/radius.
  void write_topology(const ElementStore& store);

  /// Appends one row to /timeseries/<name> (created on first use as a scalar series); a
  /// name starting with '/' is a full path instead (e.g. /preparation/time).
  void append_scalar(const std::string& name, double value);
  /// Appends the positions of every element as one (N x 3) row of /timeseries/positions.
  void append_positions(const ElementStore& store);
  /// Appends one row of a vector-valued series /timeseries/<name> (row shape given).
  void append_row(const std::string& name, const std::vector<double>& row, const h5::Dims& shape);
  /// Writes /snapshots/<k>/{positions, orientations} (and any extra datasets given by
  /// the caller under the same group) with attributes time and strain.
  void write_snapshot(int k, const ElementStore& store, double time, double strain);
  /// Writes an attribute on an object of the file.
  void write_attribute(const std::string& object, const std::string& name, double value);
  /// Makes every appended row durable.
  void flush();

  /// /final/positions, orientations (w, x, y, z), velocities, angular_velocities.
  void write_final_state(const ElementStore& store);
  /// Writes any extra dataset (e.g. /final/bond_axial_force).
  void write_dataset(const std::string& path, const std::vector<double>& data,
                     const h5::Dims& dims);
  void write_int_dataset(const std::string& path, const std::vector<std::int64_t>& data,
                         const h5::Dims& dims);

  /// Rewrites /provenance with the closing fields and flushes.
  void write_provenance(const Provenance& p);

  const std::string& path() const { return file_.path(); }

 private:
  h5::File file_;
  std::map<std::string, h5::AppendableDataset> series_;
  /// Series of the position a reopened file started from, not appended to since.
  std::map<std::string, std::uint64_t> earlier_series_;
};

/// Current UTC time as ISO 8601 (seconds).
std::string utc_timestamp();

}  // namespace fiberdem
