// Bad input, row by row: every rule of the configuration layer (docs/configuration.md)
// rejects its input with a ConfigError that names the file label, the exact key path and
// the rule. Each row is reported by its description when it fails.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>

#include "io/config_parser.h"

using namespace fiberdem;
using Catch::Matchers::Contains;

namespace {

enum class Source { experiment_text, experiment_file, sweep_file };

struct Row {
  const char* what;
  std::string text;  ///< YAML text (experiment or sweep), or a path for experiment_file
  std::string key;   ///< expected ConfigError::key(), exactly
  std::string rule;  ///< a piece of the expected rule
  std::vector<std::string> overrides = {};
  Source source = Source::experiment_text;
  std::string label = "bad_input.yaml";  ///< expected ConfigError::file(); "" = the sweep file
};

const char* kFibers = "{diameter: 2.4e-3, aspect_ratio: 25, count: 10}";
const char* kTriaxialSection = "{confining_pressure: 1.0e4}";
const char* kFiber = "{start: [0, 0, 0], end: [0.06, 0, 0], diameter: 2.4e-3, elements: 10}";

std::string triaxial(const std::string& extra = "", const std::string& fibers = kFibers,
                     const std::string& section = kTriaxialSection) {
  return "experiment: triaxial\nfibers: " + fibers + "\ntriaxial: " + section + "\n" + extra;
}

// A valid scene whose fiber list is `fibers` (YAML sequence items) plus `scene_extra`
// under `scene:` and `extra` at the top level.
std::string scene(const std::string& fibers = std::string("    - ") + kFiber + "\n",
                  const std::string& extra = "", const std::string& scene_extra = "") {
  return "experiment: scene\nduration: 0.1\n" + extra + "scene:\n  fibers:\n" + fibers +
         scene_extra;
}

std::string fiber(const std::string& f) {
  return "    - " + f + "\n";
}

// A temporary folder with a valid base experiment, a bad one and a sweep file, for the
// sweep rows.
struct SweepFolder {
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("fiberdem_test_errors_" + std::to_string(std::random_device{}()));
  SweepFolder() {
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "base.yaml") << triaxial();
    std::ofstream(dir / "bad_base.yaml") << triaxial("material: {density: -1}\n");
    std::ofstream(dir / "other_sweep.yaml") << "base: base.yaml\n";
  }
  ~SweepFolder() { std::filesystem::remove_all(dir); }
};

std::optional<ConfigError> error_of(const Row& row, const SweepFolder& folder, std::string& label) {
  label = row.label;
  try {
    switch (row.source) {
      case Source::experiment_text:
        parse_experiment(row.text, "bad_input.yaml", row.overrides);
        break;
      case Source::experiment_file:
        load_experiment(row.text, row.overrides);
        break;
      case Source::sweep_file: {
        const std::string path = (folder.dir / "sweep.yaml").string();
        std::ofstream(path) << row.text;
        if (label.empty()) label = path;
        if (label == "bad_base.yaml") label = (folder.dir / "bad_base.yaml").string();
        load_sweep(path);
        break;
      }
    }
  } catch (const ConfigError& e) {
    return e;
  }
  return std::nullopt;
}

void check_rows(const std::vector<Row>& rows) {
  const SweepFolder folder;
  for (const Row& row : rows) {
    INFO("row: " << row.what);
    std::string label;
    const std::optional<ConfigError> error = error_of(row, folder, label);
    CHECK(error.has_value());
    if (!error) continue;
    const std::string message = error->what();
    INFO("message: " << message);
    CHECK(error->file() == label);
    CHECK(error->key() == row.key);
    CHECK_THAT(message, Contains(label + ": "));
    if (!row.key.empty()) CHECK_THAT(message, Contains("key '" + row.key + "'"));
    CHECK_THAT(message, Contains(row.rule));
  }
}

}  // namespace

