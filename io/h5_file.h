// A small RAII layer over the HDF5 C++ API for fiberdem's result files
// (docs/file-format.md, "Result file (HDF5)").
//
// Contents: Dims, H5Error, AppendableDataset (a time series that grows along its first
// dimension), File (an open file: groups, attributes, whole datasets, appendables).
//
// Paths are absolute HDF5 paths ("/timeseries/time"; a missing leading '/' means the same,
// empty components are ignored). Every write creates the groups on its path on demand.
// Datasets are stored as little-endian IEEE double or int64, row-major; strings as
// variable-length UTF-8, which h5py returns as Python `str`.
//
// Errors: every failure, whether reported by HDF5 or found by this layer, is thrown as
// H5Error whose message names the file, the object and the operation, e.g.
//   HDF5 file 'out/run.h5': read_doubles '/timeseries/time': no such dataset
// HDF5's own error printing is turned off, so a failure is that one line.
//
// Crash consistency (HDF5 1.10 has no SWMR in the default file format):
// HDF5 keeps modified metadata (object headers, B-trees, heaps, the superblock) in a cache
// and writes it at H5Fflush or whenever the cache decides to evict it. A file whose
// process dies after an H5Fflush is consistent only if no metadata changed after that flush.
// This layer keeps that invariant outside its own calls:
//   - AppendableDataset::append() only copies the row into memory; it does not touch the
//     file. File::flush() writes all pending rows of every appendable of the file (extend,
//     write) and then calls H5Fflush. So between flushes the file on disk is exactly the
//     last flushed state, and a process killed at any moment outside flush() (even SIGKILL)
//     leaves a file that opens and shows every row appended before the last flush().
//   - Every other call that changes the file (create, write_attribute, write_dataset,
//     appendable) ends with the same flush, so its effect is durable once it returns.
//   - Memory bound: when a dataset's pending rows exceed kMaxPendingBytes, append() itself
//     runs File::flush(). Call flush() after each complete sample (all series appended) so
//     this never happens mid-sample; otherwise, after a crash, series may differ in length.
//   - A crash *inside* a flush (or another writing call) can leave the file unreadable;
//     that window is short but not zero. Rename-on-completion (the sweep) covers it.
//   - "On disk" means handed to the operating system (write(2)); it survives the death of
//     the process, not a power failure (no fsync).
// Other processes: HDF5 1.10 locks a file open for writing (flock), so h5py cannot open it
// while it is written unless HDF5_USE_FILE_LOCKING=FALSE is set. A file created or opened
// with Sharing::readable takes no lock: any reader can open it and sees the last flushed
// state (the invariant above), except while a flush is in progress, when a read can fail
// or see a half-written state; a reader that retries a failed read gets a consistent one.
// The price is that HDF5 no longer refuses a second writer of the same file.
// Deleted or overwritten datasets leave unused space in the file (HDF5 1.10 does not
// reclaim it when the file is closed and reopened); result files overwrite little, so this is not
// repacked.
//
// Threads: one File must be used by one thread at a time.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fiberdem::h5 {

using Dims = std::vector<std::uint64_t>;

struct H5Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Pending (appended, not yet flushed) bytes per appendable dataset above which append()
// flushes the whole file by itself, so memory stays bounded when flush() is rare.
inline constexpr std::size_t kMaxPendingBytes = std::size_t{16} << 20;

// Chunk shape of appendable datasets: (rows, row_shape...) with rows chosen so that one chunk
// holds about kChunkBytes, at most kMaxChunkRows and at least one row. Scalar series get
// 1024-row (8 KiB) chunks; a row of N×3 doubles with N >= 2731 gets one row per chunk.
inline constexpr std::size_t kChunkBytes = std::size_t{64} << 10;
inline constexpr std::uint64_t kMaxChunkRows = 1024;

namespace detail {
struct FileState;
struct AppendState;
}  // namespace detail

// A dataset of doubles of shape (rows, row_shape...) growing along its first dimension.
// A handle into its File: valid while that File lives (moving the File keeps it valid),
// cheap to copy; a default-constructed one refers to nothing and throws on use.
class AppendableDataset {
 public:
  AppendableDataset() = default;

  // One row of product(row_shape) doubles, row-major. Kept in memory until File::flush().
  void append(const double* row);
  // Shorthand for scalar rows: row_shape empty (or of one element).
  void append(double value);
  // Rows appended so far, flushed or not.
  std::uint64_t rows() const;
  const Dims& row_shape() const;
  const std::string& path() const;

 private:
  friend class File;
  explicit AppendableDataset(detail::AppendState* state) : state_(state) {}
  detail::AppendState& state() const;
  detail::AppendState* state_ = nullptr;
};

// Owns an open HDF5 file; movable, not copyable. The destructor flushes pending appends and
// closes the file; errors there are logged, not thrown (call close() to see them).
// Whether a file open for writing holds HDF5's lock (see "Other processes" above).
enum class Sharing { locked, readable };

