#include "io/config_overrides.h"

#include <algorithm>
#include <vector>

#include "io/config_error.h"
#include "io/config_schema.h"
#include "io/yaml_reader.h"

namespace fiberdem {

namespace {

struct Step {
  std::string name;        ///< map key or decimal index
  bool bracketed = false;  ///< written "[n]": must index a sequence
};

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

bool is_index(const std::string& s) {
  return !s.empty() && s.size() < 10 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// "scene.fibers[0].diameter" and "scene.fibers.0.diameter" -> scene, fibers, 0, diameter.
std::vector<Step> parse_path(const std::string& dotted_key, const std::string& value,
                             const std::string& file_label) {
  auto bad = [&](const std::string& why) -> ConfigError {
    return ConfigError(file_label, dotted_key, value, "malformed key: " + why);
  };
  std::vector<Step> steps;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted_key.find('.', start);
    const std::string piece =
        dotted_key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const std::size_t bracket = piece.find('[');
    const std::string name = piece.substr(0, bracket);
    if (name.empty()) throw bad("empty component (two dots, or a dot or '[' at an end)");
    steps.push_back({name, false});
    for (std::size_t p = bracket; p != std::string::npos;) {
      const std::size_t close = piece.find(']', p);
      if (close == std::string::npos) throw bad("'[' without ']'");
      const std::string index = piece.substr(p + 1, close - p - 1);
      if (!is_index(index)) throw bad("[" + index + "] is not an element index");
      steps.push_back({index, true});
      p = close + 1 == piece.size() ? std::string::npos : close + 1;
      if (p != std::string::npos && piece[p] != '[') throw bad("text after ']'");
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return steps;
}

}  // namespace

OverrideArgument split_override(const std::string& argument) {
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos)
    throw ConfigError("--set", "", argument, "must be KEY=VALUE (e.g. contact.friction=0.4)");
  OverrideArgument result{trim(argument.substr(0, eq)), argument.substr(eq + 1)};
  if (result.key.empty())
    throw ConfigError("--set", "", argument, "empty key before '=' (must be KEY=VALUE)");
  return result;
}

void apply_override(YAML::Node& root, const std::string& dotted_key, const std::string& value_yaml,
                    const std::string& file_label) {
  const std::vector<Step> steps = parse_path(trim(dotted_key), value_yaml, file_label);
  YAML::Node value;
  try {
    // Without a position: the value is not in the file, so its errors name no line in it.
    value = without_position(YAML::Load(normalize_line_breaks(value_yaml)));
  } catch (const YAML::ParserException& e) {
    throw ConfigError(
        file_label, dotted_key, value_yaml,
        "the value is not valid YAML (column " + std::to_string(e.mark.column + 1) + "): " + e.msg);
  }

  // Two passes with the same checks: the first only looks, so that a failure half-way leaves
  // the caller's tree untouched; the second changes it. In place, not on a copy: YAML::Clone
  // drops the positions of the file's nodes, which the parser's errors report.
  for (const bool change : {false, true}) {
    YAML::Node current = root;  // copy-construction shares the node; it does not assign
    std::string pattern;        // schema pattern of `current`: indices as "[]"
    std::string typed;          // the path typed so far, for messages
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const Step& step = steps[i];
      const bool last = i + 1 == steps.size();
      const std::string parent = typed;
      typed += step.bracketed ? "[" + step.name + "]" : (typed.empty() ? "" : ".") + step.name;
      const YAML::Node& lookup = current;  // const: a look-up must not insert anything
      YAML::Node next;
      if (current.IsSequence()) {
        if (!is_index(step.name))
          throw ConfigError(file_label, typed, value_yaml,
                            "'" + parent + "' is a sequence: give an element index (0 to " +
                                std::to_string(static_cast<long>(current.size()) - 1) + ")");
        const std::size_t index = std::stoul(step.name);
        if (index >= current.size())
          throw ConfigError(file_label, typed, value_yaml,
                            "index out of range: '" + parent + "' has " +
                                std::to_string(current.size()) + " elements");
        if (last) {
          if (change) current[index] = value;
          break;
        }
        next.reset(lookup[index]);
        pattern += "[]";
      } else if (current.IsMap() || current.IsNull()) {
        if (step.bracketed)
          throw ConfigError(file_label, typed, value_yaml,
                            (parent.empty() ? std::string("the top level") : "'" + parent + "'") +
                                " is a map, not a sequence: it has no element [" + step.name + "]");
        const bool exists = lookup[step.name].IsDefined();
        if (!exists) {
          const auto* keys = config_schema::keys_at(pattern);
          if (keys == nullptr)
            throw ConfigError(file_label, typed, value_yaml,
                              "'" + parent + "' has no sub-keys (it is a value)");
          const std::vector<std::string> allowed = config_schema::all(pattern);
          if (std::find(allowed.begin(), allowed.end(), step.name) == allowed.end())
            throw ConfigError(file_label, typed, "", unknown_key_rule(step.name, allowed));
        }
        if (last) {
          if (change) current[step.name] = value;
          break;
        }
        if (!exists && (steps[i + 1].bracketed || is_index(steps[i + 1].name)))
          throw ConfigError(file_label, typed, value_yaml,
                            "is not in the file, and --set does not create sequence elements: "
                            "set the whole sequence (" +
                                typed + "=[...])");
        if (exists) {
          next.reset(lookup[step.name]);
        } else if (change) {
          current[step.name] = YAML::Node(YAML::NodeType::Map);
          next.reset(lookup[step.name]);
        } else {
          next.reset(YAML::Node(YAML::NodeType::Map));  // what the change will insert
        }
        pattern += (pattern.empty() ? "" : ".") + step.name;
      } else {
        throw ConfigError(
            file_label, parent, written(current),
            "is a value, not a map or sequence: cannot set '" + step.name + "' inside it");
      }
      current.reset(next);
    }
  }
}

}  // namespace fiberdem
