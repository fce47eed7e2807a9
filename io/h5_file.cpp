// Implementation of the HDF5 layer: path handling, error translation, groups on demand,
// attributes, whole datasets and buffered appendable datasets (see h5_file.h for the
// crash-consistency design).
#include "io/h5_file.h"

#include <H5Cpp.h>
#include <hdf5_hl.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <concepts>
#include <exception>
#include <filesystem>
#include <limits>
#include <optional>
#include <utility>

namespace fiberdem::h5 {
namespace detail {

struct FileState;

struct AppendState {
  FileState* file = nullptr;
  std::string path;                    // normalised
  std::optional<H5::DataSet> dataset;  // optional: H5 objects are constructed, never assigned
  Dims row_shape;
  std::size_t row_size = 1;        // product(row_shape): doubles per row
  std::uint64_t rows_on_disk = 0;  // rows written by the last flush
  std::vector<double> pending;     // rows appended since, row-major
};

struct FileState {
  FileState(const std::string& file_path, unsigned flags, const H5::FileAccPropList& access)
      : file(file_path, flags, H5::FileCreatPropList::DEFAULT, access),
        path(file_path),
        writable(flags != H5F_ACC_RDONLY) {}
  H5::H5File file;
  std::string path;
  bool writable = false;
  bool closed = false;
  // unique_ptr: handles point at these, so their addresses must not move.
  std::vector<std::unique_ptr<AppendState>> appendables;

  FileState(const FileState&) = delete;
  FileState& operator=(const FileState&) = delete;
  ~FileState();

  void flush();  // drain every appendable, then H5Fflush
  void close();  // flush (if writable), release datasets, close the file
};

}  // namespace detail

namespace {

using detail::AppendState;
using detail::FileState;

// HDF5's automatic error printing is per thread in a thread-safe build, so it is switched off
// at every entry point rather than once.
void quiet() {
  H5::Exception::dontPrint();
}

std::string compose(const std::string& file, const std::string& operation,
                    const std::string& object, const std::string& reason) {
  return "HDF5 file '" + file + "': " + operation + " '" + object + "': " + reason;
}

[[noreturn]] void fail(const std::string& file, const std::string& operation,
                       const std::string& object, const std::string& reason) {
  throw H5Error(compose(file, operation, object, reason));
}

herr_t collect_error(unsigned /*n*/, const H5E_error2_t* error, void* data) {
  auto* descriptions = static_cast<std::vector<std::string>*>(data);
  if (error->desc && *error->desc) descriptions->emplace_back(error->desc);
  return 0;
}

// The innermost entry of HDF5's error stack, which says why a call failed ("unable to open
// file: ... No such file or directory"), or "" when the stack is empty; clears the stack.
std::string innermost_error() {
  std::vector<std::string> descriptions;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_error, &descriptions);
  H5Eclear2(H5E_DEFAULT);
  return descriptions.empty() ? "" : descriptions.back();
}

// The C++ exception says which API call failed ("H5Fopen failed"), the stack why.
std::string describe(const H5::Exception& e) {
  const std::string why = innermost_error();
  return e.getDetailMsg() + (why.empty() ? "" : " (" + why + ")");
}

// Runs f, turning HDF5's exceptions into H5Error naming file, operation and object.
// H5Error thrown by this layer passes through unchanged.
template <class F>
auto guarded(const std::string& file, const char* operation, const std::string& object, F&& f)
    -> decltype(f()) {
  quiet();
  try {
    return f();
  } catch (const H5::Exception& e) {
    fail(file, operation, object, describe(e));
  }
}

std::vector<std::string> components(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t end = std::min(path.find('/', begin), path.size());
    if (end > begin) parts.push_back(path.substr(begin, end - begin));
    begin = end + 1;
  }
  return parts;
}

std::string join(const std::vector<std::string>& parts, std::size_t count) {
  if (count == 0) return "/";
  std::string path;
  for (std::size_t i = 0; i < count; ++i)
    path += "/" + parts[i];
  return path;
}

std::string normalise(const std::string& path) {
  const auto parts = components(path);
  return join(parts, parts.size());
}