TEST_CASE("bad files and top-level keys are rejected naming the key", "[io][config][errors]") {
  check_rows({
      {"invalid YAML", "experiment: [triaxial\n", "", "not valid YAML at line"},
      // Found by the fuzzer (fuzz/): yaml-cpp 0.7's LoadAll loops forever on these.
      {"a lone comma", ",", "", "not valid YAML at line 1, column 1"},
      {"a comma after a document", "experiment: triaxial\n,\n", "",
       "not valid YAML at line 2, column 1"},
      {"a comma after a quoted scalar", "\"a\"\n,\n", "", "not valid YAML at line 2, column 1"},
      {"empty file", "", "", "the file is empty"},
      {"top level is a sequence", "- 1\n- 2\n", "", "top level must be a map"},
      {"two YAML documents", triaxial() + "---\n" + triaxial(), "", "2 YAML documents"},
      {"experiment missing", "seed: 1\n", "experiment", "required key missing"},
      {"experiment misspelt value", "experiment: triaxal\n", "experiment",
       "did you mean 'triaxial'?"},
      {"experiment key misspelt", "experimnet: scene\n", "experimnet",
       "unknown key; did you mean 'experiment'?"},
      {"unknown top-level key", triaxial("sed: 3\n"), "sed", "did you mean 'seed'?"},
      {"unknown key far from any", triaxial("zzzzzz: 3\n"), "zzzzzz", "allowed keys here: name"},
      {"duplicate key", triaxial("seed: 1\nseed: 2\n"), "seed", "duplicate key"},
      {"negative seed", triaxial("seed: -1\n"), "seed", "must be an integer >= 0"},
      {"fractional seed", triaxial("seed: 1.5\n"), "seed", "must be an integer"},
      {"negative threads", triaxial("threads: -2\n"), "threads", "must be an integer >= 0"},
      {"huge threads", triaxial("threads: 99999999999\n"), "threads",
       "must be an integer <= 2147483647"},
      {"threads as a word", triaxial("threads: many\n"), "threads",
       "must be an integer, not a string"},
      {"name with a folder", triaxial("name: runs/a\n"), "name", "no '/'"},
      {"empty name", triaxial("name: ''\n"), "name", "must not be empty"},
      {"name as a sequence", triaxial("name: [a, b]\n"), "name", "must be a string"},
      {"missing file",
       "/nonexistent/fiberdem/none.yaml",
       "",
       "cannot open file",
       {},
       Source::experiment_file,
       "/nonexistent/fiberdem/none.yaml"},
  });
}

TEST_CASE("material and contact values are range-checked", "[io][config][errors]") {
  check_rows({
      {"the brief's did-you-mean", triaxial("material: {poison_ratio: 0.3}\n"),
       "material.poison_ratio", "unknown key; did you mean 'poisson_ratio'?"},
      {"zero density", triaxial("material: {density: 0}\n"), "material.density", "must be > 0"},
      {"negative density", triaxial("material: {density: -5}\n"), "material.density", "> 0"},
      {"quoted number", triaxial("material: {density: \"1261\"}\n"), "material.density",
       "must be a number, not a quoted string"},
      {"sequence for a number", triaxial("material: {density: [1, 2]}\n"), "material.density",
       "must be a number, not a sequence"},
      {"map for a number", triaxial("material: {density: {a: 1}}\n"), "material.density",
       "must be a number, not a map"},
      {"boolean for a number", triaxial("material: {density: true}\n"), "material.density",
       "must be a number, not a boolean"},
      {"null for a number", triaxial("material:\n  density:\n"), "material.density",
       "must be a number, not null"},
      {"infinite density", triaxial("material: {density: .inf}\n"), "material.density",
       "must be a finite number"},
      {"word for a number", triaxial("material: {density: heavy}\n"), "material.density",
       "must be a number, not a string"},
      {"zero modulus", triaxial("material: {youngs_modulus: 0}\n"), "material.youngs_modulus",
       "> 0"},
      {"poisson 0.5", triaxial("material: {poisson_ratio: 0.5}\n"), "material.poisson_ratio",
       "must be in (-1, 0.5)"},
      {"poisson -1", triaxial("material: {poisson_ratio: -1}\n"), "material.poisson_ratio",
       "must be in (-1, 0.5)"},
      {"restitution 0", triaxial("material: {restitution: 0}\n"), "material.restitution",
       "must be in (0, 1]"},
      {"restitution above 1", triaxial("material: {restitution: 1.1}\n"), "material.restitution",
       "must be in (0, 1]"},
      {"bond damping above 1", triaxial("material: {bond_damping: 1.5}\n"), "material.bond_damping",
       "must be in [0, 1]"},
      {"material as a number", triaxial("material: 5\n"), "material", "must be a map of keys"},
      {"negative friction", triaxial("contact: {friction: -0.1}\n"), "contact.friction",
       "must be >= 0"},
      {"negative wall friction", triaxial("contact: {wall_friction: -1}\n"),
       "contact.wall_friction", "must be >= 0"},
      {"contact typo", triaxial("contact: {frcition: 1}\n"), "contact.frcition",
       "did you mean 'friction'?"},
      {"wall friction on unknown walls", triaxial("contact: {wall_friction_walls: lateral}\n"),
       "contact.wall_friction_walls", "must be one of: all, platens"},
      {"wall friction walls misspelt", triaxial("contact: {wall_friction_walls: platen}\n"),
       "contact.wall_friction_walls", "did you mean 'platens'?"},
      {"wall friction walls as a number",
       scene(fiber(kFiber), "contact: {wall_friction_walls: 1}\n"), "contact.wall_friction_walls",
       "must be one of: all, platens"},
  });
}

