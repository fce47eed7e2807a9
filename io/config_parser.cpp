// Experiment files: top level and the sections shared by both experiment kinds; the
// scene section is in io/scene_config_parser.cpp, sweeps in io/sweep_config_parser.cpp.
#include "io/config_parser.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "io/config_schema.h"
#include "io/scene_config_parser.h"
#include "io/yaml_reader.h"

namespace fiberdem {

namespace {

constexpr int kIntMax = std::numeric_limits<int>::max();

// Aspect ratios within round-off of 1 are spheres (as for scene fibers, see
// scene_config_parser.cpp).
constexpr double kSphereTolerance = 1e-12;

std::vector<std::string> keys(const char* pattern, ExperimentKind kind) {
  return config_schema::allowed(pattern, kind);
}

// Checks the keys of an optional section against the schema, including keys that belong
// to the other experiment kind.
bool open_section(const YamlReader& section, const char* pattern, ExperimentKind kind) {
  if (!section.present()) return false;
  section.check_keys(keys(pattern, kind), config_schema::foreign(pattern, kind),
                     config_schema::foreign_rule(kind));
  return true;
}

MaterialConfig parse_material(const YamlReader& m, ExperimentKind kind) {
  MaterialConfig c;
  if (!open_section(m, "material", kind)) return c;
  m.read("density", c.density, Interval::above(0.0));
  m.read("youngs_modulus", c.youngs_modulus, Interval::above(0.0));
  m.read("poisson_ratio", c.poisson_ratio, Interval::open(-1.0, 0.5));
  m.read("restitution", c.restitution, Interval::open_closed(0.0, 1.0));
  m.read("bond_damping", c.bond_damping, Interval::closed(0.0, 1.0));
  return c;
}

ContactConfig parse_contact(const YamlReader& m, ExperimentKind kind) {
  ContactConfig c;
  if (!open_section(m, "contact", kind)) return c;
  m.read("friction", c.friction, Interval::at_least(0.0));
  m.read("wall_friction", c.wall_friction, Interval::at_least(0.0));
  if (m.has("wall_friction_walls"))
    c.wall_friction_walls = m.child("wall_friction_walls").choice({"all", "platens"}) == "all"
                                ? WallFrictionWalls::all
                                : WallFrictionWalls::platens;
  return c;
}

FibersConfig parse_fibers(const YamlReader& f, const MaterialConfig& material) {
  FibersConfig c;
  f.check_keys(keys("fibers", ExperimentKind::triaxial));
  c.diameter = f.require("diameter").number(Interval::above(0.0));
  // AR >= 1 is what keeps the element axis length Lc = (AR - 1) d / N non-negative.
  c.aspect_ratio = f.require("aspect_ratio").number(Interval::at_least(1.0));
  if (f.has("elements_per_fiber"))
    c.elements_per_fiber = f.child("elements_per_fiber").count_or_auto();
  if (c.elements_per_fiber > 1 && c.aspect_ratio - 1.0 <= kSphereTolerance)
    f.child("elements_per_fiber")
        .fail("a fiber of aspect ratio 1 is a sphere: elements_per_fiber must be 1 (or auto)");

  const bool has_count = f.has("count"), has_mass = f.has("total_mass");
  if (has_count && has_mass)
    f.child("total_mass").fail("give exactly one of fibers.count and fibers.total_mass, not both");
  if (!has_count && !has_mass)
    f.child("count").fail("required key missing: give exactly one of count and total_mass");
  if (has_count) c.count = static_cast<int>(f.child("count").integer(1, kIntMax));
  if (has_mass) {
    const YamlReader mass = f.child("total_mass");
    c.total_mass = mass.number(Interval::above(0.0));
    // Solid volume of one straight fiber (docs/physics.md, "Elements and fibers"): pi r^2 (L - d) +
    // 4/3 pi r^3.
    const double r = 0.5 * c.diameter;
    const double volume = std::numbers::pi * r * r * (c.aspect_ratio - 1.0) * c.diameter +
                          4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double fiber_mass = material.density * volume;
    if (*c.total_mass < fiber_mass)
      mass.fail("is less than the mass of one fiber (" + format_number(fiber_mass) +
                " kg at this diameter, aspect ratio and density)");
  }
  return c;
}

TriaxialConfig parse_triaxial(const YamlReader& t) {
  TriaxialConfig c;
  t.check_keys(keys("triaxial", ExperimentKind::triaxial));
  c.confining_pressure = t.require("confining_pressure").number(Interval::above(0.0));
  // 0.74 is the densest packing of spheres: no random start can be denser.
  t.read("initial_solid_fraction", c.initial_solid_fraction, Interval::open(0.0, 0.74));
  t.read("compression_strain_rate", c.compression_strain_rate, Interval::above(0.0));
  t.read("final_strain", c.final_strain, Interval::open(0.0, 1.0));
  t.read("servo_gain", c.servo_gain, Interval::open_closed(0.0, 1.0));
  t.read("servo_integral_steps", c.servo_integral_steps, Interval::at_least(0.0));
  if (t.has("servo_max_speed"))
    c.servo_max_speed = t.child("servo_max_speed").number_or_auto(Interval::above(0.0));
  t.read("preparation_tolerance", c.preparation_tolerance, Interval::open(0.0, 1.0));
  t.read("preparation_force_ratio", c.preparation_force_ratio, Interval::open(0.0, 1.0));
  t.read("preparation_speed_ratio", c.preparation_speed_ratio, Interval::open(0.0, 1.0));
  t.read("preparation_fraction_drift", c.preparation_fraction_drift, Interval::open(0.0, 1.0));
  t.read("preparation_min_coordination", c.preparation_min_coordination, Interval::at_least(0.0));
  t.read("preparation_max_time", c.preparation_max_time, Interval::above(0.0));
  t.read("preparation_damping", c.preparation_damping, Interval::at_least(0.0));
  if (t.has("preparation"))
    c.preparation = t.child("preparation").choice({"servo", "deposition"}) == "servo"
                        ? Preparation::servo
                        : Preparation::deposition;
  return c;
}

NumericsConfig parse_numerics(const YamlReader& n, ExperimentKind kind) {
  NumericsConfig c;
  if (!open_section(n, "numerics", kind)) return c;
  if (n.has("time_step")) c.time_step = n.child("time_step").number_or_auto(Interval::above(0.0));
  n.read("time_step_safety", c.time_step_safety, Interval::open_closed(0.0, 1.0));
  n.read("bond_time_step_safety", c.bond_time_step_safety, Interval::open_closed(0.0, 1.0));
  n.read("force_time_step", c.force_time_step);
  if (n.has("impact_speed"))
    c.impact_speed = n.child("impact_speed").number_or_auto(Interval::above(0.0));
  if (n.has("neighbor_skin"))
    c.neighbor_skin = n.child("neighbor_skin").number_or_auto(Interval::above(0.0));
  return c;
}

OutputConfig parse_output(const YamlReader& o, ExperimentKind kind, double final_strain) {
  OutputConfig c;
  if (!open_section(o, "output", kind)) return c;
  if (o.has("directory")) {
    c.directory = o.child("directory").text();
    if (c.directory.empty()) o.child("directory").fail("must not be empty");
  }
  o.read("sample_strain", c.sample_strain, Interval::above(0.0));
  o.read("snapshot_strain", c.snapshot_strain, Interval::at_least(0.0));
  if (o.has("bond_force_strains")) {
    const YamlReader list = o.child("bond_force_strains");
    const Interval range = Interval::open_closed(0.0, final_strain);
    for (std::size_t i = 0; i < list.sequence_size(); ++i) {
      const YamlReader item = list.element(i);
      const double strain = item.number();
      if (!range.contains(strain)) item.fail(range.rule() + " (0, triaxial.final_strain]");
      if (!c.bond_force_strains.empty() && strain <= c.bond_force_strains.back())
        item.fail("must be greater than the previous entry (" +
                  format_number(c.bond_force_strains.back()) + "): strictly increasing");
      c.bond_force_strains.push_back(strain);
    }
  }
  if (o.has("sample_time")) c.sample_time = o.child("sample_time").number(Interval::above(0.0));
  o.read("thermo_interval", c.thermo_interval, 1, kIntMax);
  o.read("checkpoint_interval", c.checkpoint_interval, Interval::at_least(0.0));
  o.read("checkpoint_wall_minutes", c.checkpoint_wall_minutes, Interval::at_least(0.0));
  o.read("energy_balance", c.energy_balance);
  return c;
}

void check_file_stem(const YamlReader& r, const std::string& name) {
  if (name.empty()) r.fail("must not be empty (it is the result file name)");
  if (name.find('/') != std::string::npos || name.find('\\') != std::string::npos)
    r.fail("must be a file name without a folder (no '/'); use output.directory for the folder");
  if (name == "." || name == "..") r.fail("must be a file name, not '.' or '..'");
}

std::string default_name(const std::string& file_label) {
  const std::string stem = std::filesystem::path(file_label).stem().string();
  const bool usable =
      !stem.empty() && stem != "." && stem != ".." && stem.find('\\') == std::string::npos;
  return usable ? stem : "experiment";
}

ExperimentConfig build_experiment(const YAML::Node& tree, const std::string& file_label) {
  const YamlReader root(tree, "", file_label);
  if (!tree.IsDefined() || tree.IsNull())
    throw ConfigError(file_label, "", "",
                      "the file is empty: an experiment file is a map of keys, at least "
                      "'experiment: triaxial' or 'experiment: scene'");
  if (!tree.IsMap()) root.fail("the top level must be a map of keys (experiment: ..., ...)");

  ExperimentConfig c;
  // A misspelt `experiment` key is better reported as a typo than as a missing key.
  if (!root.has("experiment")) root.check_keys(config_schema::all(""));
  const std::string kind_name = root.require("experiment").choice({"triaxial", "scene"});
  const ExperimentKind kind =
      kind_name == "triaxial" ? ExperimentKind::triaxial : ExperimentKind::scene;
  c.experiment = kind;
  open_section(root, "", kind);

  c.name = default_name(file_label);
  if (root.has("name")) {
    c.name = root.child("name").text();
    check_file_stem(root.child("name"), c.name);
  }
  if (root.has("seed")) c.seed = static_cast<std::uint64_t>(root.child("seed").integer(0));
  root.read("threads", c.threads, 0, kIntMax);
  c.material = parse_material(root.child("material"), kind);
  c.contact = parse_contact(root.child("contact"), kind);
  if (kind == ExperimentKind::triaxial) {
    c.fibers = parse_fibers(root.child("fibers"), c.material);
    c.triaxial = parse_triaxial(root.child("triaxial"));
  } else {
    c.duration = root.require("duration").number(Interval::above(0.0));
    root.read("global_damping", c.global_damping, Interval::at_least(0.0));
    c.scene = parse_scene_section(root.child("scene"));
  }
  root.read("gravity", c.gravity);
  // The deposition lets the fibers fall onto the bottom wall: a gravity given for it must
  // point there (zero gravity means the default 9.81 m/s^2 along -z).
  if (kind == ExperimentKind::triaxial && c.triaxial.preparation == Preparation::deposition &&
      c.gravity != Vec3::Zero() && !(c.gravity.z() < 0.0))
    root.child("gravity").fail(
        "must point down (negative z component, toward the bottom wall) with "
        "triaxial.preparation: deposition, or be left out (then 9.81 m/s^2 along -z)");
  c.numerics = parse_numerics(root.child("numerics"), kind);
  c.output = parse_output(root.child("output"), kind, c.triaxial.final_strain);
  return c;
}

// The YAML that ran: the tree after overrides, with `name` written first when it was
// defaulted from the file name, so that the text alone reproduces the run.
std::string emit_tree(const YAML::Node& tree, const std::string& name) {
  YAML::Emitter out;
  const bool named = tree["name"].IsDefined();
  if (named) {
    out << tree;
  } else {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << name;
    for (const auto& entry : tree)
      out << YAML::Key << entry.first << YAML::Value << entry.second;
    out << YAML::EndMap;
  }
  return std::string(out.c_str()) + "\n";
}

}  // namespace

ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& file_label,
                                  const std::vector<std::string>& overrides) {
  YAML::Node tree = load_yaml_document(yaml_text, file_label);
  for (const std::string& argument : overrides) {
    const OverrideArgument o = split_override(argument);
    apply_override(tree, o.key, o.value_yaml, "--set");
  }
  return parse_experiment_tree(tree, file_label);
}

ExperimentConfig parse_experiment_tree(const YAML::Node& tree, const std::string& file_label) {
  ExperimentConfig c = build_experiment(tree, file_label);
  c.yaml = emit_tree(tree, c.name);
  return c;
}

ExperimentConfig load_experiment(const std::string& path,
                                 const std::vector<std::string>& overrides) {
  ExperimentConfig c = parse_experiment(read_text_file(path), path, overrides);
  c.source_file = path;
  return c;
}

}  // namespace fiberdem