// Type of the object at an absolute path, or H5O_TYPE_UNKNOWN when there is none.
// H5LTpath_valid follows every link of the path (H5Lexists alone fails rather than answering
// when a link before the last is missing); where a component before the last is a dataset it
// reports an error rather than false, which means "no such object" here too.
H5O_type_t object_type(const H5::H5File& file, const std::vector<std::string>& parts) {
  if (parts.empty()) return H5O_TYPE_GROUP;
  const std::string path = join(parts, parts.size());
  if (H5LTpath_valid(file.getId(), path.c_str(), true) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    return H5O_TYPE_UNKNOWN;
  }
  return file.childObjType(path);
}

// The group made of the first `count` parts. When `create`, a missing group is created with
// every missing group above it (HDF5's intermediate-group creation).
H5::Group require_group(const FileState& s, const char* operation,
                        const std::vector<std::string>& parts, std::size_t count, bool create) {
  const std::vector<std::string> prefix(parts.begin(), parts.begin() + count);
  const std::string path = join(parts, count);
  const H5O_type_t type = object_type(s.file, prefix);
  if (type == H5O_TYPE_GROUP) return s.file.openGroup(path);
  if (type != H5O_TYPE_UNKNOWN) fail(s.path, operation, path, "exists and is not a group");
  if (!create) fail(s.path, operation, path, "no such group");
  const hid_t links = H5Pcreate(H5P_LINK_CREATE);
  const bool made = links >= 0 && H5Pset_create_intermediate_group(links, 1) >= 0 && [&] {
    const hid_t group = H5Gcreate2(s.file.getId(), path.c_str(), links, H5P_DEFAULT, H5P_DEFAULT);
    return group >= 0 && H5Gclose(group) >= 0;
  }();
  if (links >= 0) H5Pclose(links);
  if (!made) {
    const std::string why = innermost_error();
    fail(s.path, operation, path,
         "cannot create the group (is a part of the path not a group?)" +
             (why.empty() ? "" : ": " + why));
  }
  return s.file.openGroup(path);
}

void require_writable(const FileState& s, const char* operation, const std::string& object) {
  if (!s.writable) fail(s.path, operation, object, "the file is open read-only");
}

AppendState* find_appendable(const FileState& s, const std::string& normalised_path) {
  for (const auto& a : s.appendables)
    if (a->path == normalised_path) return a.get();
  return nullptr;
}

// Calls f(H5::H5Object&) on the group or dataset at `object`; a missing object is created as a
// group when `create`, otherwise it is an error.
template <class F>
void with_object(const FileState& s, const char* operation, const std::string& object, bool create,
                 F&& f) {
  const auto parts = components(object);
  const H5O_type_t type = object_type(s.file, parts);
  if (type == H5O_TYPE_DATASET) {
    H5::DataSet dataset = s.file.openDataSet(join(parts, parts.size()));
    f(static_cast<H5::H5Object&>(dataset));
  } else if (type == H5O_TYPE_GROUP || create) {
    H5::Group group = require_group(s, operation, parts, parts.size(), create);
    f(static_cast<H5::H5Object&>(group));
  } else {
    fail(s.path, operation, normalise(object), "no such group or dataset");
  }
}

// How the numbers of this layer are stored: IEEE doubles and 64-bit integers, little-endian
// in the file whatever the machine, native in memory.
template <class T>
struct Stored;
template <>
struct Stored<double> {
  static const H5::PredType& file() { return H5::PredType::IEEE_F64LE; }
  static const H5::PredType& memory() { return H5::PredType::NATIVE_DOUBLE; }
};
template <>
struct Stored<std::int64_t> {
  static const H5::PredType& file() { return H5::PredType::STD_I64LE; }
  static const H5::PredType& memory() { return H5::PredType::NATIVE_INT64; }
};

H5::StrType utf8_string_type() {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  return type;
}

// A scalar attribute (a double, an int64 or a variable-length UTF-8 string) on the group or
// dataset at `object`, created as a group when missing; replaces any attribute of that name,
// whatever its type.
template <class T>
void write_scalar_attribute(FileState& s, const std::string& object, const std::string& name,
                            const T& value) {
  const char* op = "write_attribute";
  require_writable(s, op, normalise(object));
  guarded(s.path, op, normalise(object) + "' attribute '" + name, [&] {
    with_object(s, op, object, true, [&](H5::H5Object& o) {
      if (o.attrExists(name)) o.removeAttr(name);
      const H5::DataSpace scalar(H5S_SCALAR);
      if constexpr (std::same_as<T, std::string>) {
        const H5::StrType type = utf8_string_type();
        o.createAttribute(name, type, scalar).write(type, value);
      } else {
        o.createAttribute(name, Stored<T>::file(), scalar).write(Stored<T>::memory(), &value);
      }
    });
  });
  s.flush();
}

