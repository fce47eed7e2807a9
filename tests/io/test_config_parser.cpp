// Good experiment and sweep files parse to the expected structs; defaults are the
// documented ones (docs/configuration.md), written out here as numbers rather than taken
// from io/config.h, so that a changed default fails until the documentation follows.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>

#include "io/config_parser.h"

using namespace fiberdem;

namespace {

const char* kMinimalTriaxial = R"(
experiment: triaxial
fibers: {diameter: 2.4e-3, aspect_ratio: 25, count: 550}
triaxial: {confining_pressure: 1.0e4}
)";

// A scene with the scene keys of docs/file-format.md (all but angular_velocity).
const char* kContractScene = R"(
experiment: scene
duration: 0.2
gravity: [0, 0, 0]
global_damping: 0.0
scene:
  fibers:
    - start: [0, 0, 0]
      end:   [0.06, 0, 0]
      diameter: 2.4e-3
      elements: 10
      velocity: [0, 0, 0]
      fixed: [0]
      forces:
        - {element: 9, force: [0, 0, -1.0e-4]}
      torques:
        - {element: 9, torque: [1.0e-6, 0, 0]}
    - nodes: [[0, 0.01, 0], [0.006, 0.01, 0.001], [0.012, 0.01, 0.001]]
      diameter: 2.4e-3
      rest: straight
  walls:
    - {point: [0, 0, -0.01], normal: [0, 0, 1]}
    - {point: [0, 0, 0.05], normal: [0, 0, -1], velocity: [0, 0, -0.01]}
output:
  directory: results
  sample_time: 1.0e-3
)";

std::string scene_with_fiber(const std::string& fiber, const std::string& extra = "") {
  return "experiment: scene\nduration: 0.1\nscene:\n  fibers:\n    - " + fiber + "\n" + extra;
}

}  // namespace

TEST_CASE("the contract's triaxial example parses to its values", "[io][config]") {
  const ExperimentConfig c = load_experiment(FIBERDEM_SOURCE_DIR "/configs/triaxial_example.yaml");
  CHECK(c.source_file == FIBERDEM_SOURCE_DIR "/configs/triaxial_example.yaml");
  CHECK(c.name == "ar25-mu1.4-p10k");
  CHECK(c.experiment == ExperimentKind::triaxial);
  CHECK(c.seed == 1);
  CHECK(c.threads == 0);
  CHECK(c.material.density == 1261.0);
  CHECK(c.material.youngs_modulus == 6.35e6);
  CHECK(c.material.poisson_ratio == 0.45);
  CHECK(c.material.restitution == 0.5);
  CHECK(c.material.bond_damping == 0.1);
  CHECK(c.contact.friction == 1.4);
  CHECK(c.contact.wall_friction == 0.0);
  CHECK(c.fibers.diameter == 2.4e-3);
  CHECK(c.fibers.aspect_ratio == 25.0);
  CHECK(c.fibers.elements_per_fiber == 10);
  REQUIRE(c.fibers.count.has_value());
  CHECK(*c.fibers.count == 550);
  CHECK_FALSE(c.fibers.total_mass.has_value());
  CHECK(c.triaxial.confining_pressure == 1.0e4);
  CHECK(c.triaxial.initial_solid_fraction == 0.05);
  CHECK(c.triaxial.compression_strain_rate == 0.5);
  CHECK(c.triaxial.final_strain == 0.3);
  CHECK_FALSE(c.numerics.time_step.has_value());
  CHECK(c.numerics.time_step_safety == 0.2);
  CHECK(c.output.directory == "results");
  CHECK(c.output.sample_strain == 0.002);
  CHECK(c.output.snapshot_strain == 0.05);
  CHECK(c.output.bond_force_strains == std::vector<double>{0.1, 0.2, 0.3});
  CHECK_FALSE(c.output.sample_time.has_value());
}