TEST_CASE("fibers and triaxial sections of a triaxial experiment", "[io][config][errors]") {
  check_rows({
      {"unknown preparation",
       triaxial("", kFibers, "{confining_pressure: 1.0e4, preparation: pour}"),
       "triaxial.preparation", "must be one of: servo, deposition"},
      {"deposition under upward gravity",
       triaxial("gravity: [0, 0, 9.81]\n", kFibers,
                "{confining_pressure: 1.0e4, preparation: deposition}"),
       "gravity", "must point down (negative z component"},
      {"deposition under sideways gravity",
       triaxial("gravity: [9.81, 0, 0]\n", kFibers,
                "{confining_pressure: 1.0e4, preparation: deposition}"),
       "gravity", "with triaxial.preparation: deposition"},
      {"fibers missing", "experiment: triaxial\ntriaxial: {confining_pressure: 1}\n", "fibers",
       "required key missing"},
      {"diameter missing", triaxial("", "{aspect_ratio: 25, count: 10}"), "fibers.diameter",
       "required key missing"},
      {"zero diameter", triaxial("", "{diameter: 0, aspect_ratio: 25, count: 10}"),
       "fibers.diameter", "must be > 0"},
      {"aspect ratio below 1", triaxial("", "{diameter: 1e-3, aspect_ratio: 0.5, count: 10}"),
       "fibers.aspect_ratio", "must be >= 1"},
      {"zero elements",
       triaxial("", "{diameter: 1e-3, aspect_ratio: 5, elements_per_fiber: 0, count: 10}"),
       "fibers.elements_per_fiber", "must be an integer >= 1, or auto"},
      {"fractional elements",
       triaxial("", "{diameter: 1e-3, aspect_ratio: 5, elements_per_fiber: 2.5, count: 10}"),
       "fibers.elements_per_fiber", "must be an integer"},
      {"elements as a word",
       triaxial("", "{diameter: 1e-3, aspect_ratio: 5, elements_per_fiber: automatic, count: 10}"),
       "fibers.elements_per_fiber", "or auto"},
      {"elements key of a scene fiber",
       triaxial("", "{diameter: 1e-3, aspect_ratio: 5, elements: 2, count: 10}"), "fibers.elements",
       "did you mean 'elements_per_fiber'?"},
      {"count and total_mass",
       triaxial("", "{diameter: 1e-3, aspect_ratio: 5, count: 10, total_mass: 1}"),
       "fibers.total_mass", "exactly one of fibers.count and fibers.total_mass"},
      {"neither count nor total_mass", triaxial("", "{diameter: 1e-3, aspect_ratio: 5}"),
       "fibers.count", "exactly one of count and total_mass"},
      {"zero count", triaxial("", "{diameter: 1e-3, aspect_ratio: 5, count: 0}"), "fibers.count",
       "must be an integer >= 1"},
      {"negative total mass", triaxial("", "{diameter: 1e-3, aspect_ratio: 5, total_mass: -1}"),
       "fibers.total_mass", "must be > 0"},
      {"total mass below one fiber",
       triaxial("", "{diameter: 1e-3, aspect_ratio: 5, total_mass: 1e-9}"), "fibers.total_mass",
       "less than the mass of one fiber"},
      {"sphere with two elements",
       triaxial("", "{diameter: 1e-3, aspect_ratio: 1, elements_per_fiber: 2, count: 10}"),
       "fibers.elements_per_fiber", "aspect ratio 1 is a sphere"},
      {"triaxial missing",
       "experiment: triaxial\nfibers: {diameter: 1, aspect_ratio: 2, count: 1}\n", "triaxial",
       "required key missing"},
      {"pressure missing", triaxial("", kFibers, "{final_strain: 0.2}"),
       "triaxial.confining_pressure", "required key missing"},
      {"zero pressure", triaxial("", kFibers, "{confining_pressure: 0}"),
       "triaxial.confining_pressure", "> 0"},
      {"solid fraction above close packing",
       triaxial("", kFibers, "{confining_pressure: 1, initial_solid_fraction: 0.8}"),
       "triaxial.initial_solid_fraction", "must be in (0, 0.74)"},
      {"zero strain rate",
       triaxial("", kFibers, "{confining_pressure: 1, compression_strain_rate: 0}"),
       "triaxial.compression_strain_rate", "> 0"},
      {"final strain 1", triaxial("", kFibers, "{confining_pressure: 1, final_strain: 1}"),
       "triaxial.final_strain", "must be in (0, 1)"},
      // A form feed is no YAML white space: the scalar is the string "1.0e4\f", which the
      // emitter would quote (the round trip of fuzz/fuzz_experiment.cpp).
      {"number with a trailing form feed", triaxial("", kFibers, "{confining_pressure: 1.0e4\f}"),
       "triaxial.confining_pressure", "must be a number, not a string"},
  });
}