template <class T>
T read_scalar_attribute(const FileState& s, const char* operation, const std::string& object,
                        const std::string& name, bool accept_float) {
  const std::string where = normalise(object) + "' attribute '" + name;
  return guarded(s.path, operation, where, [&] {
    T value{};
    with_object(s, operation, object, false, [&](H5::H5Object& o) {
      if (!o.attrExists(name)) fail(s.path, operation, where, "no such attribute");
      const H5::Attribute attribute = o.openAttribute(name);
      const H5T_class_t type_class = attribute.getTypeClass();
      if (type_class != H5T_INTEGER && !(accept_float && type_class == H5T_FLOAT))
        fail(s.path, operation, where,
             accept_float ? "not a number" : "not an integer (read it as a double)");
      if (attribute.getSpace().getSimpleExtentNpoints() != 1)
        fail(s.path, operation, where, "not a single value");
      attribute.read(Stored<T>::memory(), &value);
    });
    return value;
  });
}

std::uint64_t product(const Dims& dims) {
  std::uint64_t n = 1;
  for (const std::uint64_t d : dims) {
    if (d != 0 && n > std::numeric_limits<std::uint64_t>::max() / d)
      return std::numeric_limits<std::uint64_t>::max();
    n *= d;
  }
  return n;
}

std::string shape_text(const Dims& dims) {
  std::string text = "(";
  for (std::size_t i = 0; i < dims.size(); ++i)
    text += (i ? ", " : "") + std::to_string(dims[i]);
  return text + (dims.size() == 1 ? ",)" : ")");
}

// Creates the dataset at path with the given type and space (replacing an existing dataset;
// refusing a group, the root or an appendable of this File) and calls write(dataset). The
// caller has checked the path is writable and its own preconditions.
template <class Write>
void create_dataset(FileState& s, const char* operation, const std::vector<std::string>& parts,
                    const H5::DataType& file_type, const H5::DataSpace& space, Write write) {
  const std::string where = join(parts, parts.size());
  guarded(s.path, operation, where, [&] {
    H5::Group parent = require_group(s, operation, parts, parts.size() - 1, true);
    const std::string& leaf = parts.back();
    if (parent.nameExists(leaf)) {
      if (parent.childObjType(leaf) != H5O_TYPE_DATASET)
        fail(s.path, operation, where, "exists and is not a dataset");
      parent.unlink(leaf);
    }
    const H5::DataSet dataset = parent.createDataSet(leaf, file_type, space);
    write(dataset);
  });
  s.flush();
}

// The checks every whole-dataset write makes before create_dataset.
std::vector<std::string> dataset_target(const FileState& s, const char* operation,
                                        const std::string& path) {
  auto parts = components(path);
  const std::string where = join(parts, parts.size());
  require_writable(s, operation, where);
  if (parts.empty()) fail(s.path, operation, where, "the root is a group, not a dataset");
  if (find_appendable(s, where))
    fail(s.path, operation, where, "is an appendable dataset of this file");
  return parts;
}

template <class T>
void write_whole(FileState& s, const char* operation, const std::string& path,
                 const std::vector<T>& data, const Dims& dims) {
  const auto parts = dataset_target(s, operation, path);
  const std::string where = join(parts, parts.size());
  if (dims.empty()) fail(s.path, operation, where, "dims must have at least one entry");
  if (product(dims) != data.size())
    fail(s.path, operation, where,
         "shape " + shape_text(dims) + " does not hold " + std::to_string(data.size()) + " values");
  const std::vector<hsize_t> shape(dims.begin(), dims.end());
  const H5::DataSpace space(static_cast<int>(shape.size()), shape.data());
  create_dataset(s, operation, parts, Stored<T>::file(), space, [&](const H5::DataSet& dataset) {
    if (!data.empty()) dataset.write(data.data(), Stored<T>::memory());
  });
}

