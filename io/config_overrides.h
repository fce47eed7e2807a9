// Command-line overrides (`--set a.b.c=VALUE`) and sweep values, applied to the YAML tree
// before validation, so an override is checked exactly like the same value in the file.
//
// Path syntax: dotted keys; a sequence element is a numeric component
// (`scene.fibers.0.diameter`) or, as error messages print it, `scene.fibers[0].diameter`.
// VALUE is YAML (`[0, 0, -9.81]`, `auto`, `1e-5`, `{density: 1000}`). A missing map key is
// created only where the schema (io/config_schema.h) has that key; sequence elements are
// never created.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace fiberdem {

struct OverrideArgument {
  std::string key;         ///< dotted path, trimmed
  std::string value_yaml;  ///< everything after the first '='
};

/// Splits "dotted.key=VALUE". A missing '=' or an empty key is a ConfigError with file
/// label "--set".
OverrideArgument split_override(const std::string& argument);

/// Sets the node at dotted_key to the parsed value_yaml. A bad path (unknown key, index out
/// of range, a path through a scalar) or a value that is not YAML is a ConfigError with
/// file label `file_label`, the key path as typed and the value. On error `root` is left
/// unchanged; on success `root` refers to the updated tree.
void apply_override(YAML::Node& root, const std::string& dotted_key, const std::string& value_yaml,
                    const std::string& file_label);

}  // namespace fiberdem
