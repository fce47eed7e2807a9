// Sweep files (docs/file-format.md, "Sweep file"): a base experiment, replicas and
// the varied keys. A sweep is validated completely when it loads: every parameter point
// (one value of each varied key) is applied to the base exactly as the sweep runner will
// apply it, and the resulting experiment is validated, so a sweep never fails on its 37th
// case. A value that is valid only together with another varied value (a final strain and
// bond-force strains beyond the base's) is accepted.
#include <filesystem>
#include <limits>
#include <optional>

#include "io/config_parser.h"
#include "io/yaml_reader.h"

namespace fiberdem {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kSweepKeys = {"base", "name", "replicas", "vary"};

// A varied value as YAML text, complete (written() shortens long values for messages).
std::string value_text(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

std::string resolve_base(const YamlReader& base, const std::string& sweep_path) {
  const fs::path written_path(base.text());
  if (written_path.empty()) base.fail("must name the base experiment file");
  const fs::path resolved =
      written_path.is_absolute() ? written_path : fs::path(sweep_path).parent_path() / written_path;
  const std::string result = resolved.lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec))
    base.fail("file not found: " + result + " (base is relative to the sweep file's folder)");
  if (is_sweep_file(result)) base.fail("is a sweep file; base must be an experiment file");
  return result;
}

// The base parsed again for each check, not cloned: a clone's nodes lose their positions in
// the base file, which its errors report. An error of the override itself (a path the
// schema does not have) is thrown at once; an invalid resulting experiment is returned.
std::optional<ConfigError> experiment_error(
    const std::string& base_text, const std::string& base_path,
    const std::vector<std::pair<std::string, std::string>>& overrides, const YamlReader& item) {
  YAML::Node tree = load_yaml_document(base_text, base_path);
  for (const auto& [key, value] : overrides) {
    try {
      apply_override(tree, key, value, item.file());
    } catch (const ConfigError& e) {
      throw ConfigError(e.file(), "vary." + e.key(), e.value(), e.rule(), item.line(),
                        item.column());
    }
  }
  try {
    parse_experiment_tree(tree, base_path);
  } catch (const ConfigError& e) {
    return e;
  }
  return std::nullopt;
}

// A varied value as the sweep file wrote it, with what it gives applied to the base alone.
struct VaryValue {
  YamlReader item;
  std::string text;
  std::optional<ConfigError> alone;
};

ConfigError invalid_value(const VaryValue& v) {
  return ConfigError(v.item.file(), v.item.path(), v.text,
                     std::string("gives an invalid experiment: ") + v.alone->what(), v.item.line(),
                     v.item.column());
}

// Every parameter point, in the order of expand_sweep (mixed radix, last key fastest). A
// failing point is reported at one of its values that fails on its own, when there is one
// (the usual case, a value out of range), else as the combination.
void check_points(const std::string& base_text, const std::string& base_path,
                  const std::vector<std::pair<std::string, std::vector<VaryValue>>>& vary,
                  const std::string& sweep_path) {
  std::size_t points = 1;
  for (const auto& [key, values] : vary)
    points *= values.size();
  for (std::size_t p = 0; p < points; ++p) {
    std::vector<const VaryValue*> chosen(vary.size());
    std::size_t rest = p;
    for (std::size_t k = vary.size(); k-- > 0;) {
      chosen[k] = &vary[k].second[rest % vary[k].second.size()];
      rest /= vary[k].second.size();
    }
    std::vector<std::pair<std::string, std::string>> overrides;
    for (std::size_t k = 0; k < vary.size(); ++k)
      overrides.emplace_back(vary[k].first, chosen[k]->text);
    const std::optional<ConfigError> error =
        experiment_error(base_text, base_path, overrides, chosen.front()->item);
    if (!error) continue;
    for (const VaryValue* v : chosen)
      if (v->alone) throw invalid_value(*v);
    std::string point;
    for (const auto& [key, text] : overrides)
      point += (point.empty() ? "" : ", ") + key + "=" + text;
    throw ConfigError(
        sweep_path, "vary", point,
        std::string("this combination gives an invalid experiment: ") + error->what());
  }
}

}  // namespace

bool is_sweep_file(const std::string& path) {
  try {
    const YAML::Node root = load_yaml_document(read_text_file(path), path);
    if (!root.IsMap()) return false;
    return root["base"].IsDefined() || root["vary"].IsDefined();
  } catch (const ConfigError&) {
    return false;  // unreadable or not YAML: the caller's load reports why
  }
}

SweepConfig load_sweep(const std::string& path) {
  const YAML::Node tree = load_yaml_document(read_text_file(path), path);
  const YamlReader root(tree, "", path);
  if (!tree.IsDefined() || tree.IsNull())
    throw ConfigError(path, "", "", "the file is empty: a sweep file needs at least 'base'");
  if (!tree.IsMap()) root.fail("the top level must be a map of keys (base: ..., vary: ...)");
  root.check_keys(kSweepKeys);

  SweepConfig sweep;
  sweep.source_file = path;
  sweep.base = resolve_base(root.require("base"), path);
  // The base on its own must be valid; its errors name the base file.
  const std::string base_text = read_text_file(sweep.base);
  parse_experiment(base_text, sweep.base);

  sweep.name = fs::path(path).stem().string();
  if (root.has("name")) {
    const YamlReader name = root.child("name");
    sweep.name = name.text();
    if (sweep.name.empty() || sweep.name.find('/') != std::string::npos || sweep.name == "." ||
        sweep.name == "..")
      name.fail("must be a file name without a folder (not empty, no '/')");
  }
  root.read("replicas", sweep.replicas, 1, std::numeric_limits<int>::max());

  if (root.has("vary")) {
    const YamlReader vary = root.child("vary");
    vary.check_keys(vary.keys());  // any dotted key; rejects duplicates and non-scalar keys
    std::vector<std::pair<std::string, std::vector<VaryValue>>> checked;
    for (const std::string& key : vary.keys()) {
      const YamlReader values = vary.child(key);
      if (key == "seed")
        values.fail("seed may not be varied: replicas own it (seeds seed, seed+1, ...)");
      const std::size_t count = values.sequence_size();
      if (count == 0) values.fail("must list at least one value");
      std::vector<VaryValue> texts;
      for (std::size_t j = 0; j < count; ++j) {
        const YamlReader item = values.element(j);
        const std::string text = value_text(item.node());
        texts.push_back({item, text, experiment_error(base_text, sweep.base, {{key, text}}, item)});
      }
      checked.emplace_back(key, std::move(texts));
    }
    check_points(base_text, sweep.base, checked, path);
    for (const auto& [key, values] : checked) {
      std::vector<std::string> texts;
      for (const VaryValue& v : values)
        texts.push_back(v.text);
      sweep.vary.emplace_back(key, std::move(texts));
    }
  }
  return sweep;
}

}  // namespace fiberdem