template <class T>
void write_scalar_dataset(FileState& s, const std::string& path, T value) {
  const auto parts = dataset_target(s, "write_scalar", path);
  create_dataset(s, "write_scalar", parts, Stored<T>::file(), H5::DataSpace(H5S_SCALAR),
                 [&](const H5::DataSet& d) { d.write(&value, Stored<T>::memory()); });
}

template <class T>
std::vector<T> read_whole(const FileState& s, const char* operation, const std::string& path,
                          Dims* dims, bool accept_float) {
  const auto parts = components(path);
  const std::string where = join(parts, parts.size());
  std::vector<T> values;
  Dims shape;
  guarded(s.path, operation, where, [&] {
    if (object_type(s.file, parts) != H5O_TYPE_DATASET)
      fail(s.path, operation, where, "no such dataset");
    const H5::DataSet dataset = s.file.openDataSet(where);
    const H5T_class_t type_class = dataset.getTypeClass();
    if (type_class != H5T_INTEGER && !(accept_float && type_class == H5T_FLOAT))
      fail(s.path, operation, where,
           accept_float ? "not numeric" : "not integer (read it with read_doubles)");
    const H5::DataSpace space = dataset.getSpace();
    std::vector<hsize_t> extent(static_cast<std::size_t>(space.getSimpleExtentNdims()));
    if (!extent.empty()) space.getSimpleExtentDims(extent.data());
    shape.assign(extent.begin(), extent.end());
    values.resize(static_cast<std::size_t>(space.getSimpleExtentNpoints()));
    if (!values.empty()) dataset.read(values.data(), Stored<T>::memory());
  });
  // Rows of an appendable of this File that are still in memory belong to the dataset too.
  if (const AppendState* a = find_appendable(s, where); a && !a->pending.empty()) {
    values.insert(values.end(), a->pending.begin(), a->pending.end());
    shape[0] += a->pending.size() / a->row_size;
  }
  if (dims) *dims = std::move(shape);
  return values;
}

// Writes an appendable's pending rows after its flushed ones. Idempotent on failure: the
// pending rows stay and rows_on_disk is unchanged, so a retry writes the same rows again.
void drain(AppendState& a) {
  if (a.pending.empty()) return;
  guarded(a.file->path, "flush", a.path, [&] {
    const hsize_t new_rows = a.pending.size() / a.row_size;
    std::vector<hsize_t> extent{a.rows_on_disk + new_rows};
    extent.insert(extent.end(), a.row_shape.begin(), a.row_shape.end());
    a.dataset->extend(extent.data());
    std::vector<hsize_t> start(extent.size(), 0), count(extent);
    start[0] = a.rows_on_disk;
    count[0] = new_rows;
    H5::DataSpace file_space = a.dataset->getSpace();
    file_space.selectHyperslab(H5S_SELECT_SET, count.data(), start.data());
    const H5::DataSpace memory_space(static_cast<int>(count.size()), count.data());
    a.dataset->write(a.pending.data(), H5::PredType::NATIVE_DOUBLE, memory_space, file_space);
  });
  a.rows_on_disk += a.pending.size() / a.row_size;
  a.pending.clear();
}

void flush_file(const FileState& s) {
  guarded(s.path, "flush", "/", [&] { s.file.flush(H5F_SCOPE_GLOBAL); });
}

}  // namespace

// ---- detail::FileState --------------------------------------------------------------------

void detail::FileState::flush() {
  for (const auto& a : appendables)
    drain(*a);
  flush_file(*this);
}

void detail::FileState::close() {
  if (closed) return;
  closed = true;
  // Close even when the last flush fails, then report that failure.
  std::exception_ptr flush_error;
  if (writable) {
    try {
      flush();
    } catch (...) {
      flush_error = std::current_exception();
    }
  }
  guarded(path, "close", "/", [&] {
    appendables.clear();  // their DataSet ids must go before the file id for H5Fclose to close
    file.close();
  });
  if (flush_error) std::rethrow_exception(flush_error);
}

