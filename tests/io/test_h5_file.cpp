// The HDF5 layer: round trips of attributes and datasets, groups on demand, overwrite,
// listing, appendable series, error messages, and files surviving SIGKILL after flush().
//
// Values are compared exactly: doubles and int64 are stored in their own binary formats
// (IEEE binary64, two's-complement int64), so a round trip must return the same bits.
#include <H5Cpp.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "io/h5_file.h"

namespace fs = std::filesystem;
using namespace fiberdem;
using h5::Dims;
using h5::File;
using h5::H5Error;

namespace {

// A fresh folder under the system temporary directory, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::random_device random;
    path_ = fs::temp_directory_path() /
            ("fiberdem-h5-test-" + std::to_string(::getpid()) + "-" + std::to_string(random()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// Distinct, non-round values so that a misplaced element cannot pass by accident.
std::vector<double> ramp(std::size_t n, double scale) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i)
    v[i] = scale * std::sin(1.0 + 0.37 * static_cast<double>(i));
  return v;
}

// Message of the H5Error that f throws (fails the test if it throws nothing or something else).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const H5Error& e) {
    return e.what();
  }
  FAIL("no H5Error thrown");
  return {};
}

// Runs body in a forked child that must end by killing itself with SIGKILL; returns after
// the parent has checked that it did. body must not use Catch (it runs in the child).
template <class Body>
void run_killed_child(Body&& body) {
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    try {
      body();
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(4);  // body returned instead of killing itself
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  INFO("child exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1));
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(WTERMSIG(status) == SIGKILL);
}

}  // namespace

TEST_CASE("attributes round trip as string, double and int64", "[io][h5]") {
  TempDir dir;
  const std::string path = dir.file("attributes.h5");
  const std::string yaml = "name: ar25\nmaterial:\n  density: 1261.0  # σ_y, µ, ü\n";
  const double third = 1.0 / 3.0;
  const std::int64_t big = std::numeric_limits<std::int64_t>::min() + 7;
  {
    File f = File::create(path);
    f.write_attribute("/", "config", yaml);
    f.write_attribute("/provenance", "wall_seconds", third);  // group created on demand
    f.write_attribute("/provenance", "seed", big);
    f.write_attribute("/provenance", "threads", 4);  // int, through the integer template
    f.write_attribute("/provenance", "elements", std::size_t{5500});
    f.write_attribute("/provenance", "empty", std::string());
    f.write_dataset("/elements/radius", ramp(3, 1e-3), {3});
    f.write_attribute("/elements/radius", "unit", std::string("m"));  // on a dataset
    CHECK(f.read_string_attribute("/", "config") == yaml);            // before closing, too
  }
  const File f = File::open_read(path);
  CHECK(f.read_string_attribute("/", "config") == yaml);
  CHECK(f.read_double_attribute("/provenance", "wall_seconds") == third);
  CHECK(f.read_int_attribute("/provenance", "seed") == big);
  CHECK(f.read_int_attribute("/provenance", "threads") == 4);
  CHECK(f.read_int_attribute("provenance/", "elements") == 5500);   // path spelling is lenient
  CHECK(f.read_double_attribute("/provenance", "threads") == 4.0);  // integers read as doubles
  CHECK(f.read_string_attribute("/provenance", "empty").empty());
  CHECK(f.read_string_attribute("/elements/radius", "unit") == "m");
  CHECK(f.exists("/provenance"));
}

TEST_CASE("fixed-length string attributes written by other tools are read", "[io][h5]") {
  TempDir dir;
  const std::string path = dir.file("fixed.h5");
  File::create(path);
  {
    // As h5py writes numpy bytes: a fixed-length, NUL-padded string.
    H5::H5File raw(path, H5F_ACC_RDWR);
    const H5::StrType type(H5::PredType::C_S1, 16);
    const char buffer[16] = "hardening";
    H5::Group root = raw.openGroup("/");
    root.createAttribute("regime", type, H5::DataSpace(H5S_SCALAR)).write(type, buffer);
  }
  const File f = File::open_read(path);
  CHECK(f.read_string_attribute("/", "regime") == "hardening");
}

TEST_CASE("datasets round trip with their shapes", "[io][h5]") {
  TempDir dir;
  const std::string path = dir.file("datasets.h5");
  const auto series = ramp(7, 2.5);
  const auto positions = ramp(5 * 3, 0.01);
  const auto orientations = ramp(5 * 4, 1.0);
  const std::vector<std::int64_t> first{0, 10, 20, std::numeric_limits<std::int64_t>::max(),
                                        std::numeric_limits<std::int64_t>::min()};
  {
    File f = File::create(path);
    f.write_dataset("/timeseries/time", series, {7});
    f.write_dataset("/final/positions", positions, {5, 3});
    f.write_dataset("/final/orientations", orientations, {5, 4});
    f.write_dataset("/fibers/first_element", first, {5});
    f.write_dataset("/a/b/c/d/deep", ramp(2, 1.0), {2});  // four groups created on demand
    f.write_dataset("/bond_forces/0/axial_normalized", std::vector<double>{}, {0});
    f.write_dataset("/final/velocities", std::vector<double>{}, {0, 3});
  }
  const File f = File::open_read(path);
  Dims dims;
  CHECK(f.read_doubles("/timeseries/time", &dims) == series);
  CHECK(dims == Dims{7});
  CHECK(f.read_doubles("/final/positions", &dims) == positions);
  CHECK(dims == Dims{5, 3});
  CHECK(f.read_doubles("/final/orientations", &dims) == orientations);
  CHECK(dims == Dims{5, 4});
  CHECK(f.read_ints("/fibers/first_element", &dims) == first);
  CHECK(dims == Dims{5});
  CHECK(f.read_doubles("/fibers/first_element") == std::vector<double>{0, 10, 20, 0x1p63, -0x1p63});
  for (const char* group : {"/a", "/a/b", "/a/b/c", "/a/b/c/d"})
    CHECK(f.exists(group));
  CHECK(f.read_doubles("/a/b/c/d/deep") == ramp(2, 1.0));
  CHECK(f.read_doubles("/bond_forces/0/axial_normalized", &dims).empty());
  CHECK(dims == Dims{0});
  CHECK(f.read_doubles("/final/velocities", &dims).empty());
  CHECK(dims == Dims{0, 3});
}

TEST_CASE("writing again overwrites datasets and attributes, whatever their type", "[io][h5]") {
  TempDir dir;
  const std::string path = dir.file("overwrite.h5");
  {
    File f = File::create(path);
    f.write_dataset("/final/positions", ramp(12, 1.0), {4, 3});
    f.write_dataset("/final/positions", ramp(6, 2.0), {2, 3});
    f.write_dataset("/analysis/regime_code", ramp(3, 1.0), {3});
    f.write_dataset("/analysis/regime_code", std::vector<std::int64_t>{2}, {1});
    f.write_attribute("/analysis", "regime", std::string("yielding"));
    f.write_attribute("/analysis", "regime", std::string("hardening"));
    f.write_attribute("/analysis", "power_law_c", std::int64_t{1});
    f.write_attribute("/analysis", "power_law_c", 0.75);
  }
  File f = File::open_write(path);
  Dims dims;
  CHECK(f.read_doubles("/final/positions", &dims) == ramp(6, 2.0));
  CHECK(dims == Dims{2, 3});
  CHECK(f.read_ints("/analysis/regime_code") == std::vector<std::int64_t>{2});
  CHECK(f.read_string_attribute("/analysis", "regime") == "hardening");
  CHECK(f.read_double_attribute("/analysis", "power_law_c") == 0.75);
  CHECK_THROWS_AS(f.read_int_attribute("/analysis", "power_law_c"), H5Error);  // now a double
  CHECK(f.list("/analysis") == std::vector<std::string>{"regime_code"});
  // A group is never replaced by a dataset (that would delete everything under it).
  const std::string message = error_of([&] { f.write_dataset("/final", ramp(1, 1.0), {1}); });
  CHECK_THAT(message, Catch::Contains("not a dataset"));
  CHECK(f.exists("/final/positions"));
}

TEST_CASE("scalar and string datasets round trip and remove unlinks whole groups", "[io][h5]") {
  TempDir dir;
  const std::string path = dir.file("scalars.h5");
  {
    File f = File::create(path);
    f.write_scalar("/analysis/power_law_c", 0.123456789012345678);
    f.write_scalar("/analysis/fit_points", std::int64_t{-42});
    f.write_string("/analysis/regime", "transitional");
    f.write_string("/analysis/regime", "hardening");  // overwrites
    f.write_scalar("/analysis/pdf/strain", 0.25);
    f.write_dataset("/timeseries/time", ramp(3, 1.0), {3});
  }
  {
    File f = File::open_write(path);
    Dims dims{7};
    CHECK(f.read_doubles("/analysis/power_law_c", &dims) ==
          std::vector<double>{0.123456789012345678});
    CHECK(dims.empty());  // rank 0
    CHECK(f.read_ints("/analysis/fit_points") == std::vector<std::int64_t>{-42});
    // The string as another HDF5 reader sees it: scalar, variable-length UTF-8.
    {
      const H5::H5File raw(path, H5F_ACC_RDONLY);
      const H5::DataSet regime = raw.openDataSet("/analysis/regime");
      CHECK(regime.getSpace().getSimpleExtentNdims() == 0);
      const H5::StrType type = regime.getStrType();
      CHECK(type.isVariableStr());
      CHECK(type.getCset() == H5T_CSET_UTF8);
      std::string text;
      regime.read(text, type);
      CHECK(text == "hardening");
    }
    CHECK(f.remove("/analysis"));
    CHECK_FALSE(f.exists("/analysis"));
    CHECK_FALSE(f.exists("/analysis/pdf/strain"));
    CHECK_FALSE(f.remove("/analysis"));  // nothing left to remove
    CHECK(f.exists("/timeseries/time"));
    CHECK_THAT(error_of([&] { f.remove("/"); }), Catch::Contains("root"));
    f.appendable("/series/x").append(1.0);
    CHECK_THAT(error_of([&] { f.remove("/series"); }), Catch::Contains("appendable"));
    CHECK_THAT(error_of([&] { f.write_scalar("/timeseries", 1.0); }),
               Catch::Contains("not a dataset"));
  }
  File f = File::open_read(path);
  CHECK_FALSE(f.exists("/analysis"));
  CHECK_THAT(error_of([&] { File::open_read(path).remove("/timeseries"); }),
             Catch::Contains("remove"));
}

TEST_CASE("list returns sorted child names and exists sees groups and datasets", "[io][h5]") {
  TempDir dir;
  File f = File::create(dir.file("list.h5"));
  for (const char* name : {"stress_lateral", "time", "coordination", "strain", "kinetic_energy"})
    f.write_dataset(std::string("/timeseries/") + name, ramp(2, 1.0), {2});
  f.write_attribute("/snapshots/1", "time", 0.5);
  f.write_attribute("/snapshots/0", "time", 0.0);
  CHECK(f.list("/timeseries") == std::vector<std::string>{"coordination", "kinetic_energy",
                                                          "strain", "stress_lateral", "time"});
  CHECK(f.list("/") == std::vector<std::string>{"snapshots", "timeseries"});
  CHECK(f.list("/snapshots") == std::vector<std::string>{"0", "1"});
  CHECK(f.list("/snapshots/0").empty());
  CHECK(f.exists("/"));
  CHECK(f.exists("/timeseries"));
  CHECK(f.exists("/timeseries/time"));
  CHECK_FALSE(f.exists("/timeseries/positions"));
  CHECK_FALSE(f.exists("/nothing/here"));
  CHECK_FALSE(f.exists("/timeseries/time/below_a_dataset"));
  CHECK_THROWS_AS(f.list("/missing"), H5Error);
  CHECK_THROWS_AS(f.list("/timeseries/time"), H5Error);  // a dataset has no children
}

TEST_CASE("appendable scalar series keep every row across chunks and flushes", "[io][h5]") {
  TempDir dir;
  const std::string path = dir.file("scalars.h5");
  // 2500 rows cross two chunk boundaries (1024-row chunks), with flushes in between.
  const auto values = ramp(2500, 3.0);
  {
    File f = File::create(path);
    h5::AppendableDataset time = f.appendable("/timeseries/time");
    CHECK(f.exists("/timeseries/time"));  // created at once, shape (0,)
    Dims dims;
    CHECK(f.read_doubles("/timeseries/time", &dims).empty());
    CHECK(dims == Dims{0});
    for (std::size_t i = 0; i < values.size(); ++i) {
      time.append(values[i]);
      if (i % 700 == 699) f.flush();
    }
    CHECK(time.rows() == 2500);
    CHECK(time.path() == "/timeseries/time");
    // Read through the same File: flushed and pending rows together.
    CHECK(f.read_doubles("/timeseries/time", &dims) == values);
    CHECK(dims == Dims{2500});
    // A second call returns the same series.
    CHECK(f.appendable("timeseries/time").rows() == 2500);
  }  // the destructor writes the pending rows
  const File f = File::open_read(path);
  Dims dims;
  CHECK(f.read_doubles("/timeseries/time", &dims) == values);
  CHECK(dims == Dims{2500});
}

TEST_CASE("appendable series of N x 3 rows read back as samples x N x 3", "[io][h5]") {
  TempDir dir;
  const std::string path = dir.file("rows.h5");
  const std::uint64_t n = 5, samples = 12;
  const auto values = ramp(samples * n * 3, 0.02);
  {
    File f = File::create(path);
    auto positions = f.appendable("/timeseries/positions", {n, 3});
    auto time = f.appendable("/timeseries/time");
    for (std::uint64_t k = 0; k < samples; ++k) {
      positions.append(values.data() + k * n * 3);
      time.append(0.001 * static_cast<double>(k));
      f.flush();
    }
    CHECK(positions.rows() == samples);
    CHECK(positions.row_shape() == Dims{n, 3});
  }
  File f = File::open_write(path);
  Dims dims;
  CHECK(f.read_doubles("/timeseries/positions", &dims) == values);
  CHECK(dims == Dims{samples, n, 3});

  // Reopened for writing, the series continues after its rows.
  auto positions = f.appendable("/timeseries/positions", {n, 3});
  CHECK(positions.rows() == samples);
  positions.append(values.data());
  f.close();
  const File g = File::open_read(path);
  const auto all = g.read_doubles("/timeseries/positions", &dims);
  CHECK(dims == Dims{samples + 1, n, 3});
  CHECK(std::vector<double>(all.end() - n * 3, all.end()) ==
        std::vector<double>(values.begin(), values.begin() + n * 3));
}

TEST_CASE("misuse of appendable series is refused with a message", "[io][h5]") {
  TempDir dir;
  File f = File::create(dir.file("misuse.h5"));
  auto positions = f.appendable("/timeseries/positions", {4, 3});
  CHECK_THAT(error_of([&] { positions.append(1.0); }), Catch::Contains("(4, 3)"));
  CHECK_THAT(error_of([&] {
               f.appendable("/timeseries/positions", {5, 3});
             }),
             Catch::Contains("already appendable"));
  CHECK_THAT(error_of([&] {
               f.write_dataset("/timeseries/positions", ramp(12, 1.0), {1, 4, 3});
             }),
             Catch::Contains("appendable"));
  CHECK_THAT(error_of([&] { f.appendable("/bad", {0, 3}); }), Catch::Contains("positive"));
  f.write_dataset("/final/positions", ramp(12, 1.0), {4, 3});
  CHECK_THAT(error_of([&] { f.appendable("/final/positions", {3}); }),
             Catch::Contains("not an extendable dataset"));
  CHECK_THROWS_AS(h5::AppendableDataset().append(1.0), H5Error);
}

TEST_CASE("errors are H5Error naming the file, the object and the operation", "[io][h5]") {
  TempDir dir;
  const std::string missing = dir.file("missing.h5");
  std::string message = error_of([&] { File::open_read(missing); });
  CHECK_THAT(message, Catch::Contains(missing) && Catch::Contains("open_read"));
  CHECK_THAT(error_of([&] { File::open_write(missing); }), Catch::Contains(missing));

  const std::string text = dir.file("not_hdf5.h5");
  std::ofstream(text) << "name: not an HDF5 file\n";
  CHECK_THAT(error_of([&] { File::open_read(text); }), Catch::Contains(text));

  const std::string path = dir.file("errors.h5");
  {
    File f = File::create(path);
    f.write_dataset("/timeseries/time", ramp(3, 1.0), {3});
    message = error_of([&] { f.read_doubles("/timeseries/strain"); });
    CHECK_THAT(message, Catch::Contains(path) && Catch::Contains("read_doubles") &&
                            Catch::Contains("/timeseries/strain"));
    CHECK_THAT(error_of([&] {
                 f.write_dataset("/x", ramp(5, 1.0), {2, 3});
               }),
               Catch::Contains("(2, 3)"));
    CHECK_THAT(error_of([&] { f.write_dataset("/x", ramp(1, 1.0), {}); }),
               Catch::Contains("at least one"));
    CHECK_THAT(error_of([&] { f.read_ints("/timeseries/time"); }), Catch::Contains("not integer"));
    message = error_of([&] { f.read_string_attribute("/timeseries", "unit"); });
    CHECK_THAT(message, Catch::Contains("/timeseries") && Catch::Contains("unit"));
    CHECK_THAT(error_of([&] { f.read_double_attribute("/nowhere", "x"); }),
               Catch::Contains("/nowhere"));
    CHECK_THAT(error_of([&] { f.write_dataset("/timeseries/time/x", ramp(1, 1.0), {1}); }),
               Catch::Contains("not a group"));
  }
  File f = File::open_read(path);
  CHECK_THAT(error_of([&] { f.write_attribute("/", "x", 1.0); }), Catch::Contains("read-only"));
  CHECK_THAT(error_of([&] { f.appendable("/y"); }), Catch::Contains("read-only"));
  f.close();
  CHECK_THROWS_AS(f.exists("/"), H5Error);
  CHECK(f.path().empty());
}

TEST_CASE("a file killed by SIGKILL after flush() shows every flushed row", "[io][h5][crash]") {
  TempDir dir;
  const std::string path = dir.file("killed.h5");
  const std::uint64_t n = 4, flushed = 2500, unflushed = 100;
  const auto scalars = ramp(flushed + unflushed, 1.0);
  const auto rows = ramp((flushed + unflushed) * n * 3, 0.01);
  run_killed_child([&] {
    File f = File::create(path);
    f.write_attribute("/", "config", std::string("name: killed\n"));
    auto time = f.appendable("/timeseries/time");
    auto positions = f.appendable("/timeseries/positions", {n, 3});
    for (std::uint64_t k = 0; k < flushed + unflushed; ++k) {
      time.append(scalars[k]);
      positions.append(rows.data() + k * n * 3);
      if ((k + 1) % 500 == 0) f.flush();  // the last flush is after row 2500
    }
    // Rows 2501..2600 are pending; then the process dies without closing anything.
    ::raise(SIGKILL);
  });
  const File f = File::open_read(path);
  CHECK(f.read_string_attribute("/", "config") == "name: killed\n");
  Dims dims;
  CHECK(f.read_doubles("/timeseries/time", &dims) ==
        std::vector<double>(scalars.begin(), scalars.begin() + flushed));
  CHECK(dims == Dims{flushed});
  CHECK(f.read_doubles("/timeseries/positions", &dims) ==
        std::vector<double>(rows.begin(), rows.begin() + flushed * n * 3));
  CHECK(dims == Dims{flushed, n, 3});
}

TEST_CASE("pending rows beyond the memory bound are flushed by append itself", "[io][h5][crash]") {
  TempDir dir;
  const std::string path = dir.file("bounded.h5");
  const std::uint64_t n = 1024;
  const std::size_t row_bytes = n * 3 * sizeof(double);
  // append() flushes at the first row that takes the pending bytes above the bound.
  const std::uint64_t drained = h5::kMaxPendingBytes / row_bytes + 1;
  run_killed_child([&] {
    File f = File::create(path);
    auto positions = f.appendable("/timeseries/positions", {n, 3});
    std::vector<double> row(n * 3);
    for (std::uint64_t k = 0; k < drained + 10; ++k) {
      row[0] = static_cast<double>(k);
      positions.append(row.data());
    }
    ::raise(SIGKILL);  // never called flush()
  });
  const File f = File::open_read(path);
  Dims dims;
  const auto values = f.read_doubles("/timeseries/positions", &dims);
  REQUIRE(dims == Dims{drained, n, 3});
  CHECK(values[(drained - 1) * n * 3] == static_cast<double>(drained - 1));
}