class File {
 public:
  static File create(const std::string& path,
                     Sharing sharing = Sharing::locked);  // create or truncate
  static File open_read(const std::string& path);         // read-only
  static File open_write(const std::string& path,
                         Sharing sharing = Sharing::locked);  // existing file, read-write

  File(File&&) noexcept;
  File& operator=(File&&) noexcept;
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File();

  // Group or dataset at path; "/" always exists.
  bool exists(const std::string& path) const;
  // A group at path ("/" is one).
  bool is_group(const std::string& path) const;

  // Scalar attributes on a group or dataset ("/" for the root); a missing object is created as
  // a group. Overwrites an existing attribute of that name, whatever its type.
  void write_attribute(const std::string& object, const std::string& name,
                       const std::string& value);  // variable-length UTF-8
  void write_attribute(const std::string& object, const std::string& name, double value);
  void write_attribute(const std::string& object, const std::string& name, std::int64_t value);
  // Any other integer type (int, std::size_t, ...), which would otherwise be ambiguous
  // between the double and int64 overloads; stored as int64.
  template <class T>
  requires std::integral<T> &&
      (!std::same_as<T, bool>)&&(!std::same_as<T, char>)void write_attribute(
          const std::string& object, const std::string& name, T value) {
    if (!std::in_range<std::int64_t>(value))
      throw H5Error("HDF5 file '" + path() + "': write_attribute '" + object + "' attribute '" +
                    name + "': value " + std::to_string(value) + " does not fit in int64");
    write_attribute(object, name, static_cast<std::int64_t>(value));
  }
  // Reads variable- or fixed-length strings (fixed: trailing NULs and padding removed).
  std::string read_string_attribute(const std::string& object, const std::string& name) const;
  // Accepts floating-point and integer attributes.
  double read_double_attribute(const std::string& object, const std::string& name) const;
  // Accepts integer attributes only (no silent truncation of floats).
  std::int64_t read_int_attribute(const std::string& object, const std::string& name) const;

  // Whole datasets, row-major: dims.size() >= 1 and product(dims) == data.size() (zero-size
  // dimensions are allowed). Overwrites (deletes and recreates) an existing dataset; refuses
  // to replace a group or an appendable dataset of this File.
  void write_dataset(const std::string& path, const std::vector<double>& data, const Dims& dims);
  void write_dataset(const std::string& path, const std::vector<std::int64_t>& data,
                     const Dims& dims);
  // Scalar (rank-0) datasets: IEEE double, int64, or a variable-length UTF-8 string (h5py
  // reads a scalar string dataset as bytes: `.asstr()[()]` or `[()].decode()`). Overwrite and
  // refuse like write_dataset.
  void write_scalar(const std::string& path, double value);
  void write_scalar(const std::string& path, std::int64_t value);
  void write_string(const std::string& path, const std::string& value);
  // Reads what write_string wrote (a scalar string dataset).
  std::string read_string(const std::string& path) const;
  // Shrinks an extendable dataset (one appendable() made, by this File or by an earlier run) to
  // its first `rows` rows; refuses to grow it, and refuses an appendable of this File with
  // rows not yet flushed.
  void truncate(const std::string& path, std::uint64_t rows);
  // Unlinks the group or dataset at path with everything under it; false if there was none.
  // Refuses the root and anything holding an appendable dataset of this File.
  bool remove(const std::string& path);

  // The whole dataset and, if dims is given, its shape. read_doubles accepts floating-point
  // and integer datasets, read_ints integer ones only. For an appendable dataset of this File
  // the rows not yet flushed are included.
  std::vector<double> read_doubles(const std::string& path, Dims* dims = nullptr) const;
  std::vector<std::int64_t> read_ints(const std::string& path, Dims* dims = nullptr) const;

  // Names of the children (groups and datasets) of a group, sorted.
  std::vector<std::string> list(const std::string& group) const;

  // A dataset of shape (0, row_shape...) at creation, chunked (see kChunkBytes), unlimited
  // along the first dimension. If the dataset exists already (a file reopened with
  // open_write, or a second call with the same path) appending continues after its rows; its
  // shape must match. Entries of row_shape must be positive.
  AppendableDataset appendable(const std::string& path, const Dims& row_shape = {});

  // Writes the pending rows of every appendable, then H5Fflush of the whole file: everything
  // appended so far is on disk and the file is consistent (see the note at the top).
  // Does nothing on a file opened with open_read.
  void flush();

  // Flush and close now, throwing on failure; afterwards the File is closed and every other
  // call except path() throws. The destructor does the same without throwing.
  void close();

  // The path the file was opened with (empty for a moved-from File).
  const std::string& path() const;

 private:
  explicit File(std::unique_ptr<detail::FileState> state);
  detail::FileState& state() const;
  std::unique_ptr<detail::FileState> state_;
};

}  // namespace fiberdem::h5