TEST_CASE("numerics and output", "[io][config][errors]") {
  check_rows({
      {"zero time step", triaxial("numerics: {time_step: 0}\n"), "numerics.time_step",
       "must be > 0, or auto"},
      {"time step as a word", triaxial("numerics: {time_step: fast}\n"), "numerics.time_step",
       "or auto"},
      {"safety above 1", triaxial("numerics: {time_step_safety: 1.5}\n"),
       "numerics.time_step_safety", "must be in (0, 1]"},
      {"force_time_step as a number", triaxial("numerics: {force_time_step: 1}\n"),
       "numerics.force_time_step", "must be true or false"},
      {"negative impact speed", triaxial("numerics: {impact_speed: -1}\n"), "numerics.impact_speed",
       "> 0, or auto"},
      {"directory as a sequence", triaxial("output: {directory: [a]}\n"), "output.directory",
       "must be a string"},
      {"zero sample strain", triaxial("output: {sample_strain: 0}\n"), "output.sample_strain",
       "> 0"},
      {"negative snapshot strain", triaxial("output: {snapshot_strain: -0.1}\n"),
       "output.snapshot_strain", ">= 0"},
      {"bond-force strain above final", triaxial("output: {bond_force_strains: [0.1, 0.4]}\n"),
       "output.bond_force_strains[1]", "must be in (0, 0.3]"},
      {"bond-force strains decreasing", triaxial("output: {bond_force_strains: [0.2, 0.1]}\n"),
       "output.bond_force_strains[1]", "strictly increasing"},
      {"bond-force strains repeated", triaxial("output: {bond_force_strains: [0.1, 0.1]}\n"),
       "output.bond_force_strains[1]", "strictly increasing"},
      {"bond-force strains a number", triaxial("output: {bond_force_strains: 0.1}\n"),
       "output.bond_force_strains", "must be a sequence, not a number"},
      {"sample_time in a triaxial", triaxial("output: {sample_time: 0.1}\n"), "output.sample_time",
       "belongs to a scene experiment"},
      {"sample_strain in a scene", scene(fiber(kFiber), "output: {sample_strain: 0.1}\n"),
       "output.sample_strain", "belongs to a triaxial experiment"},
      {"zero sample time", scene(fiber(kFiber), "output: {sample_time: 0}\n"), "output.sample_time",
       "> 0"},
  });
}