detail::FileState::~FileState() {
  try {
    close();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
}

// ---- AppendableDataset --------------------------------------------------------------------

detail::AppendState& AppendableDataset::state() const {
  if (!state_) throw H5Error("HDF5: use of an AppendableDataset that refers to no dataset");
  return *state_;
}

void AppendableDataset::append(const double* row) {
  AppendState& a = state();
  if (!row) fail(a.file->path, "append", a.path, "null row");
  a.pending.insert(a.pending.end(), row, row + a.row_size);
  if (a.pending.size() * sizeof(double) > kMaxPendingBytes) a.file->flush();
}

void AppendableDataset::append(double value) {
  const AppendState& a = state();
  if (a.row_size != 1)
    fail(a.file->path, "append", a.path,
         "rows have shape " + shape_text(a.row_shape) + ", not a single value");
  append(&value);
}

std::uint64_t AppendableDataset::rows() const {
  const AppendState& a = state();
  return a.rows_on_disk + a.pending.size() / a.row_size;
}

const Dims& AppendableDataset::row_shape() const {
  return state().row_shape;
}
const std::string& AppendableDataset::path() const {
  return state().path;
}

// ---- File ---------------------------------------------------------------------------------

File::File(std::unique_ptr<detail::FileState> state) : state_(std::move(state)) {}
File::File(File&&) noexcept = default;
File& File::operator=(File&&) noexcept = default;
File::~File() = default;

detail::FileState& File::state() const {
  if (!state_) throw H5Error("HDF5: use of a closed or moved-from File");
  return *state_;
}

namespace {

std::unique_ptr<FileState> open_file(const std::string& path, const char* operation, unsigned flags,
                                     bool must_exist, Sharing sharing = Sharing::locked) {
  std::error_code ec;
  if (must_exist && !std::filesystem::exists(path, ec)) fail(path, operation, "/", "no such file");
  return guarded(path, operation, "/", [&] {
    H5::FileAccPropList access;
    if (sharing == Sharing::readable && H5Pset_file_locking(access.getId(), false, true) < 0)
      throw H5::PropListIException("H5Pset_file_locking", "cannot switch the file lock off");
    return std::make_unique<FileState>(path, flags, access);
  });
}

}  // namespace

File File::create(const std::string& path, Sharing sharing) {
  File f(open_file(path, "create", H5F_ACC_TRUNC, false, sharing));
  f.state_->flush();  // the empty file is consistent on disk from the start
  return f;
}

File File::open_read(const std::string& path) {
  return File(open_file(path, "open_read", H5F_ACC_RDONLY, true));
}

File File::open_write(const std::string& path, Sharing sharing) {
  return File(open_file(path, "open_write", H5F_ACC_RDWR, true, sharing));
}

bool File::exists(const std::string& path) const {
  const FileState& s = state();
  return guarded(s.path, "exists", normalise(path),
                 [&] { return object_type(s.file, components(path)) != H5O_TYPE_UNKNOWN; });
}

bool File::is_group(const std::string& path) const {
  const FileState& s = state();
  return guarded(s.path, "is_group", normalise(path),
                 [&] { return object_type(s.file, components(path)) == H5O_TYPE_GROUP; });
}

void File::truncate(const std::string& path, std::uint64_t rows) {
  FileState& s = state();
  const char* op = "truncate";
  const auto parts = components(path);
  const std::string where = join(parts, parts.size());
  require_writable(s, op, where);
  AppendState* a = find_appendable(s, where);
  if (a && !a->pending.empty()) fail(s.path, op, where, "has rows not yet flushed");
  guarded(s.path, op, where, [&] {
    if (object_type(s.file, parts) != H5O_TYPE_DATASET) fail(s.path, op, where, "no such dataset");
    H5::DataSet d = s.file.openDataSet(where);
    const H5::DataSpace space = d.getSpace();
    std::vector<hsize_t> extent(static_cast<std::size_t>(space.getSimpleExtentNdims()));
    if (extent.empty()) fail(s.path, op, where, "is a scalar, not an extendable dataset");
    space.getSimpleExtentDims(extent.data());
    if (rows > extent[0])
      fail(s.path, op, where,
           "has " + std::to_string(extent[0]) + " rows, fewer than " + std::to_string(rows));
    extent[0] = rows;
    d.extend(extent.data());
  });
  if (a) a->rows_on_disk = rows;
  s.flush();
}

void File::write_attribute(const std::string& object, const std::string& name,
                           const std::string& value) {
  write_scalar_attribute(state(), object, name, value);
}

void File::write_attribute(const std::string& object, const std::string& name, double value) {
  write_scalar_attribute(state(), object, name, value);
}

void File::write_attribute(const std::string& object, const std::string& name, std::int64_t value) {
  write_scalar_attribute(state(), object, name, value);
}

std::string File::read_string_attribute(const std::string& object, const std::string& name) const {
  const FileState& s = state();
  const char* op = "read_string_attribute";
  const std::string where = normalise(object) + "' attribute '" + name;
  return guarded(s.path, op, where, [&] {
    std::string value;
    with_object(s, op, object, false, [&](H5::H5Object& o) {
      if (!o.attrExists(name)) fail(s.path, op, where, "no such attribute");
      const H5::Attribute attribute = o.openAttribute(name);
      if (attribute.getTypeClass() != H5T_STRING) fail(s.path, op, where, "not a string");
      if (attribute.getSpace().getSimpleExtentNpoints() != 1)
        fail(s.path, op, where, "not a single string");
      attribute.read(attribute.getStrType(), value);
    });
    // A fixed-length string comes back with its NUL padding (h5py strips it too).
    value.erase(value.find_last_not_of('\0') + 1);
    return value;
  });
}

double File::read_double_attribute(const std::string& object, const std::string& name) const {
  return read_scalar_attribute<double>(state(), "read_double_attribute", object, name, true);
}

std::int64_t File::read_int_attribute(const std::string& object, const std::string& name) const {
  return read_scalar_attribute<std::int64_t>(state(), "read_int_attribute", object, name, false);
}

void File::write_dataset(const std::string& path, const std::vector<double>& data,
                         const Dims& dims) {
  write_whole(state(), "write_dataset", path, data, dims);
}

void File::write_dataset(const std::string& path, const std::vector<std::int64_t>& data,
                         const Dims& dims) {
  write_whole(state(), "write_dataset", path, data, dims);
}

void File::write_scalar(const std::string& path, double value) {
  write_scalar_dataset(state(), path, value);
}

void File::write_scalar(const std::string& path, std::int64_t value) {
  write_scalar_dataset(state(), path, value);
}

void File::write_string(const std::string& path, const std::string& value) {
  FileState& s = state();
  const auto parts = dataset_target(s, "write_string", path);
  const H5::StrType type = utf8_string_type();
  create_dataset(s, "write_string", parts, type, H5::DataSpace(H5S_SCALAR),
                 [&](const H5::DataSet& d) {
                   const char* text = value.c_str();  // variable length: a char* per string
                   d.write(&text, type);
                 });
}

std::string File::read_string(const std::string& path) const {
  const FileState& s = state();
  const char* op = "read_string";
  const auto parts = components(path);
  const std::string where = join(parts, parts.size());
  return guarded(s.path, op, where, [&] {
    if (object_type(s.file, parts) != H5O_TYPE_DATASET) fail(s.path, op, where, "no such dataset");
    const H5::DataSet dataset = s.file.openDataSet(where);
    if (dataset.getTypeClass() != H5T_STRING) fail(s.path, op, where, "not a string");
    if (dataset.getSpace().getSimpleExtentNpoints() != 1)
      fail(s.path, op, where, "not a single string");
    std::string value;
    dataset.read(value, dataset.getStrType());
    value.erase(value.find_last_not_of('\0') + 1);
    return value;
  });
}

bool File::remove(const std::string& path) {
  FileState& s = state();
  const char* op = "remove";
  const auto parts = components(path);
  const std::string where = join(parts, parts.size());
  require_writable(s, op, where);
  if (parts.empty()) fail(s.path, op, where, "the root cannot be removed");
  for (const auto& a : s.appendables)
    if (a->path == where || a->path.starts_with(where + "/"))
      fail(s.path, op, where, "holds the appendable dataset '" + a->path + "' of this file");
  const bool removed = guarded(s.path, op, where, [&] {
    if (object_type(s.file, parts) == H5O_TYPE_UNKNOWN) return false;
    s.file.unlink(where);
    return true;
  });
  if (removed) s.flush();
  return removed;
}

std::vector<double> File::read_doubles(const std::string& path, Dims* dims) const {
  return read_whole<double>(state(), "read_doubles", path, dims, true);
}

std::vector<std::int64_t> File::read_ints(const std::string& path, Dims* dims) const {
  return read_whole<std::int64_t>(state(), "read_ints", path, dims, false);
}

std::vector<std::string> File::list(const std::string& group) const {
  const FileState& s = state();
  const auto parts = components(group);
  return guarded(s.path, "list", join(parts, parts.size()), [&] {
    const H5::Group g = require_group(s, "list", parts, parts.size(), false);
    std::vector<std::string> names;
    const hsize_t n = g.getNumObjs();
    for (hsize_t i = 0; i < n; ++i)
      names.push_back(g.getObjnameByIdx(i));
    std::sort(names.begin(), names.end());
    return names;
  });
}

AppendableDataset File::appendable(const std::string& path, const Dims& row_shape) {
  FileState& s = state();
  const char* op = "appendable";
  const auto parts = components(path);
  const std::string where = join(parts, parts.size());
  require_writable(s, op, where);
  if (parts.empty()) fail(s.path, op, where, "the root is a group, not a dataset");
  for (const std::uint64_t d : row_shape)
    if (d == 0) fail(s.path, op, where, "row_shape entries must be positive");
  if (AppendState* a = find_appendable(s, where)) {
    if (a->row_shape != row_shape)
      fail(s.path, op, where,
           "already appendable with rows of shape " + shape_text(a->row_shape) + ", not " +
               shape_text(row_shape));
    return AppendableDataset(a);
  }

  auto a = std::make_unique<AppendState>();
  a->file = &s;
  a->path = where;
  a->row_shape = row_shape;
  a->row_size = static_cast<std::size_t>(product(row_shape));
  const int rank = static_cast<int>(row_shape.size() + 1);
  guarded(s.path, op, where, [&] {
    H5::Group parent = require_group(s, op, parts, parts.size() - 1, true);
    const std::string& leaf = parts.back();
    if (parent.nameExists(leaf)) {
      // Continue an existing series; it must be what appendable() would have created.
      if (parent.childObjType(leaf) != H5O_TYPE_DATASET)
        fail(s.path, op, where, "exists and is not a dataset");
      a->dataset.emplace(parent.openDataSet(leaf));
      const H5::DataSpace space = a->dataset->getSpace();
      std::vector<hsize_t> extent(static_cast<std::size_t>(space.getSimpleExtentNdims()));
      std::vector<hsize_t> max_extent(extent.size());
      if (!extent.empty()) space.getSimpleExtentDims(extent.data(), max_extent.data());
      const bool shape_ok = static_cast<int>(extent.size()) == rank &&
                            std::equal(row_shape.begin(), row_shape.end(), extent.begin() + 1) &&
                            max_extent[0] == H5S_UNLIMITED;
      if (!shape_ok || a->dataset->getTypeClass() != H5T_FLOAT)
        fail(s.path, op, where,
             "exists and is not an extendable dataset of doubles with rows of shape " +
                 shape_text(row_shape));
      a->rows_on_disk = extent[0];
    } else {
      const std::uint64_t row_bytes = a->row_size * sizeof(double);
      const std::uint64_t chunk_rows =
          std::clamp<std::uint64_t>(kChunkBytes / row_bytes, 1, kMaxChunkRows);
      std::vector<hsize_t> extent{0}, max_extent{H5S_UNLIMITED}, chunk{chunk_rows};
      for (const std::uint64_t d : row_shape) {
        extent.push_back(d);
        max_extent.push_back(d);
        chunk.push_back(d);
      }
      H5::DSetCreatPropList properties;
      properties.setChunk(rank, chunk.data());
      const H5::DataSpace space(rank, extent.data(), max_extent.data());
      a->dataset.emplace(parent.createDataSet(leaf, H5::PredType::IEEE_F64LE, space, properties));
    }
  });
  s.appendables.push_back(std::move(a));
  s.flush();
  return AppendableDataset(s.appendables.back().get());
}

void File::flush() {
  FileState& s = state();
  if (s.writable) s.flush();  // a read-only file has nothing to write
}

void File::close() {
  if (!state_) return;
  // Release the state even if closing throws: the file cannot be used afterwards either way.
  std::unique_ptr<FileState> s = std::move(state_);
  s->close();
}

const std::string& File::path() const {
  static const std::string none;
  return state_ ? state_->path : none;
}

}  // namespace fiberdem::h5