TEST_CASE("omitted keys take the documented defaults", "[io][config]") {
  const ExperimentConfig c = parse_experiment(kMinimalTriaxial, "minimal.yaml");
  CHECK(c.seed == 1);
  CHECK(c.threads == 0);
  CHECK(c.material.density == 1261.0);
  CHECK(c.material.youngs_modulus == 6.35e6);
  CHECK(c.material.poisson_ratio == 0.45);
  CHECK(c.material.restitution == 0.5);
  CHECK(c.material.bond_damping == 0.1);
  CHECK(c.contact.friction == 0.5);
  CHECK(c.contact.wall_friction == 0.0);
  CHECK(c.contact.wall_friction_walls == WallFrictionWalls::all);
  CHECK(c.triaxial.preparation == Preparation::servo);
  CHECK(c.fibers.elements_per_fiber == 0);  // auto
  CHECK(c.triaxial.initial_solid_fraction == 0.05);
  CHECK(c.triaxial.compression_strain_rate == 0.5);
  CHECK(c.triaxial.final_strain == 0.3);
  CHECK_FALSE(c.numerics.time_step.has_value());
  CHECK(c.numerics.time_step_safety == 0.2);
  CHECK_FALSE(c.numerics.force_time_step);
  CHECK_FALSE(c.numerics.impact_speed.has_value());
  CHECK(c.output.directory == "results");
  CHECK(c.output.sample_strain == 0.002);
  CHECK(c.output.snapshot_strain == 0.05);
  CHECK(c.output.bond_force_strains.empty());
  CHECK(c.source_file.empty());
}

TEST_CASE("the name defaults to the stem of the file and is written into the YAML",
          "[io][config]") {
  const ExperimentConfig c = parse_experiment(kMinimalTriaxial, "some/folder/ar13-p20k.yaml");
  CHECK(c.name == "ar13-p20k");
  // The YAML that ran carries the name first, so it reproduces the run on its own.
  CHECK(c.yaml.rfind("name: ar13-p20k\n", 0) == 0);
  CHECK(parse_experiment(c.yaml, "other.yaml").name == "ar13-p20k");

  const ExperimentConfig named =
      parse_experiment(std::string("name: given\n") + kMinimalTriaxial, "x/y.yaml");
  CHECK(named.name == "given");
}

TEST_CASE("auto, explicit numbers and booleans in numerics and fibers", "[io][config]") {
  const ExperimentConfig a = parse_experiment(std::string(kMinimalTriaxial) + R"(
numerics: {time_step: auto, impact_speed: auto, force_time_step: false}
)",
                                              "a.yaml");
  CHECK_FALSE(a.numerics.time_step.has_value());
  CHECK_FALSE(a.numerics.impact_speed.has_value());

  const ExperimentConfig b = parse_experiment(R"(
experiment: triaxial
seed: +42
threads: 3
fibers: {diameter: 1.0e-3, aspect_ratio: 7.5, elements_per_fiber: auto, total_mass: 0.25}
triaxial: {confining_pressure: 2.0e4, initial_solid_fraction: 0.1, final_strain: 0.5}
numerics: {time_step: 1e-6, time_step_safety: 1, force_time_step: true, impact_speed: 2.5}
output: {bond_force_strains: [0.25, 0.5], snapshot_strain: 0}
)",
                                              "b.yaml");
  CHECK(b.seed == 42);
  CHECK(b.threads == 3);
  CHECK(b.fibers.elements_per_fiber == 0);
  CHECK_FALSE(b.fibers.count.has_value());
  REQUIRE(b.fibers.total_mass.has_value());
  CHECK(*b.fibers.total_mass == 0.25);
  REQUIRE(b.numerics.time_step.has_value());
  CHECK(*b.numerics.time_step == 1e-6);
  CHECK(b.numerics.time_step_safety == 1.0);
  CHECK(b.numerics.force_time_step);
  REQUIRE(b.numerics.impact_speed.has_value());
  CHECK(*b.numerics.impact_speed == 2.5);
  // The last bond-force strain may equal final_strain: the interval is (0, final_strain].
  CHECK(b.output.bond_force_strains == std::vector<double>{0.25, 0.5});
  CHECK(b.output.snapshot_strain == 0.0);
}

