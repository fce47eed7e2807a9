#include "drivers/analyze_command.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "fiberdem_version.h"
#include "io/config_error.h"
#include "io/h5_file.h"
#include "io/result_writer.h"

namespace fs = std::filesystem;

namespace fiberdem {

namespace {

using analysis::ForceSample;

double config_double(const YAML::Node& config, const char* section, const char* key) {
  const YAML::Node s = config[section];
  if (!s || !s[key]) return std::nan("");
  try {
    return s[key].as<double>();
  } catch (const YAML::Exception&) {
    return std::nan("");  // e.g. `auto`
  }
}

// /bond_forces/<k>/<dataset> (k = 0, 1, ...) in order of k, with each group's strain.
std::vector<ForceSample> read_force_samples(const h5::File& f, const std::string& group,
                                            const std::string& dataset) {
  std::vector<ForceSample> out;
  if (!f.exists(group)) return out;
  std::vector<std::string> keys = f.list(group);
  std::sort(keys.begin(), keys.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;  // numeric order of 0, 1, ... 10
  });
  for (const std::string& k : keys) {
    const std::string path = group + "/" + k + "/" + dataset;
    if (!f.exists(path)) continue;
    out.push_back({f.read_double_attribute(group + "/" + k, "strain"), f.read_doubles(path)});
  }
  return out;
}

void write_histogram(h5::File& f, const std::string& group, const analysis::Histogram& h,
                     double strain) {
  f.write_dataset(group + "/bins", h.edges, {h.edges.size()});
  f.write_dataset(group + "/density", h.density, {h.density.size()});
  f.write_dataset(group + "/counts", h.counts, {h.counts.size()});
  f.write_scalar(group + "/strain", strain);
  f.write_scalar(group + "/samples", static_cast<std::int64_t>(h.samples));
  f.write_scalar(group + "/outside", static_cast<std::int64_t>(h.outside));
}

}  // namespace

