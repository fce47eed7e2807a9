// Result files do not depend on the spatial reordering of the store: per-element data are
// written in the order of the stable ids (the set-up order), and the physics does not
// depend on the store order beyond round-off. The same scene is run with and without
// reorderings and written through ResultWriter; topology and radii must match exactly,
// positions, polylines and bond forces to round-off.
#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <cmath>

#include "drivers/measurements.h"
#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "io/h5_file.h"
#include "io/result_writer.h"
#include "tests/drivers/crossed_pile.h"
#include "tests/test_support.h"

using namespace fiberdem;
using fiberdem::test::TempDir;

namespace {

// Three layers of crossed fibers of 6 elements falling onto a floor, listed so that the
// Morton order of their centroids differs from the listing (rows alternate in y).
std::string scene_text() {
  const std::string top = R"(experiment: scene
name: reorder_output
duration: 0.002
gravity: [0, 0, -9.81]
material: {bond_damping: 0.2, restitution: 0.6}
contact: {friction: 0.8, wall_friction: 0.4}
numerics: {neighbor_skin: 2.0e-6}
)";
  return test::crossed_pile_yaml(top, 3, 10, 6, 0.03, [](int, int k) {
    return test::PileFiber{
        static_cast<double>(k % 2 ? 9 - k : k), 1e-4 * (k % 3),
        fmt::format("velocity: [0.01, 0, -0.02], angular_velocity: [{}, 0.5, 0]", 1.0 * (k % 4))};
  });
}

struct Written {
  std::vector<std::int64_t> first;
  std::vector<double> radius, half_length, positions, final_positions, polyline, bonds;
  std::uint64_t reorders = 0;
};

Written run(const std::string& dir, std::uint64_t reorder_interval) {
  const ExperimentConfig config = parse_experiment(scene_text(), "reorder_output.yaml");
  Simulation sim(config);
  sim.set_reorder_interval(reorder_interval);
  const std::string path = dir + "/out.h5";
  {
    ResultWriter out(path, config.yaml, Provenance{});
    for (int k = 0; k < 300; ++k) {
      sim.step();
      if (k % 100 == 99) out.append_positions(sim.elements());
    }
    out.write_final_state(sim.elements());
    // Written at the end, from the store as the reorderings left it.
    out.write_topology(sim.elements());
    const std::vector<double> pts = fiber_polyline_points(sim.elements());
    out.write_dataset("/check/polyline", pts, {pts.size()});
    const std::vector<double> fb = normalized_bond_forces(sim);
    out.write_dataset("/check/bonds", fb, {fb.size()});
    out.flush();
  }
  const h5::File f = h5::File::open_read(path);
  Written w;
  w.first = f.read_ints("/fibers/first_element");
  w.radius = f.read_doubles("/elements/radius");
  w.half_length = f.read_doubles("/elements/half_length");
  w.positions = f.read_doubles("/timeseries/positions");
  w.final_positions = f.read_doubles("/final/positions");
  w.polyline = f.read_doubles("/check/polyline");
  w.bonds = f.read_doubles("/check/bonds");
  w.reorders = sim.reorders();
  return w;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    worst = std::max(worst, std::abs(a[k] - b[k]));
  return worst;
}

}  // namespace

TEST_CASE("a run with reorderings writes per-element data in id order", "[drivers][reorder]") {
  TempDir tmp;
  std::filesystem::create_directories(tmp.path() / "plain");
  std::filesystem::create_directories(tmp.path() / "reordered");
  const Written plain = run((tmp.path() / "plain").string(), 0);
  const Written reordered = run((tmp.path() / "reordered").string(), 20);
  REQUIRE(plain.reorders == 0);
  REQUIRE(reordered.reorders >= 3);
  CHECK(reordered.first == plain.first);
  CHECK(reordered.radius == plain.radius);
  CHECK(reordered.half_length == plain.half_length);
  REQUIRE(reordered.positions.size() == plain.positions.size());
  REQUIRE(reordered.final_positions.size() == plain.final_positions.size());
  REQUIRE(reordered.polyline.size() == plain.polyline.size());
  REQUIRE(reordered.bonds.size() == plain.bonds.size());
  // Positions are O(0.03 m); the reordered run sums contact forces in another slot order,
  // so it differs by round-off (~1e-18 m per step), amplified by the violent start of this
  // overlapping pile but not to 1e-12 m in 300 steps: 1e-12 m fails for a permuted element
  // (off by >= 1e-3 m, the fiber spacing) and for any order-dependent decision, like the
  // joint hand-off picking another candidate's spring (which gave 2e-6 m after 44 steps
  // before it was fixed).
  const double dx = largest_difference(reordered.positions, plain.positions);
  const double dfinal = largest_difference(reordered.final_positions, plain.final_positions);
  const double dpoly = largest_difference(reordered.polyline, plain.polyline);
  INFO("position differences " << dx << " " << dfinal << " " << dpoly);
  CHECK(dx < 1e-12);
  CHECK(dfinal < 1e-12);
  CHECK(dpoly < 1e-12);
  // Bond forces (normalised by E A, ~1e-6 here): round-off of the same positions, relative
  // to the largest force.
  double largest = 0.0;
  for (double b : plain.bonds)
    largest = std::max(largest, std::abs(b));
  CHECK(largest_difference(reordered.bonds, plain.bonds) <= 1e-6 * largest);
}