TEST_CASE("a sphere fiber: aspect ratio 1 with one element", "[io][config]") {
  const ExperimentConfig c = parse_experiment(R"(
experiment: triaxial
fibers: {diameter: 2.0e-3, aspect_ratio: 1, elements_per_fiber: 1, count: 100}
triaxial: {confining_pressure: 1.0e4}
)",
                                              "spheres.yaml");
  CHECK(c.fibers.aspect_ratio == 1.0);
  CHECK(c.fibers.elements_per_fiber == 1);
}

TEST_CASE("the contract's scene example parses to its values", "[io][config][scene]") {
  const ExperimentConfig c = parse_experiment(kContractScene, "scene.yaml");
  CHECK(c.experiment == ExperimentKind::scene);
  CHECK(c.duration == 0.2);
  CHECK(c.gravity == Vec3::Zero());
  CHECK(c.global_damping == 0.0);
  REQUIRE(c.scene.fibers.size() == 2);
  const SceneFiber& straight = c.scene.fibers[0];
  REQUIRE(straight.start.has_value());
  REQUIRE(straight.end.has_value());
  CHECK(*straight.start == Vec3(0, 0, 0));
  CHECK(*straight.end == Vec3(0.06, 0, 0));
  CHECK(straight.elements == 10);
  CHECK(straight.nodes.empty());
  CHECK(straight.diameter == 2.4e-3);
  CHECK(straight.fixed == std::vector<int>{0});
  REQUIRE(straight.forces.size() == 1);
  CHECK(straight.forces[0].element == 9);
  CHECK(straight.forces[0].value == Vec3(0, 0, -1.0e-4));
  REQUIRE(straight.torques.size() == 1);
  CHECK(straight.torques[0].element == 9);
  CHECK(straight.torques[0].value == Vec3(1.0e-6, 0, 0));

  const SceneFiber& polyline = c.scene.fibers[1];
  CHECK_FALSE(polyline.start.has_value());
  REQUIRE(polyline.nodes.size() == 3);
  CHECK(polyline.nodes[1] == Vec3(0.006, 0.01, 0.001));
  CHECK(polyline.elements == 2);  // N + 1 nodes make N elements
  CHECK(polyline.rest_straight);

  REQUIRE(c.scene.walls.size() == 2);
  CHECK(c.scene.walls[0].point == Vec3(0, 0, -0.01));
  CHECK(c.scene.walls[0].normal == Vec3(0, 0, 1));
  CHECK(c.scene.walls[0].velocity == Vec3::Zero());
  CHECK(c.scene.walls[1].velocity == Vec3(0, 0, -0.01));
  REQUIRE(c.output.sample_time.has_value());
  CHECK(*c.output.sample_time == 1.0e-3);
}

