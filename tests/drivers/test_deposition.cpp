// triaxial.preparation: deposition through the real binary: a small packing falls under
// gravity in the fixed box, comes to rest on the bottom wall (the deposition's criteria),
// and is then confined and compressed as usual. The run prepares and completes; its result
// is bit-identical on 1 and 2 threads, and a run interrupted in the middle of the deposition
// and continued on the other thread count gives the same file again.
#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "io/h5_file.h"
#include "tests/result_comparison.h"
#include "tests/test_support.h"

using fiberdem::test::run_fiberdem;
using fiberdem::test::TempDir;
namespace fs = std::filesystem;
namespace h5 = fiberdem::h5;

namespace {

// 40 fibers of AR 4 in two elements (bonds and joints) in a 25 mm box at solid fraction 0.1:
// they fall ~20 mm, about 0.1 s, and settle under the preparation damping; then 10 kPa and a
// fast compression to 5 %. A few seconds on one thread.
const char* kDeposition = R"(name: deposition
experiment: triaxial
seed: 3
contact: {friction: 0.4}
fibers: {diameter: 2.4e-3, aspect_ratio: 4, elements_per_fiber: 2, count: 40}
triaxial:
  confining_pressure: 1.0e4
  initial_solid_fraction: 0.1
  compression_strain_rate: 4.0
  final_strain: 0.05
  preparation_damping: 20.0
  preparation: deposition
output:
  sample_strain: 0.01
  snapshot_strain: 0
  thermo_interval: 100000
)";

std::string shell_arg(const fs::path& p) {
  return fmt::format("'{}'", p.string());
}

}  // namespace

TEST_CASE(
    "a deposition comes to rest on the bottom wall, then prepares and compresses; "
    "bit-identical on 1 and 2 threads and through a restart taken during the deposition",
    "[drivers][triaxial][deposition][restart]") {
  TempDir tmp;
  const std::string config = tmp.write("deposition.yaml", kDeposition);
  auto run = [&](const std::string& args) {
    const auto r = run_fiberdem(fmt::format("run {} --quiet {}", shell_arg(config), args));
    INFO(r.output);
    return r.exit_code;
  };
  REQUIRE(run(fmt::format("--threads 1 --out {}", shell_arg(tmp.path() / "one"))) == 0);
  const h5::File one = h5::File::open_read((tmp.path() / "one/deposition.h5").string());
  CHECK(one.read_string_attribute("/provenance", "status") == "completed");

  // The deposition ended at rest, before the servo preparation, and left a bed denser than
  // the dilute start and looser than the confined packing.
  const double dt = one.read_double_attribute("/provenance", "time_step");
  const double deposited = one.read_double_attribute("/provenance", "deposition_time");
  const double prepared = one.read_double_attribute("/provenance", "preparation_time");
  const double phi_bed = one.read_double_attribute("/provenance", "deposition_solid_fraction");
  const double height = one.read_double_attribute("/provenance", "deposition_height");
  const double side = one.read_double_attribute("/provenance", "initial_box_side");
  const std::vector<double> phi = one.read_doubles("/timeseries/solid_fraction");
  INFO("deposition " << deposited << " s, preparation " << prepared << " s, bed phi " << phi_bed
                     << ", height " << height << " m of " << side << ", prepared phi "
                     << phi.front());
  // Falling the box height takes sqrt(2 L/g) at least.
  CHECK(deposited > std::sqrt(2.0 * (side - height) / 9.81));
  CHECK(deposited < prepared);
  CHECK(height < 0.5 * side);
  CHECK(phi_bed > 0.2);
  CHECK(phi.front() > phi_bed * 0.99);  // confinement does not loosen it
  const std::vector<double> bed = one.read_doubles("/deposition/bed_height");
  const std::vector<double> ke = one.read_doubles("/deposition/kinetic_energy");
  REQUIRE(bed.size() >= 3);
  REQUIRE(ke.size() == bed.size());
  CHECK(bed.back() < 0.5 * bed.front());  // it fell
  // At rest: the last record's kinetic energy far below the fall's largest.
  CHECK(ke.back() < 1e-3 * *std::max_element(ke.begin(), ke.end()));

  // 2 threads.
  REQUIRE(run(fmt::format("--threads 2 --out {}", shell_arg(tmp.path() / "two"))) == 0);
  {
    const h5::File two = h5::File::open_read((tmp.path() / "two/deposition.h5").string());
    CHECK(fiberdem::test::compare_results(one, two) >= 20);
  }

  // Interrupted half-way through the deposition on 2 threads, continued on 1.
  const fs::path cut = tmp.path() / "cut";
  const auto half = static_cast<std::uint64_t>(std::llround(0.5 * deposited / dt));
  REQUIRE(run(fmt::format("--threads 2 --out {} --stop-at-step {}", shell_arg(cut), half)) == 3);
  {
    const h5::File c = h5::File::open_read((cut / "deposition.checkpoint.h5").string());
    CHECK(c.read_int_attribute("/triaxial", "depositing") == 1);
    CHECK(c.read_int_attribute("/simulation", "steps") == static_cast<std::int64_t>(half));
  }
  const auto resumed = run_fiberdem(fmt::format("run --restart {} --quiet --threads 1",
                                                shell_arg(cut / "deposition.checkpoint.h5")));
  INFO(resumed.output);
  REQUIRE(resumed.exit_code == 0);
  const h5::File three = h5::File::open_read((cut / "deposition.h5").string());
  CHECK(three.read_int_attribute("/provenance", "restarts") == 1);
  CHECK(fiberdem::test::compare_results(one, three) >= 20);
  CHECK(three.read_double_attribute("/provenance", "deposition_solid_fraction") == phi_bed);
}
