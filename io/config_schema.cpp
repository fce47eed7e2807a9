#include "io/config_schema.h"

#include <map>

namespace fiberdem::config_schema {

namespace {

using enum Scope;

// Ordered as docs/configuration.md lists them; the order also sets the order of the
// "allowed keys here" list in messages.
const std::map<std::string_view, std::vector<Key>>& table() {
  static const std::map<std::string_view, std::vector<Key>> levels = {
      {"",
       {{"name", both},
        {"experiment", both},
        {"seed", both},
        {"threads", both},
        {"material", both},
        {"contact", both},
        {"fibers", triaxial},
        {"triaxial", triaxial},
        {"numerics", both},
        {"output", both},
        {"duration", scene},
        {"gravity", both},
        {"global_damping", scene},
        {"scene", scene}}},
      {"material",
       {{"density", both},
        {"youngs_modulus", both},
        {"poisson_ratio", both},
        {"restitution", both},
        {"bond_damping", both}}},
      {"contact", {{"friction", both}, {"wall_friction", both}, {"wall_friction_walls", both}}},
      {"fibers",
       {{"diameter", both},
        {"aspect_ratio", both},
        {"elements_per_fiber", both},
        {"count", both},
        {"total_mass", both}}},
      {"triaxial",
       {{"confining_pressure", both},
        {"initial_solid_fraction", both},
        {"compression_strain_rate", both},
        {"final_strain", both},
        {"servo_gain", both},
        {"servo_integral_steps", both},
        {"servo_max_speed", both},
        {"preparation_tolerance", both},
        {"preparation_force_ratio", both},
        {"preparation_speed_ratio", both},
        {"preparation_fraction_drift", both},
        {"preparation_min_coordination", both},
        {"preparation_max_time", both},
        {"preparation_damping", both},
        {"preparation", both}}},
      {"numerics",
       {{"time_step", both},
        {"time_step_safety", both},
        {"bond_time_step_safety", both},
        {"force_time_step", both},
        {"impact_speed", both},
        {"neighbor_skin", both}}},
      // The strain-paced outputs only mean something under compression, the time-paced
      // one only in a scene: a key that would be silently ignored is an error instead.
      {"output",
       {{"directory", both},
        {"sample_strain", triaxial},
        {"snapshot_strain", triaxial},
        {"bond_force_strains", triaxial},
        {"sample_time", scene},
        {"thermo_interval", both},
        {"checkpoint_interval", triaxial},
        {"checkpoint_wall_minutes", triaxial},
        {"energy_balance", triaxial}}},
      {"scene", {{"fibers", both}, {"walls", both}}},
      {"scene.fibers[]",
       {{"start", both},
        {"end", both},
        {"elements", both},
        {"nodes", both},
        {"rest", both},
        {"diameter", both},
        {"velocity", both},
        {"angular_velocity", both},
        {"fixed", both},
        {"forces", both},
        {"torques", both}}},
      {"scene.fibers[].forces[]", {{"element", both}, {"force", both}}},
      {"scene.fibers[].torques[]", {{"element", both}, {"torque", both}}},
      {"scene.walls[]", {{"point", both}, {"normal", both}, {"velocity", both}}},
  };
  return levels;
}

bool in_kind(Scope scope, ExperimentKind kind) {
  return scope == both || (scope == triaxial) == (kind == ExperimentKind::triaxial);
}

}  // namespace

const std::vector<Key>* keys_at(std::string_view pattern) {
  const auto& levels = table();
  const auto it = levels.find(pattern);
  return it == levels.end() ? nullptr : &it->second;
}

std::vector<std::string> allowed(std::string_view pattern, ExperimentKind kind) {
  std::vector<std::string> names;
  if (const auto* keys = keys_at(pattern))
    for (const Key& k : *keys)
      if (in_kind(k.scope, kind)) names.emplace_back(k.name);
  return names;
}

std::vector<std::string> foreign(std::string_view pattern, ExperimentKind kind) {
  std::vector<std::string> names;
  if (const auto* keys = keys_at(pattern))
    for (const Key& k : *keys)
      if (!in_kind(k.scope, kind)) names.emplace_back(k.name);
  return names;
}

std::vector<std::string> all(std::string_view pattern) {
  std::vector<std::string> names;
  if (const auto* keys = keys_at(pattern))
    for (const Key& k : *keys)
      names.emplace_back(k.name);
  return names;
}

std::string foreign_rule(ExperimentKind kind) {
  return kind == ExperimentKind::scene
             ? "belongs to a triaxial experiment, not to a scene (experiment: scene)"
             : "belongs to a scene experiment, not to a triaxial one (experiment: triaxial)";
}

}  // namespace fiberdem::config_schema
