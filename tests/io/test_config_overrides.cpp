// --set overrides: they change the right values, create keys the schema allows, index
// into sequences, reject unknown keys by name, and leave the tree alone when they fail.
#include <catch2/catch.hpp>

#include "io/config_parser.h"

using namespace fiberdem;
using Catch::Matchers::Contains;

namespace {

const char* kTriaxial = R"(
experiment: triaxial
contact: {friction: 1.4}
fibers: {diameter: 2.4e-3, aspect_ratio: 25, elements_per_fiber: 10, count: 550}
triaxial: {confining_pressure: 1.0e4}
numerics: {time_step: 1e-6}
)";

const char* kScene = R"(
experiment: scene
duration: 0.1
scene:
  fibers:
    - {start: [0, 0, 0], end: [0.06, 0, 0], diameter: 2.4e-3, elements: 10}
    - {nodes: [[0, 0.01, 0], [0.006, 0.01, 0], [0.012, 0.01, 0]], diameter: 2.4e-3}
  walls:
    - {point: [0, 0, -0.01], normal: [0, 0, 1]}
)";

ExperimentConfig triaxial(const std::vector<std::string>& overrides) {
  return parse_experiment(kTriaxial, "t.yaml", overrides);
}

ExperimentConfig scene(const std::vector<std::string>& overrides) {
  return parse_experiment(kScene, "s.yaml", overrides);
}

}  // namespace

TEST_CASE("overrides replace values and are parsed as YAML", "[io][config][overrides]") {
  const ExperimentConfig c =
      triaxial({"contact.friction=0.4", "fibers.aspect_ratio=13", "numerics.time_step=auto",
                "fibers.elements_per_fiber=auto", "seed=7"});
  CHECK(c.contact.friction == 0.4);
  CHECK(c.fibers.aspect_ratio == 13.0);
  CHECK_FALSE(c.numerics.time_step.has_value());
  CHECK(c.fibers.elements_per_fiber == 0);
  CHECK(c.seed == 7);
  // Untouched keys keep the file's values.
  CHECK(c.fibers.diameter == 2.4e-3);
  REQUIRE(c.fibers.count.has_value());
  CHECK(*c.fibers.count == 550);
}

TEST_CASE("later overrides win; the YAML that ran holds them", "[io][config][overrides]") {
  const ExperimentConfig c = triaxial({"contact.friction=0.4", "contact.friction=0.8"});
  CHECK(c.contact.friction == 0.8);
  const ExperimentConfig again = parse_experiment(c.yaml, "again.yaml");
  CHECK(again.contact.friction == 0.8);
  CHECK(again.name == "t");
}

TEST_CASE("overrides create keys the schema allows", "[io][config][overrides]") {
  // material and output are absent from the file: they and their keys are created.
  const ExperimentConfig c =
      triaxial({"material.density=1000", "output.bond_force_strains=[0.1, 0.2]",
                "numerics.impact_speed=2.5", "name=run-a=b"});
  CHECK(c.material.density == 1000.0);
  CHECK(c.output.bond_force_strains == std::vector<double>{0.1, 0.2});
  REQUIRE(c.numerics.impact_speed.has_value());
  CHECK(*c.numerics.impact_speed == 2.5);
  CHECK(c.name == "run-a=b");  // only the first '=' separates key and value

  const ExperimentConfig s = scene(
      {"gravity=[0, 0, -9.81]", "output.sample_time=1e-3", "scene.fibers.0.velocity=[0.1, 0, 0]"});
  CHECK(s.gravity == Vec3(0, 0, -9.81));
  REQUIRE(s.output.sample_time.has_value());
  CHECK(*s.output.sample_time == 1e-3);
  CHECK(s.scene.fibers[0].velocity == Vec3(0.1, 0, 0));
}

