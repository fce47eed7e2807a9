#include "drivers/analyze_command.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "io/config_error.h"
#include "io/h5_file.h"

namespace fs = std::filesystem;

namespace fiberdem {

ResultSummary summarize_result(const std::string& path) {
  const h5::File f = h5::File::open_read(path);
  ResultSummary r;
  r.file = path;
  r.status = f.read_string_attribute("/provenance", "status");
  r.elements = f.read_int_attribute("/provenance", "elements");
  r.steps = f.read_int_attribute("/provenance", "steps");
  r.wall_seconds = f.read_double_attribute("/provenance", "wall_seconds");
  const YAML::Node config = YAML::Load(f.read_string_attribute("/", "config"));
  r.experiment = config["experiment"] ? config["experiment"].as<std::string>() : "?";
  if (f.exists("/timeseries/time")) {
    const std::vector<double> t = f.read_doubles("/timeseries/time");
    if (!t.empty()) r.simulated_time = t.back();
  }
  if (f.exists("/timeseries/kinetic_energy")) {
    const std::vector<double> e = f.read_doubles("/timeseries/kinetic_energy");
    if (!e.empty()) r.final_kinetic_energy = e.back();
  }
  return r;
}

std::vector<std::string> result_files(const std::string& p) {
  if (!fs::exists(p)) throw ConfigError("", "", p, "no such result file or folder");
  if (!fs::is_directory(p)) return {p};
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(p))
    if (entry.is_regular_file() && entry.path().extension() == ".h5")
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw ConfigError("", "", p, "folder holds no .h5 result files");
  return files;
}

int analyze_command(const std::string& target, const std::string& csv_path) {
  const std::vector<std::string> files = result_files(target);
  const std::string header =
      "file,experiment,status,elements,steps,simulated_time,wall_seconds,final_kinetic_energy";
  std::vector<std::string> rows;
  for (const std::string& file : files) {
    const ResultSummary r = summarize_result(file);
    rows.push_back(fmt::format("{},{},{},{},{},{:.6g},{:.6g},{:.6g}", fs::path(r.file).filename().string(),
                               r.experiment, r.status, r.elements, r.steps, r.simulated_time,
                               r.wall_seconds, r.final_kinetic_energy));
  }
  std::printf("%s\n", header.c_str());
  for (const auto& row : rows) std::printf("%s\n", row.c_str());
  if (!csv_path.empty()) {
    std::ofstream csv(csv_path);
    if (!csv) throw ConfigError("--csv", "--csv", csv_path, "cannot be written");
    csv << header << "\n";
    for (const auto& row : rows) csv << row << "\n";
  }
  return 0;
}

}  // namespace fiberdem