TEST_CASE("scene element counts: auto from the aspect ratio, spheres", "[io][config][scene]") {
  // |end - start| / d = 25 -> auto_element_count(25) = round(24 / 2.4) = 10.
  const auto a = parse_experiment(
      scene_with_fiber("{start: [0, 0, 0], end: [0.06, 0, 0], diameter: 2.4e-3}"), "a.yaml");
  CHECK(a.scene.fibers[0].elements == 10);
  const auto explicit_auto = parse_experiment(
      scene_with_fiber("{start: [0, 0, 0], end: [0, 0.06, 0], diameter: 2.4e-3, elements: auto}"),
      "b.yaml");
  CHECK(explicit_auto.scene.fibers[0].elements == 10);
  // |end - start| = d: a sphere of one element, given with or without `elements: 1`.
  const auto sphere = parse_experiment(
      scene_with_fiber("{start: [0, 0, 0], end: [2.4e-3, 0, 0], diameter: 2.4e-3}"), "c.yaml");
  CHECK(sphere.scene.fibers[0].elements == 1);
  const auto sphere1 = parse_experiment(
      scene_with_fiber("{start: [0, 0, 0], end: [2.4e-3, 0, 0], diameter: 2.4e-3, elements: 1}"),
      "d.yaml");
  CHECK(sphere1.scene.fibers[0].elements == 1);
  // A one-element polyline whose two nodes coincide is a sphere too.
  const auto dot = parse_experiment(
      scene_with_fiber("{nodes: [[0, 0, 0], [0, 0, 0]], diameter: 1.0e-3}"), "e.yaml");
  CHECK(dot.scene.fibers[0].elements == 1);
}