TEST_CASE("keys of the other experiment kind are rejected as such", "[io][config][errors]") {
  check_rows({
      {"scene in a triaxial", triaxial("scene: {fibers: []}\n"), "scene",
       "belongs to a scene experiment, not to a triaxial one"},
      {"duration in a triaxial", triaxial("duration: 1\n"), "duration", "belongs to a scene"},
      {"global_damping in a triaxial", triaxial("global_damping: 1\n"), "global_damping",
       "belongs to a scene"},
      {"bad servo gain", triaxial("", kFibers, "{confining_pressure: 1.0e4, servo_gain: 1.5}"),
       "triaxial.servo_gain", "(0, 1]"},
      {"bad neighbor skin", triaxial("numerics: {neighbor_skin: -1}\n"), "numerics.neighbor_skin",
       "> 0"},
      {"bad thermo interval", triaxial("output: {thermo_interval: 0}\n"), "output.thermo_interval",
       ">= 1"},
      {"fibers in a scene", scene(fiber(kFiber), "fibers: {diameter: 1}\n"), "fibers",
       "belongs to a triaxial experiment, not to a scene"},
      {"triaxial in a scene", scene(fiber(kFiber), "triaxial: {confining_pressure: 1}\n"),
       "triaxial", "belongs to a triaxial experiment"},
  });
}