ResultSummary summarize_result(const std::string& path) {
  const h5::File f = h5::File::open_read(path);
  ResultSummary r;
  r.file = path;
  r.status = f.read_string_attribute("/provenance", "status");
  r.elements = f.read_int_attribute("/provenance", "elements");
  r.steps = f.read_int_attribute("/provenance", "steps");
  r.wall_seconds = f.read_double_attribute("/provenance", "wall_seconds");
  try {
    r.cpu_seconds = f.read_double_attribute("/provenance", "cpu_seconds");
  } catch (const h5::H5Error&) {
    r.cpu_seconds = NAN;  // written before CPU time was recorded
  }
  try {
    r.restarts = f.read_int_attribute("/provenance", "restarts");
  } catch (const h5::H5Error&) {
    r.restarts = 0;  // written before restarts existed
  }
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

FileAnalysis analyze_file(const std::string& path, const analysis::AnalysisOptions& options) {
  FileAnalysis a;
  a.run.file = path;
  try {
    a.run = summarize_result(path);
    const h5::File f = h5::File::open_read(path);
    const YAML::Node config = YAML::Load(f.read_string_attribute("/", "config"));
    a.confining_pressure = config_double(config, "triaxial", "confining_pressure");
    a.aspect_ratio = config_double(config, "fibers", "aspect_ratio");
    a.friction = config_double(config, "contact", "friction");
    a.triaxial = f.exists("/timeseries/stress_axial");
    if (!a.triaxial) return a;
    analysis::TriaxialData d;
    d.confining_pressure = a.confining_pressure;
    d.strain = f.read_doubles("/timeseries/strain");
    d.stress_axial = f.read_doubles("/timeseries/stress_axial");
    if (f.exists("/timeseries/solid_fraction"))
      d.solid_fraction = f.read_doubles("/timeseries/solid_fraction");
    d.bond_forces = read_force_samples(f, "/bond_forces", "axial_normalized");
    d.contact_forces = read_force_samples(f, "/contact_forces", "normal");
    if (d.strain.empty()) {
      a.error = "no time-series samples (the run stopped before compression)";
      return a;
    }
    a.result = analysis::analyze_triaxial(d, options);
    a.analyzed = true;
  } catch (const std::exception& e) {
    a.error = e.what();
  }
  return a;
}

void write_analysis(const std::string& path, const FileAnalysis& a,
                    const analysis::AnalysisOptions& o) {
  if (!a.analyzed) return;
  const analysis::TriaxialAnalysis& r = a.result;
  h5::File f = h5::File::open_write(path);
  f.remove("/analysis");  // a re-analysis replaces the group whole
  const std::string g = "/analysis/";
  f.write_attribute("/analysis", "fiberdem_version", FIBERDEM_VERSION);
  f.write_attribute("/analysis", "written", utc_timestamp());
  // The contract's four.
  f.write_scalar(g + "power_law_c", r.fit.c);
  f.write_string(g + "regime", analysis::regime_name(r.regime));
  f.write_scalar(g + "beta_b", r.beta_b.beta);
  f.write_dataset(g + "fit_strain_range",
                  std::vector<double>{r.fit.strain_first, r.fit.strain_last}, {2});
  // The fit.
  f.write_scalar(g + "c_stderr", r.fit.c_stderr);
  f.write_scalar(g + "fit_r2", r.fit.r2);
  f.write_scalar(g + "fit_prefactor", r.fit.prefactor);
  f.write_scalar(g + "fit_points", static_cast<std::int64_t>(r.fit.points));
  f.write_scalar(g + "fit_excluded", static_cast<std::int64_t>(r.fit.excluded));
  f.write_string(g + "fit_status", r.fit.valid ? "ok" : r.fit.reason);
  f.write_dataset(g + "fit_window", std::vector<double>{o.window.strain_min, o.window.strain_max},
                  {2});
  f.write_dataset(g + "regime_thresholds",
                  std::vector<double>{o.thresholds.yield_max_c, o.thresholds.hardening_min_c}, {2});
  f.write_scalar(g + "regime_margin", r.regime_margin);
  // The curve.
  f.write_scalar(g + "confining_pressure", a.confining_pressure);
  f.write_scalar(g + "peak_normalized_stress", r.curve.peak_normalized_stress);
  f.write_scalar(g + "peak_strain", r.curve.peak_strain);
  f.write_scalar(g + "final_normalized_stress", r.curve.final_normalized_stress);
  f.write_scalar(g + "final_strain", r.curve.final_strain);
  f.write_scalar(g + "initial_solid_fraction", r.curve.initial_solid_fraction);
  f.write_scalar(g + "final_solid_fraction", r.curve.final_solid_fraction);
  f.write_scalar(g + "solid_fraction_change", r.curve.solid_fraction_change);
  // Bond forces.
  if (r.has_bond_forces) {
    f.write_scalar(g + "beta_b_stderr", r.beta_b.beta_stderr);
    f.write_scalar(g + "beta_b_threshold", r.beta_b.threshold);
    f.write_scalar(g + "beta_b_tail_samples", static_cast<std::int64_t>(r.beta_b.tail));
    f.write_scalar(g + "beta_b_strain", r.bond_force_strain);
    f.write_dataset(g + "beta_b_by_sample", r.beta_b_by_sample, {r.beta_b_by_sample.size()});
    f.write_dataset(g + "bond_force_sample_strains", r.bond_force_sample_strains,
                    {r.bond_force_sample_strains.size()});
    write_histogram(f, g + "bond_force_pdf", r.bond_force_pdf, r.bond_force_strain);
  }
  if (r.has_contact_forces) {
    f.write_scalar(g + "contact_force_mean", r.contact_force_mean);
    f.write_scalar(g + "contact_force_beta", r.contact_beta.beta);
    f.write_scalar(g + "contact_force_beta_stderr", r.contact_beta.beta_stderr);
    write_histogram(f, g + "contact_force_pdf", r.contact_force_pdf, r.contact_force_strain);
  }
  f.close();
}

FileAnalysis analyze_result_file(const std::string& path, const analysis::AnalysisOptions& o) {
  FileAnalysis a = analyze_file(path, o);
  write_analysis(path, a, o);
  return a;
}

std::string csv_number(double x) {
  return std::isfinite(x) ? fmt::format("{:.6g}", x) : "nan";
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\n\r") == std::string::npos) {
      line += f;
      continue;
    }
    line += '"';
    for (char ch : f) {
      if (ch == '"') line += '"';
      line += (ch == '\n' || ch == '\r') ? ' ' : ch;
    }
    line += '"';
  }
  return line;
}