TEST_CASE("scene options: rest shape, initial motion, gravity, walls normalised",
          "[io][config][scene]") {
  const ExperimentConfig c =
      parse_experiment(scene_with_fiber(
                           R"({nodes: [[0, 0, 0], [0.01, 0, 0], [0.02, 0.005, 0]],
       diameter: 2.0e-3, rest: as_given, velocity: [0.1, 0, 0], angular_velocity: [0, 0, 2],
       fixed: [1, 0]})",
                           R"(  walls:
    - {point: [0, 0, 0], normal: [0, 3, 4]}
gravity: [0, 0, -9.81]
global_damping: 2.5
)"),
                       "opts.yaml");
  const SceneFiber& f = c.scene.fibers[0];
  CHECK_FALSE(f.rest_straight);
  CHECK(f.velocity == Vec3(0.1, 0, 0));
  CHECK(f.angular_velocity == Vec3(0, 0, 2));
  CHECK(f.fixed == std::vector<int>{1, 0});
  CHECK(c.gravity == Vec3(0, 0, -9.81));
  CHECK(c.global_damping == 2.5);
  REQUIRE(c.scene.walls.size() == 1);
  // (0, 3, 4) / 5: round-off of one division and a square root, a few ulps.
  CHECK(c.scene.walls[0].normal.x() == 0.0);
  CHECK(c.scene.walls[0].normal.y() == Approx(0.6).epsilon(1e-15));
  CHECK(c.scene.walls[0].normal.z() == Approx(0.8).epsilon(1e-15));
  CHECK(c.scene.walls[0].normal.norm() == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("the YAML that ran parses back to the same experiment", "[io][config]") {
  const ExperimentConfig c = parse_experiment(kContractScene, "scene.yaml");
  const ExperimentConfig again = parse_experiment(c.yaml, "copy.yaml");
  CHECK(again.name == "scene");
  CHECK(again.scene.fibers.size() == 2);
  CHECK(again.scene.fibers[1].nodes == c.scene.fibers[1].nodes);
  CHECK(again.yaml == c.yaml);  // emitting is a fixed point after one pass
}

TEST_CASE("sweep files: base resolved beside the sweep, values in file order",
          "[io][config][sweep]") {
  const std::string path = FIBERDEM_SOURCE_DIR "/configs/sweep_example.yaml";
  REQUIRE(is_sweep_file(path));
  CHECK_FALSE(is_sweep_file(FIBERDEM_SOURCE_DIR "/configs/triaxial_example.yaml"));
  CHECK_FALSE(is_sweep_file(FIBERDEM_SOURCE_DIR "/configs/no-such-file.yaml"));
  const SweepConfig s = load_sweep(path);
  CHECK(s.source_file == path);
  CHECK(std::filesystem::equivalent(s.base, FIBERDEM_SOURCE_DIR "/configs/triaxial_example.yaml"));
  CHECK(s.name == "phase-p10k");
  CHECK(s.replicas == 3);
  REQUIRE(s.vary.size() == 2);
  CHECK(s.vary[0].first == "fibers.aspect_ratio");
  CHECK(s.vary[0].second == std::vector<std::string>{"2", "4", "7", "10", "13", "16", "20", "25"});
  CHECK(s.vary[1].first == "contact.friction");
  CHECK(s.vary[1].second == std::vector<std::string>{"0.05", "0.2", "0.4", "0.8", "1.4"});
}

TEST_CASE("sweep defaults: name from the stem, one replica; vector values as YAML",
          "[io][config][sweep]") {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("fiberdem_test_sweep_" + std::to_string(std::random_device{}()));
  fs::create_directories(dir / "bases");
  {
    std::ofstream(dir / "bases" / "base.yaml")
        << scene_with_fiber("{start: [0, 0, 0], end: [0.06, 0, 0], diameter: 2.4e-3}");
    std::ofstream(dir / "my-sweep.yaml") << "base: bases/base.yaml\n"
                                            "vary:\n"
                                            "  gravity: [[0, 0, -9.81], [0, 0, 0]]\n"
                                            "  scene.fibers.0.elements: [auto, 5]\n";
  }
  const SweepConfig s = load_sweep((dir / "my-sweep.yaml").string());
  CHECK(s.name == "my-sweep");
  CHECK(s.replicas == 1);
  CHECK(fs::equivalent(s.base, dir / "bases" / "base.yaml"));
  REQUIRE(s.vary.size() == 2);
  CHECK(s.vary[0].second == std::vector<std::string>{"[0, 0, -9.81]", "[0, 0, 0]"});
  CHECK(s.vary[1].second == std::vector<std::string>{"auto", "5"});
  // The stored texts are exactly what apply_override takes.
  const ExperimentConfig c = load_experiment(s.base, {s.vary[0].first + "=" + s.vary[0].second[0]});
  CHECK(c.gravity == Vec3(0, 0, -9.81));
  fs::remove_all(dir);
}

TEST_CASE("sweep values valid only together are accepted: each parameter point is checked",
          "[io][config][sweep]") {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("fiberdem_test_sweep_" + std::to_string(std::random_device{}()));
  fs::create_directories(dir);
  {
    std::ofstream(dir / "base.yaml")
        << "experiment: triaxial\n"
           "fibers: {diameter: 2.4e-3, aspect_ratio: 25, count: 10}\n"
           "triaxial: {confining_pressure: 1.0e4, final_strain: 0.3}\n";
    // Bond-force strains to 0.6 are invalid with the base's final strain 0.3, valid with 0.7.
    std::ofstream(dir / "sweep.yaml") << "base: base.yaml\n"
                                         "vary:\n"
                                         "  triaxial.final_strain: [0.6, 0.7]\n"
                                         "  output.bond_force_strains: [[0.3, 0.6], [0.5]]\n";
  }
  const SweepConfig s = load_sweep((dir / "sweep.yaml").string());
  REQUIRE(s.vary.size() == 2);
  CHECK(s.vary[1].second == std::vector<std::string>{"[0.3, 0.6]", "[0.5]"});
  fs::remove_all(dir);
}

TEST_CASE("wall friction on the platens and a deposition are read", "[io][config]") {
  const ExperimentConfig c =
      parse_experiment(kMinimalTriaxial, "minimal.yaml",
                       {"contact.wall_friction_walls=platens", "triaxial.preparation=deposition",
                        "gravity=[0, 0, -3.7]"});
  CHECK(c.contact.wall_friction_walls == WallFrictionWalls::platens);
  CHECK(c.triaxial.preparation == Preparation::deposition);
  CHECK(c.gravity == Vec3(0, 0, -3.7));
  // Without gravity the deposition takes its default pull (drivers/triaxial_deposition.h).
  CHECK(parse_experiment(kMinimalTriaxial, "minimal.yaml", {"triaxial.preparation=deposition"})
            .gravity == Vec3::Zero());
}