TEST_CASE("scene fibers, loads and walls", "[io][config][errors][scene]") {
  const std::string f = "start: [0, 0, 0], end: [0.06, 0, 0], diameter: 2.4e-3, elements: 10";
  const std::string nodes3 = "nodes: [[0, 0, 0], [0.01, 0, 0], [0.02, 0, 0]], diameter: 1e-3";
  check_rows({
      {"duration missing", "experiment: scene\nscene: {fibers: [" + std::string(kFiber) + "]}\n",
       "duration", "required key missing"},
      {"zero duration",
       "experiment: scene\nduration: 0\nscene: {fibers: [" + std::string(kFiber) + "]}\n",
       "duration", "> 0"},
      {"gravity of two components", scene(fiber(kFiber), "gravity: [0, -9.81]\n"), "gravity",
       "must be a 3-vector [x, y, z], not a sequence of 2"},
      {"gravity a number", scene(fiber(kFiber), "gravity: 9.81\n"), "gravity",
       "must be a 3-vector"},
      {"gravity component a word", scene(fiber(kFiber), "gravity: [0, 0, down]\n"), "gravity[2]",
       "must be a number"},
      {"negative global damping", scene(fiber(kFiber), "global_damping: -1\n"), "global_damping",
       ">= 0"},
      {"scene missing", "experiment: scene\nduration: 1\n", "scene", "required key missing"},
      {"no fibers", "experiment: scene\nduration: 1\nscene: {fibers: []}\n", "scene.fibers",
       "at least one fiber"},
      {"fibers a map", "experiment: scene\nduration: 1\nscene: {fibers: {a: 1}}\n", "scene.fibers",
       "must be a sequence, not a map"},
      {"scene typo", scene(fiber(kFiber), "", "  wall: []\n"), "scene.wall",
       "did you mean 'walls'?"},
      {"fiber diameter missing", scene(fiber("{start: [0, 0, 0], end: [1, 0, 0]}")),
       "scene.fibers[0].diameter", "required key missing"},
      {"start without end", scene(fiber("{start: [0, 0, 0], diameter: 1e-3}")),
       "scene.fibers[0].end", "required key missing"},
      {"neither form", scene(fiber("{diameter: 1e-3}")), "scene.fibers[0]",
       "needs start and end (a straight fiber) or nodes"},
      {"both forms", scene(fiber("{" + f + ", nodes: [[0, 0, 0], [1, 0, 0]]}")),
       "scene.fibers[0].nodes", "either start and end, or nodes, not both"},
      {"shorter than its diameter",
       scene(fiber("{start: [0, 0, 0], end: [1e-3, 0, 0], diameter: 2.4e-3}")),
       "scene.fibers[0].end", "less than the diameter"},
      {"sphere with two elements",
       scene(fiber("{start: [0, 0, 0], end: [0, 2.4e-3, 0], diameter: 2.4e-3, elements: 2}")),
       "scene.fibers[0].elements",
       "a fiber of length equal to its diameter is a sphere: elements must be 1"},
      {"fractional elements in the second fiber",
       scene(fiber(kFiber) +
             fiber("{start: [0, 0, 0.01], end: [0.06, 0, 0.01], diameter: 2.4e-3, elements: "
                   "2.5}")),
       "scene.fibers[1].elements", "must be an integer"},
      {"one node", scene(fiber("{nodes: [[0, 0, 0]], diameter: 1e-3}")), "scene.fibers[0].nodes",
       "at least 2 cap centres"},
      {"coincident nodes",
       scene(fiber("{nodes: [[0, 0, 0], [0.01, 0, 0], [0.01, 0, 0]], diameter: 1e-3}")),
       "scene.fibers[0].nodes[2]", "coincides with nodes[1]"},
      {"node of two components", scene(fiber("{nodes: [[0, 0, 0], [0.01, 0]], diameter: 1e-3}")),
       "scene.fibers[0].nodes[1]", "must be a 3-vector"},
      {"bad rest shape", scene(fiber("{" + nodes3 + ", rest: bent}")), "scene.fibers[0].rest",
       "must be one of: straight, as_given"},
      {"rest on a straight fiber", scene(fiber("{" + f + ", rest: as_given}")),
       "scene.fibers[0].rest", "belongs to a nodes fiber"},
      {"elements on a nodes fiber", scene(fiber("{" + nodes3 + ", elements: 2}")),
       "scene.fibers[0].elements", "belongs to a start/end fiber"},
      {"fixed index out of range", scene(fiber("{" + f + ", fixed: [10]}")),
       "scene.fibers[0].fixed[0]", "out of range: this fiber has 10 elements (0 to 9)"},
      {"fixed index of a nodes fiber", scene(fiber("{" + nodes3 + ", fixed: [0, 2]}")),
       "scene.fibers[0].fixed[1]", "this fiber has 2 elements"},
      {"fixed a number", scene(fiber("{" + f + ", fixed: 0}")), "scene.fibers[0].fixed",
       "must be a sequence"},
      {"force on a missing element",
       scene(fiber("{" + f + ", forces: [{element: 10, force: [0, 0, -1]}]}")),
       "scene.fibers[0].forces[0].element", "out of range"},
      {"force without its vector", scene(fiber("{" + f + ", forces: [{element: 9}]}")),
       "scene.fibers[0].forces[0].force", "required key missing"},
      {"force typo", scene(fiber("{" + f + ", forces: [{element: 9, forse: [0, 0, 1]}]}")),
       "scene.fibers[0].forces[0].forse", "did you mean 'force'?"},
      {"torque on a negative element",
       scene(fiber("{" + f + ", torques: [{element: -1, torque: [0, 0, 1]}]}")),
       "scene.fibers[0].torques[0].element", "out of range"},
      {"velocity of four components", scene(fiber("{" + f + ", velocity: [0, 0, 0, 0]}")),
       "scene.fibers[0].velocity", "3-vector"},
      {"zero wall normal",
       scene(fiber(kFiber), "", "  walls:\n    - {point: [0, 0, 0], normal: [0, 0, 0]}\n"),
       "scene.walls[0].normal", "must be non-zero"},
      {"wall point missing", scene(fiber(kFiber), "", "  walls:\n    - {normal: [0, 0, 1]}\n"),
       "scene.walls[0].point", "required key missing"},
      {"wall key typo",
       scene(fiber(kFiber), "",
             "  walls:\n    - {point: [0, 0, 0], normal: [0, 0, 1]}\n"
             "    - {point: [0, 0, 1], normall: [0, 0, -1]}\n"),
       "scene.walls[1].normall", "did you mean 'normal'?"},
  });
}

