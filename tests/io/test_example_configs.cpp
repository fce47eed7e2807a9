// Every shipped configuration file loads, and the YAML an experiment records as "what ran"
// (ExperimentConfig::yaml, written into each result file) reproduces the same experiment.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "io/config_parser.h"

using namespace fiberdem;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> shipped_configs() {
  std::vector<std::string> paths;
  for (const auto& entry : fs::recursive_directory_iterator(FIBERDEM_SOURCE_DIR "/configs"))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

// Field by field, exactly: the emitted YAML keeps every scalar as written, so the round
// trip reads the same text and must give bit-identical numbers.
void check_same(const ExperimentConfig& a, const ExperimentConfig& b) {
  CHECK(a.name == b.name);
  CHECK(a.experiment == b.experiment);
  CHECK(a.seed == b.seed);
  CHECK(a.threads == b.threads);
  CHECK(a.material.density == b.material.density);
  CHECK(a.material.youngs_modulus == b.material.youngs_modulus);
  CHECK(a.material.poisson_ratio == b.material.poisson_ratio);
  CHECK(a.material.restitution == b.material.restitution);
  CHECK(a.material.bond_damping == b.material.bond_damping);
  CHECK(a.contact.friction == b.contact.friction);
  CHECK(a.contact.wall_friction == b.contact.wall_friction);
  CHECK(a.fibers.diameter == b.fibers.diameter);
  CHECK(a.fibers.aspect_ratio == b.fibers.aspect_ratio);
  CHECK(a.fibers.elements_per_fiber == b.fibers.elements_per_fiber);
  CHECK(a.fibers.count == b.fibers.count);
  CHECK(a.fibers.total_mass == b.fibers.total_mass);
  CHECK(a.triaxial.confining_pressure == b.triaxial.confining_pressure);
  CHECK(a.triaxial.initial_solid_fraction == b.triaxial.initial_solid_fraction);
  CHECK(a.triaxial.compression_strain_rate == b.triaxial.compression_strain_rate);
  CHECK(a.triaxial.final_strain == b.triaxial.final_strain);
  CHECK(a.numerics.time_step == b.numerics.time_step);
  CHECK(a.numerics.time_step_safety == b.numerics.time_step_safety);
  CHECK(a.numerics.force_time_step == b.numerics.force_time_step);
  CHECK(a.numerics.impact_speed == b.numerics.impact_speed);
  CHECK(a.output.directory == b.output.directory);
  CHECK(a.output.sample_strain == b.output.sample_strain);
  CHECK(a.output.snapshot_strain == b.output.snapshot_strain);
  CHECK(a.output.bond_force_strains == b.output.bond_force_strains);
  CHECK(a.output.sample_time == b.output.sample_time);
  CHECK(a.duration == b.duration);
  CHECK(a.gravity == b.gravity);
  CHECK(a.global_damping == b.global_damping);
  REQUIRE(a.scene.fibers.size() == b.scene.fibers.size());
  for (std::size_t i = 0; i < a.scene.fibers.size(); ++i) {
    INFO("scene.fibers[" << i << "]");
    const SceneFiber &f = a.scene.fibers[i], &g = b.scene.fibers[i];
    CHECK(f.start == g.start);
    CHECK(f.end == g.end);
    CHECK(f.elements == g.elements);
    CHECK(f.nodes == g.nodes);
    CHECK(f.rest_straight == g.rest_straight);
    CHECK(f.diameter == g.diameter);
    CHECK(f.velocity == g.velocity);
    CHECK(f.angular_velocity == g.angular_velocity);
    CHECK(f.fixed == g.fixed);
    REQUIRE(f.forces.size() == g.forces.size());
    for (std::size_t k = 0; k < f.forces.size(); ++k) {
      CHECK(f.forces[k].element == g.forces[k].element);
      CHECK(f.forces[k].value == g.forces[k].value);
    }
    REQUIRE(f.torques.size() == g.torques.size());
    for (std::size_t k = 0; k < f.torques.size(); ++k) {
      CHECK(f.torques[k].element == g.torques[k].element);
      CHECK(f.torques[k].value == g.torques[k].value);
    }
  }
  REQUIRE(a.scene.walls.size() == b.scene.walls.size());
  for (std::size_t i = 0; i < a.scene.walls.size(); ++i) {
    CHECK(a.scene.walls[i].point == b.scene.walls[i].point);
    CHECK(a.scene.walls[i].normal == b.scene.walls[i].normal);
    CHECK(a.scene.walls[i].velocity == b.scene.walls[i].velocity);
  }
}

}  // namespace

TEST_CASE("every shipped config loads and round-trips through the YAML that ran",
          "[io][config][examples]") {
  const std::vector<std::string> paths = shipped_configs();
  // The four examples of the configuration layer are among them.
  for (const char* name : {"scene_cantilever.yaml", "scene_bent_fiber.yaml",
                           "triaxial_example.yaml", "sweep_example.yaml"})
    CHECK(fs::exists(fs::path(FIBERDEM_SOURCE_DIR "/configs") / name));
  for (const std::string& path : paths) {
    INFO("config: " << path);
    if (is_sweep_file(path)) {
      const SweepConfig sweep = load_sweep(path);
      CHECK(fs::exists(sweep.base));
      CHECK_FALSE(is_sweep_file(sweep.base));
      continue;
    }
    const ExperimentConfig config = load_experiment(path);
    CHECK(config.source_file == path);
    const ExperimentConfig again = parse_experiment(config.yaml, "copy.yaml");
    check_same(config, again);
  }
}

TEST_CASE("the example scenes are what their comments say", "[io][config][examples]") {
  const ExperimentConfig cantilever =
      load_experiment(FIBERDEM_SOURCE_DIR "/configs/scene_cantilever.yaml");
  REQUIRE(cantilever.scene.fibers.size() == 1);
  const SceneFiber& beam = cantilever.scene.fibers[0];
  CHECK(beam.elements == 10);
  CHECK(beam.diameter == 2.4e-3);
  CHECK((*beam.end - *beam.start).norm() == 0.06);
  CHECK(beam.fixed == std::vector<int>{0});
  REQUIRE(beam.forces.size() == 1);
  CHECK(beam.forces[0].element == 9);
  CHECK(beam.forces[0].value.z() < 0.0);
  CHECK(cantilever.global_damping > 0.0);
  // The README's example must stay short: with the ~1e-5 s time step of this fiber the run
  // is elements * duration / 1e-5 element-steps, to be kept under 2e6.
  CHECK(beam.elements * cantilever.duration / 1e-5 <= 2e6);

  const ExperimentConfig bent =
      load_experiment(FIBERDEM_SOURCE_DIR "/configs/scene_bent_fiber.yaml");
  REQUIRE(bent.scene.fibers.size() == 2);
  CHECK(bent.scene.fibers[0].nodes.size() >= 3);
  CHECK_FALSE(bent.scene.fibers[0].rest_straight);
  CHECK(bent.scene.fibers[1].rest_straight);
}