TEST_CASE("overrides index into sequences, dotted or bracketed", "[io][config][overrides]") {
  const ExperimentConfig c =
      scene({"scene.fibers.1.diameter=3e-3", "scene.fibers[0].elements=5",
             "scene.walls.0.normal=[0, 0, 2]", "scene.fibers.1.nodes.2=[0.02, 0.01, 0]"});
  CHECK(c.scene.fibers[1].diameter == 3e-3);
  CHECK(c.scene.fibers[0].elements == 5);
  CHECK(c.scene.fibers[0].diameter == 2.4e-3);
  CHECK(c.scene.walls[0].normal == Vec3(0, 0, 1));  // normalised after the override
  CHECK(c.scene.fibers[1].nodes[2] == Vec3(0.02, 0.01, 0));
  CHECK(c.scene.fibers[1].nodes[1] == Vec3(0.006, 0.01, 0));
}

TEST_CASE("overrides replace whole sections and sequences", "[io][config][overrides]") {
  const ExperimentConfig c =
      scene({"scene.fibers=[{start: [0, 0, 0], end: [0.01, 0, 0], diameter: 1e-3, elements: 3}]"});
  REQUIRE(c.scene.fibers.size() == 1);
  CHECK(c.scene.fibers[0].elements == 3);
  CHECK(c.scene.walls.size() == 1);
}

TEST_CASE("overrides of unknown keys are rejected naming them", "[io][config][overrides]") {
  try {
    triaxial({"contact.frictoin=0.3"});
    FAIL("no ConfigError");
  } catch (const ConfigError& e) {
    CHECK(e.file() == "--set");
    CHECK(e.key() == "contact.frictoin");
    CHECK_THAT(e.rule(), Contains("did you mean 'friction'?"));
  }
  CHECK_THROWS_WITH(triaxial({"nonsense.key=1"}),
                    Contains("key 'nonsense'") && Contains("unknown key"));
  CHECK_THROWS_WITH(scene({"scene.fibers.0.colour=red"}),
                    Contains("key 'scene.fibers.0.colour'") && Contains("unknown key"));
  CHECK_THROWS_WITH(scene({"scene.fibers.2.diameter=1e-3"}),
                    Contains("key 'scene.fibers.2'") && Contains("has 2 elements"));
  CHECK_THROWS_WITH(triaxial({"scene.fibers.0.diameter=1e-3"}),
                    Contains("key 'scene.fibers'") && Contains("does not create sequence"));
}

TEST_CASE("an override is validated like the same value in the file", "[io][config][overrides]") {
  try {
    triaxial({"material.poisson_ratio=0.7"});
    FAIL("no ConfigError");
  } catch (const ConfigError& e) {
    CHECK(e.file() == "t.yaml");
    CHECK(e.key() == "material.poisson_ratio");
    CHECK(e.value() == "0.7");
    CHECK(e.rule() == "must be in (-1, 0.5)");
  }
  CHECK_THROWS_WITH(scene({"scene.fibers.0.elements=2.5"}),
                    Contains("key 'scene.fibers[0].elements' = 2.5") && Contains("integer"));
}

TEST_CASE("apply_override leaves the tree unchanged when it fails", "[io][config][overrides]") {
  YAML::Node root = YAML::Load(kTriaxial);
  const std::string before = YAML::Dump(root);
  // numerics exists but `timestep` is unknown; material.x would create `material` first.
  CHECK_THROWS_AS(apply_override(root, "numerics.timestep", "1", "label"), ConfigError);
  CHECK_THROWS_AS(apply_override(root, "material.x", "1", "label"), ConfigError);
  CHECK(YAML::Dump(root) == before);
  apply_override(root, "material.density", "900", "label");
  CHECK(root["material"]["density"].as<double>() == 900.0);
}

TEST_CASE("split_override separates key and value at the first '='", "[io][config][overrides]") {
  const OverrideArgument a = split_override(" contact.friction =0.3");
  CHECK(a.key == "contact.friction");
  CHECK(a.value_yaml == "0.3");
  CHECK_THROWS_WITH(split_override("contact.friction"), Contains("--set: "));
  CHECK_THROWS_WITH(split_override(" =1"), Contains("empty key"));
}
