#include "io/checkpoint.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "io/yaml_reader.h"

namespace fiberdem {

std::string checkpoint_path_for(const std::string& result_path) {
  return std::filesystem::path(result_path).replace_extension(".checkpoint.h5").string();
}

void write_checkpoint(const std::string& path, const CheckpointHeader& h,
                      const SimulationState& state, const ResultPosition& result,
                      const std::function<void(h5::File&)>& extra) {
  const std::string tmp = path + ".tmp";
  {
    h5::File f = h5::File::create(tmp);
    f.write_attribute("/", "format", h.format);
    f.write_attribute("/", "version", h.version);
    f.write_attribute("/", "git_hash", h.git_hash);
    f.write_attribute("/", "config", h.config_yaml);
    f.write_attribute("/", "result", h.result_file);
    f.write_attribute("/", "started", h.started);
    f.write_attribute("/", "wall_seconds", h.wall_seconds);
    f.write_attribute("/", "cpu_seconds", h.cpu_seconds);
    f.write_attribute("/", "restarts", h.restarts);
    write_simulation_state(f, "/simulation", state);
    std::string objects, names;
    std::vector<std::int64_t> rows;
    for (const std::string& o : result.objects)
      objects += o + "\n";
    for (const auto& [name, n] : result.series) {
      names += name + "\n";
      rows.push_back(static_cast<std::int64_t>(n));
    }
    f.write_string("/result/objects", objects);
    f.write_string("/result/series_names", names);
    f.write_dataset("/result/series_rows", rows, {rows.size()});
    if (extra) extra(f);
    f.close();
  }
  std::filesystem::rename(tmp, path);
}

CheckpointHeader read_checkpoint_header(const h5::File& f) {
  CheckpointHeader h;
  h.format = f.read_string_attribute("/", "format");
  if (h.format != kCheckpointFormat)
    throw h5::H5Error("HDF5 file '" + f.path() + "': format '" + h.format + "', not '" +
                      kCheckpointFormat + "'");
  h.version = f.read_string_attribute("/", "version");
  h.git_hash = f.read_string_attribute("/", "git_hash");
  h.config_yaml = f.read_string_attribute("/", "config");
  h.result_file = f.read_string_attribute("/", "result");
  h.started = f.read_string_attribute("/", "started");
  h.wall_seconds = f.read_double_attribute("/", "wall_seconds");
  try {
    h.cpu_seconds = f.read_double_attribute("/", "cpu_seconds");
  } catch (const h5::H5Error&) {
    h.cpu_seconds = 0.0;  // written before CPU time was recorded: counts from this attempt
  }
  h.restarts = static_cast<std::uint64_t>(f.read_int_attribute("/", "restarts"));
  return h;
}

SimulationState read_checkpoint_state(const h5::File& f) {
  return read_simulation_state(f, "/simulation");
}

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    out.push_back(text.substr(begin, end - begin));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return out;
}

}  // namespace

ResultPosition read_checkpoint_result(const h5::File& f) {
  ResultPosition p;
  p.objects = lines(f.read_string("/result/objects"));
  const std::vector<std::string> names = lines(f.read_string("/result/series_names"));
  const std::vector<std::int64_t> rows = f.read_ints("/result/series_rows");
  if (rows.size() != names.size())
    throw h5::H5Error("HDF5 file '" + f.path() + "': /result/series_rows has " +
                      std::to_string(rows.size()) + " entries for " + std::to_string(names.size()) +
                      " series");
  for (std::size_t k = 0; k < names.size(); ++k)
    p.series.emplace_back(names[k], static_cast<std::uint64_t>(rows[k]));
  return p;
}

namespace {

std::string show(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "(not set)";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

ConfigDifference difference(const YAML::Node& a, const YAML::Node& b, const std::string& key) {
  const bool a_set = a.IsDefined() && !a.IsNull(), b_set = b.IsDefined() && !b.IsNull();
  const ConfigDifference differs{key.empty() ? "(top level)" : key, show(a), show(b)};
  if (a_set != b_set || (a_set && a.Type() != b.Type())) return differs;
  if (!a_set) return {};
  if (a.IsScalar()) return a.Scalar() == b.Scalar() ? ConfigDifference{} : differs;
  if (a.IsSequence()) {
    if (a.size() != b.size()) return differs;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (ConfigDifference d = difference(a[i], b[i], key + "[" + std::to_string(i) + "]");
          !d.key.empty())
        return d;
    return {};
  }
  std::set<std::string> keys;
  for (const auto& e : a)
    keys.insert(e.first.as<std::string>());
  for (const auto& e : b)
    keys.insert(e.first.as<std::string>());
  for (const std::string& k : keys)
    if (ConfigDifference d = difference(a[k], b[k], key.empty() ? k : key + "." + k);
        !d.key.empty())
      return d;
  return {};
}

}  // namespace

ConfigDifference config_difference(const std::string& yaml_a, const std::string& yaml_b) {
  return difference(load_yaml_document(yaml_a, "checkpoint config"),
                    load_yaml_document(yaml_b, "config"), "");
}

}  // namespace fiberdem