TEST_CASE("bad overrides", "[io][config][errors][overrides]") {
  check_rows({
      {"override without '='",
       triaxial(),
       "",
       "must be KEY=VALUE",
       {"contact.friction"},
       Source::experiment_text,
       "--set"},
      {"override with an empty key",
       triaxial(),
       "",
       "empty key",
       {"=3"},
       Source::experiment_text,
       "--set"},
      {"override of an unknown key",
       triaxial(),
       "material.poison_ratio",
       "unknown key; did you mean 'poisson_ratio'?",
       {"material.poison_ratio=0.3"},
       Source::experiment_text,
       "--set"},
      {"override out of range fails like the file",
       triaxial(),
       "material.poisson_ratio",
       "must be in (-1, 0.5)",
       {"material.poisson_ratio=0.7"}},
      {"override index out of range",
       scene(),
       "scene.fibers.3",
       "index out of range",
       {"scene.fibers.3.diameter=1e-3"},
       Source::experiment_text,
       "--set"},
      {"override value not YAML",
       triaxial(),
       "contact.friction",
       "not valid YAML",
       {"contact.friction=[1, 2"},
       Source::experiment_text,
       "--set"},
      {"override through a scalar",
       triaxial(),
       "fibers.diameter",
       "is a value",
       {"fibers.diameter.x=1"},
       Source::experiment_text,
       "--set"},
      {"override of an unknown nested key",
       triaxial(),
       "numerics.step",
       "did you mean 'time_step'?",
       {"numerics.step=1e-6"},
       Source::experiment_text,
       "--set"},
      {"override into a value without sub-keys",
       scene(),
       "gravity.x",
       "no sub-keys",
       {"gravity.x=1"},
       Source::experiment_text,
       "--set"},
      {"override with a malformed index",
       scene(),
       "scene.fibers[a].diameter",
       "not an element index",
       {"scene.fibers[a].diameter=1"},
       Source::experiment_text,
       "--set"},
      {"override of a key of the other kind",
       scene(),
       "fibers",
       "belongs to a triaxial experiment",
       {"fibers.aspect_ratio=3"}},
  });
}

TEST_CASE("bad sweep files", "[io][config][errors][sweep]") {
  const Source s = Source::sweep_file;
  check_rows({
      {"sweep without base",
       "vary: {contact.friction: [0.1]}\n",
       "base",
       "required key missing",
       {},
       s,
       ""},
      {"base not found", "base: missing.yaml\n", "base", "file not found", {}, s, ""},
      {"base is a sweep", "base: other_sweep.yaml\n", "base", "is a sweep file", {}, s, ""},
      {"base invalid: named in its own file",
       "base: bad_base.yaml\n",
       "material.density",
       "> 0",
       {},
       s,
       "bad_base.yaml"},
      {"vary value invalid",
       "base: base.yaml\nvary: {fibers.aspect_ratio: [2, 0.5]}\n",
       "vary.fibers.aspect_ratio[1]",
       "key 'fibers.aspect_ratio' = 0.5: must be >= 1",
       {},
       s,
       ""},
      {"vary values valid alone, invalid together",
       "base: base.yaml\nvary:\n  triaxial.final_strain: [0.2]\n  output.bond_force_strains: "
       "[[0.25]]\n",
       "vary",
       "triaxial.final_strain=0.2, output.bond_force_strains=[0.25]: this combination gives an "
       "invalid experiment: ",
       {},
       s,
       ""},
      {"vary of the seed",
       "base: base.yaml\nvary: {seed: [1, 2]}\n",
       "vary.seed",
       "seed may not be varied",
       {},
       s,
       ""},
      {"vary with no values",
       "base: base.yaml\nvary: {contact.friction: []}\n",
       "vary.contact.friction",
       "at least one value",
       {},
       s,
       ""},
      {"vary values not a sequence",
       "base: base.yaml\nvary: {contact.friction: 0.4}\n",
       "vary.contact.friction",
       "must be a sequence",
       {},
       s,
       ""},
      {"vary of an unknown key",
       "base: base.yaml\nvary: {fibers.aspect_ratoi: [3]}\n",
       "vary.fibers.aspect_ratoi",
       "did you mean 'aspect_ratio'?",
       {},
       s,
       ""},
      {"vary not a map", "base: base.yaml\nvary: [1, 2]\n", "vary", "must be a map", {}, s, ""},
      {"vary key twice",
       "base: base.yaml\nvary:\n  contact.friction: [0.1]\n  contact.friction: [0.2]\n",
       "vary.contact.friction",
       "duplicate key",
       {},
       s,
       ""},
      {"zero replicas",
       "base: base.yaml\nreplicas: 0\n",
       "replicas",
       "must be an integer >= 1",
       {},
       s,
       ""},
      {"sweep key typo",
       "base: base.yaml\nreplica: 3\n",
       "replica",
       "did you mean 'replicas'?",
       {},
       s,
       ""},
      {"sweep name with a folder", "base: base.yaml\nname: a/b\n", "name", "no '/'", {}, s, ""},
  });
}
