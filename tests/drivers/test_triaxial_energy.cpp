// The energy balance and the interpenetration monitor of a triaxial compression, through
// the real binary: 75 fibers of 4 elements (bonds, joints and their contact terms, walls
// servo-controlled and moving) compressed to strain 0.15. Over the compression the work of
// the walls must equal the change of the stored energies plus the dissipation (docs/physics.md,
// section 7) to 2 %: the balance leaves over -1.1 % of the work here, of which halving the
// time step removes a tenth (the ledger's first-order damping estimate); the rest is the work
// of the normal law's configuration-dependent R* and line chord, which no potential holds.
// No fiber may pass through another: the overlap stays far below the r_i + r_j = d a
// crossing needs (0.14 d here at 10 kPa; bound 0.25 d), and no pair changes sides.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "io/h5_file.h"
#include "tests/test_support.h"

using namespace fiberdem;
using fiberdem::test::run_fiberdem;
using fiberdem::test::TempDir;

TEST_CASE("a triaxial compression closes its energy balance and no fiber crosses another",
          "[drivers][triaxial][energy]") {
  TempDir tmp;
  const std::string config = tmp.write("energy.yaml", R"(name: energy
experiment: triaxial
seed: 3
contact: {friction: 0.4}
fibers: {diameter: 2.4e-3, aspect_ratio: 8, elements_per_fiber: 4, count: 75}
triaxial:
  confining_pressure: 1.0e4
  initial_solid_fraction: 0.1
  compression_strain_rate: 2.0
  final_strain: 0.15
  preparation_damping: 20.0
output:
  sample_strain: 0.005
  snapshot_strain: 0
  thermo_interval: 100000
  energy_balance: true
)");
  const auto r = run_fiberdem(
      fmt::format("run '{}' --quiet --threads 2 --out '{}'", config, tmp.path().string()));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const h5::File f = h5::File::open_read((tmp.path() / "energy.h5").string());
  auto series = [&](const std::string& name) {
    return f.read_doubles("/timeseries/energy/" + name);
  };
  const auto work = series("boundary_work");
  const std::size_t last = work.size() - 1;
  REQUIRE(last > 10);
  auto change = [&](const std::string& name) {
    const auto v = series(name);
    return v[last] - v[0];
  };
  const double supplied = change("boundary_work") + change("load_work");
  const double stored = change("kinetic") + change("bond_elastic") + change("contact_elastic") +
                        change("gravity_potential");
  const double dissipated = change("contact_damping") + change("friction") +
                            change("bond_damping") + change("global_damping");
  INFO("walls " << supplied << " J, stored " << stored << " J, dissipated " << dissipated
                << " J (friction " << change("friction") << ")");
  CHECK(supplied > 0.0);
  CHECK(change("friction") > 0.0);
  CHECK(change("global_damping") == 0.0);  // the compression is undamped
  CHECK(std::abs(supplied - stored - dissipated) <= 0.02 * supplied);

  const auto overlap = f.read_doubles("/timeseries/overlap_max");
  const auto flips = f.read_doubles("/timeseries/crossing_flips");
  REQUIRE(overlap.size() == work.size());
  double largest = 0.0;
  for (double x : overlap)
    largest = std::max(largest, x);
  INFO("largest overlap " << largest << " d");
  CHECK(largest > 0.0);
  CHECK(largest < 0.25);
  CHECK(flips.back() == 0.0);
}
