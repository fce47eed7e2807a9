// Same config and seed give bit-identical result files on 1, 2, 3 and 4 threads: every
// dataset of the result is compared bit for bit (run through the real binary, as users run
// it). Three threads split every range unevenly, four run more threads than this machine's
// two cores: neither may change a bit.
#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <omp.h>

#include <cstring>

#include "core/reorder.h"
#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "io/h5_file.h"
#include "tests/drivers/crossed_pile.h"
#include "tests/same_bits.h"
#include "tests/test_support.h"

using namespace fiberdem;
using fiberdem::test::run_fiberdem;
using fiberdem::test::same_bits;
using fiberdem::test::TempDir;

namespace {

// A crossed pile of 100 fibers of 12 elements (1200 elements, more than the threshold at
// which loops go parallel) in 5 layers whose spacing is slightly below the diameter, so
// contacts start at once; they fall onto a frictional floor under gravity with loads,
// spin, global and bond damping. Every force pass runs split between the threads. A small
// skin makes the list rebuild every few tens of steps, and 0.008 s are over 600 steps, so the
// run drivers' reorderings (every kRunReorderInterval steps, at a rebuild) happen during the
// run.
std::string scene_text() {
  return test::loaded_pile_yaml("threads", "output: {sample_time: 1.0e-3}\n");
}

void compare_group(const h5::File& a, const h5::File& b, const std::string& group, int& compared) {
  const auto names = a.list(group);
  REQUIRE(names == b.list(group));
  for (const std::string& name : names) {
    const std::string path = group + "/" + name;
    INFO(path);
    h5::Dims da, db;
    std::vector<double> x, y;
    try {
      x = a.read_doubles(path, &da);
      y = b.read_doubles(path, &db);
    } catch (const h5::H5Error&) {
      const auto ix = a.read_ints(path, &da), iy = b.read_ints(path, &db);
      CHECK(ix == iy);
      CHECK(da == db);
      ++compared;
      continue;
    }
    REQUIRE(da == db);
    REQUIRE(x.size() == y.size());
    CHECK(fiberdem::test::same_bits(x, y));
    ++compared;
  }
}

}  // namespace

constexpr int kThreadCounts[] = {1, 2, 3, 4};

TEST_CASE("result files are bit-identical on 1 to 4 threads, with reorderings",
          "[drivers][determinism]") {
  TempDir tmp;
  const std::string config = tmp.write("threads.yaml", scene_text());
  for (int threads : kThreadCounts) {
    const auto r = run_fiberdem(fmt::format("run '{}' --quiet --threads {} --out '{}/t{}'", config,
                                            threads, tmp.path().string(), threads));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
  }
  const h5::File one = h5::File::open_read((tmp.path() / "t1/threads.h5").string());
  CHECK(one.read_int_attribute("/provenance", "threads") == 1);
  for (int threads : kThreadCounts) {
    if (threads == 1) continue;
    INFO(threads << " threads against 1");
    const h5::File other =
        h5::File::open_read((tmp.path() / fmt::format("t{}/threads.h5", threads)).string());
    CHECK(other.read_int_attribute("/provenance", "threads") == threads);
    int compared = 0;
    for (const char* group : {"/timeseries", "/final", "/fibers", "/elements"})
      compare_group(one, other, group, compared);
    CHECK(compared >= 10);
  }
  // The run really moved: the last positions differ from the first.
  const auto x = one.read_doubles("/timeseries/positions");
  const std::size_t row = 100 * 12 * 3;
  CHECK(std::memcmp(x.data(), x.data() + x.size() - row, row * sizeof(double)) != 0);
  // The runs were reordered: the same scene, stepped as the driver does, reorders before
  // its end.
  Simulation sim(parse_experiment(scene_text(), "threads.yaml"));
  sim.set_reorder_interval(kRunReorderInterval);
  const std::uint64_t total = steps_for(0.008, sim.time_step());
  while (sim.reorders() == 0 && sim.steps_done() < total)
    sim.step();
  INFO("steps " << total << ", first reordering at step " << sim.steps_done());
  CHECK(sim.reorders() >= 1);
}

TEST_CASE("runs with spatial reorderings are bit-identical on 1 to 4 threads",
          "[drivers][determinism][reorder]") {
  ExperimentConfig config = parse_experiment(scene_text(), "threads.yaml");
  // A small skin: the list rebuilds every few tens of steps, each time with a reordering
  // once 20 steps have passed since the last.
  config.numerics.neighbor_skin = 2e-6;
  const int saved = omp_get_max_threads();
  std::vector<ElementStore> finals;
  std::vector<std::uint64_t> reorders;
  for (int threads : kThreadCounts) {
    omp_set_num_threads(threads);
    Simulation sim(config);
    sim.set_reorder_interval(20);
    for (int k = 0; k < 400; ++k)
      sim.step();
    finals.push_back(sim.elements());
    reorders.push_back(sim.reorders());
  }
  omp_set_num_threads(saved);
  INFO("reorders " << reorders[0]);
  REQUIRE(reorders[0] >= 3);
  const ElementStore& one = finals[0];
  for (std::size_t t = 1; t < finals.size(); ++t) {
    INFO(kThreadCounts[t] << " threads against 1");
    const ElementStore& other = finals[t];
    CHECK(reorders[t] == reorders[0]);
    CHECK(same_bits(one.id, other.id));
    CHECK(same_bits(one.position, other.position));
    CHECK(same_bits(one.orientation, other.orientation));
    CHECK(same_bits(one.velocity, other.velocity));
    CHECK(same_bits(one.angular_velocity, other.angular_velocity));
    CHECK(same_bits(one.force, other.force));
    CHECK(same_bits(one.torque, other.torque));
  }
  // The reorderings really permuted the store.
  bool permuted = false;
  for (std::size_t k = 0; k < one.id.size(); ++k)
    permuted = permuted || one.id[k] != static_cast<std::int64_t>(k);
  CHECK(permuted);
}