std::vector<std::string> analysis_csv_columns() {
  return {"power_law_c",
          "c_stderr",
          "fit_r2",
          "regime",
          "beta_b",
          "beta_b_stderr",
          "peak_normalized_stress",
          "final_normalized_stress",
          "initial_solid_fraction",
          "final_solid_fraction",
          "solid_fraction_change",
          "contact_force_beta"};
}

std::vector<std::string> analysis_csv_fields(const FileAnalysis& a) {
  const analysis::TriaxialAnalysis& r = a.result;
  if (!a.analyzed) return std::vector<std::string>(analysis_csv_columns().size(), "");
  return {csv_number(r.fit.c),
          csv_number(r.fit.c_stderr),
          csv_number(r.fit.r2),
          analysis::regime_name(r.regime),
          csv_number(r.beta_b.beta),
          csv_number(r.beta_b.beta_stderr),
          csv_number(r.curve.peak_normalized_stress),
          csv_number(r.curve.final_normalized_stress),
          csv_number(r.curve.initial_solid_fraction),
          csv_number(r.curve.final_solid_fraction),
          csv_number(r.curve.solid_fraction_change),
          csv_number(r.contact_beta.beta)};
}

int analyze_command(const std::string& target, const std::string& csv_path,
                    const analysis::AnalysisOptions& options) {
  const std::vector<std::string> files = result_files(target);
  std::vector<std::string> header = {
      "file",  "experiment",     "status",       "elements",
      "steps", "simulated_time", "wall_seconds", "final_kinetic_energy"};
  for (const char* c : {"aspect_ratio", "friction", "confining_pressure"})
    header.push_back(c);
  for (const std::string& c : analysis_csv_columns())
    header.push_back(c);
  header.push_back("error");
  header.push_back("cpu_seconds");
  std::vector<std::string> rows;
  int failures = 0;
  for (const std::string& file : files) {
    FileAnalysis a = analyze_file(file, options);
    if (a.analyzed) {
      try {
        write_analysis(file, a, options);
      } catch (const h5::H5Error& e) {
        a.error = e.what();
      }
    }
    if (!a.error.empty()) ++failures;
    const ResultSummary& r = a.run;
    std::vector<std::string> row = {fs::path(file).filename().string(),
                                    r.experiment,
                                    r.status,
                                    std::to_string(r.elements),
                                    std::to_string(r.steps),
                                    fmt::format("{:.6g}", r.simulated_time),
                                    fmt::format("{:.6g}", r.wall_seconds),
                                    fmt::format("{:.6g}", r.final_kinetic_energy)};
    for (double v : {a.aspect_ratio, a.friction, a.confining_pressure})
      row.push_back(a.triaxial ? csv_number(v) : "");
    for (std::string& f : analysis_csv_fields(a))
      row.push_back(std::move(f));
    row.push_back(a.error);
    row.push_back(csv_number(r.cpu_seconds));
    rows.push_back(csv_line(row));
  }
  std::printf("%s\n", csv_line(header).c_str());
  for (const auto& row : rows)
    std::printf("%s\n", row.c_str());
  if (!csv_path.empty()) {
    std::ofstream csv(csv_path);
    if (!csv) throw ConfigError("--csv", "--csv", csv_path, "cannot be written");
    csv << csv_line(header) << "\n";
    for (const auto& row : rows)
      csv << row << "\n";
  }
  if (failures)
    std::fprintf(stderr,
                 "fiberdem analyze: %d of %zu files could not be analysed (see the error column)\n",
                 failures, files.size());
  return failures ? 1 : 0;
}

}  // namespace fiberdem
