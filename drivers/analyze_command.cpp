#include "drivers/analyze_command.h"

#include <fmt/format.h>
#include <hdf5.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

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

// --- /analysis through the HDF5 C API: the io layer has no deletion of a group and no
// --- string or scalar datasets, which the contract's /analysis/regime needs.

struct Handle {
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw h5::H5Error(fmt::format("HDF5 file '{}': write_analysis: {}", path, what));
}

class AnalysisGroup {
 public:
  AnalysisGroup(const std::string& path) : path_(path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, not prints
    file_.id = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (file_.id < 0) fail(path, "cannot open the file for writing (open elsewhere?)");
    if (H5Lexists(file_.id, "/analysis", H5P_DEFAULT) > 0 &&
        H5Ldelete(file_.id, "/analysis", H5P_DEFAULT) < 0)
      fail(path, "cannot remove the old /analysis");
    group_.id = H5Gcreate2(file_.id, "/analysis", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (group_.id < 0) fail(path, "cannot create /analysis");
  }

  hid_t subgroup(const std::string& name) {
    const hid_t g = H5Gcreate2(group_.id, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) fail(path_, "cannot create /analysis/" + name);
    subgroups_.push_back(std::make_unique<Handle>(g, H5Gclose));
    return g;
  }

  void scalar(const std::string& name, double value, hid_t where = -1) {
    Handle space{H5Screate(H5S_SCALAR), H5Sclose};
    write(where, name, H5T_NATIVE_DOUBLE, space.id, &value);
  }
  void integer(const std::string& name, long long value, hid_t where = -1) {
    Handle space{H5Screate(H5S_SCALAR), H5Sclose};
    write(where, name, H5T_NATIVE_LLONG, space.id, &value, H5T_STD_I64LE);
  }
  void vector(const std::string& name, const std::vector<double>& v, hid_t where = -1) {
    const hsize_t n = v.size();
    Handle space{H5Screate_simple(1, &n, nullptr), H5Sclose};
    write(where, name, H5T_NATIVE_DOUBLE, space.id, v.data());
  }
  // Variable-length UTF-8, as the io layer stores strings: h5py returns bytes for a scalar
  // dataset, which .asstr() or .decode() turns into str.
  void string(const std::string& name, const std::string& value, hid_t where = -1) {
    Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(type.id, H5T_VARIABLE);
    H5Tset_cset(type.id, H5T_CSET_UTF8);
    Handle space{H5Screate(H5S_SCALAR), H5Sclose};
    const char* text = value.c_str();
    write(where, name, type.id, space.id, &text, type.id);
  }
  void attribute(const std::string& name, const std::string& value) {
    Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(type.id, H5T_VARIABLE);
    H5Tset_cset(type.id, H5T_CSET_UTF8);
    Handle space{H5Screate(H5S_SCALAR), H5Sclose};
    Handle attr{H5Acreate2(group_.id, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose};
    const char* text = value.c_str();
    if (attr.id < 0 || H5Awrite(attr.id, type.id, &text) < 0)
      fail(path_, "cannot write attribute /analysis " + name);
  }

  void close() {
    subgroups_.clear();
    H5Gclose(group_.id);
    group_.id = -1;
    if (H5Fflush(file_.id, H5F_SCOPE_GLOBAL) < 0) fail(path_, "flush failed");
    const hid_t f = file_.id;
    file_.id = -1;
    if (H5Fclose(f) < 0) fail(path_, "close failed");
  }

 private:
  void write(hid_t where, const std::string& name, hid_t mem_type, hid_t space, const void* data,
             hid_t file_type = H5T_IEEE_F64LE) {
    const hid_t parent = where >= 0 ? where : group_.id;
    Handle set{
        H5Dcreate2(parent, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
        H5Dclose};
    if (set.id < 0 || H5Dwrite(set.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      fail(path_, "cannot write /analysis/.../" + name);
  }

  std::string path_;
  Handle file_{-1, H5Fclose};
  Handle group_{-1, H5Gclose};
  std::vector<std::unique_ptr<Handle>> subgroups_;
};

void write_histogram(AnalysisGroup& g, const std::string& name, const analysis::Histogram& h,
                     double strain) {
  const hid_t sub = g.subgroup(name);
  g.vector("bins", h.edges, sub);
  g.vector("density", h.density, sub);
  g.vector("counts", h.counts, sub);
  g.scalar("strain", strain, sub);
  g.integer("samples", static_cast<long long>(h.samples), sub);
  g.integer("outside", static_cast<long long>(h.outside), sub);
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
  AnalysisGroup g(path);
  g.attribute("fiberdem_version", FIBERDEM_VERSION);
  g.attribute("written", utc_timestamp());
  // The contract's four.
  g.scalar("power_law_c", r.fit.c);
  g.string("regime", analysis::regime_name(r.regime));
  g.scalar("beta_b", r.beta_b.beta);
  g.vector("fit_strain_range", {r.fit.strain_first, r.fit.strain_last});
  // The fit.
  g.scalar("c_stderr", r.fit.c_stderr);
  g.scalar("fit_r2", r.fit.r2);
  g.scalar("fit_prefactor", r.fit.prefactor);
  g.integer("fit_points", static_cast<long long>(r.fit.points));
  g.integer("fit_excluded", static_cast<long long>(r.fit.excluded));
  g.string("fit_status", r.fit.valid ? "ok" : r.fit.reason);
  g.vector("fit_window", {o.window.strain_min, o.window.strain_max});
  g.vector("regime_thresholds", {o.thresholds.yield_max_c, o.thresholds.hardening_min_c});
  g.scalar("regime_margin", r.regime_margin);
  // The curve.
  g.scalar("confining_pressure", a.confining_pressure);
  g.scalar("peak_normalized_stress", r.curve.peak_normalized_stress);
  g.scalar("peak_strain", r.curve.peak_strain);
  g.scalar("final_normalized_stress", r.curve.final_normalized_stress);
  g.scalar("final_strain", r.curve.final_strain);
  g.scalar("initial_solid_fraction", r.curve.initial_solid_fraction);
  g.scalar("final_solid_fraction", r.curve.final_solid_fraction);
  g.scalar("solid_fraction_change", r.curve.solid_fraction_change);
  // Bond forces.
  if (r.has_bond_forces) {
    g.scalar("beta_b_stderr", r.beta_b.beta_stderr);
    g.scalar("beta_b_threshold", r.beta_b.threshold);
    g.integer("beta_b_tail_samples", static_cast<long long>(r.beta_b.tail));
    g.scalar("beta_b_strain", r.bond_force_strain);
    g.vector("beta_b_by_sample", r.beta_b_by_sample);
    g.vector("bond_force_sample_strains", r.bond_force_sample_strains);
    write_histogram(g, "bond_force_pdf", r.bond_force_pdf, r.bond_force_strain);
  }
  if (r.has_contact_forces) {
    g.scalar("contact_force_mean", r.contact_force_mean);
    g.scalar("contact_force_beta", r.contact_beta.beta);
    g.scalar("contact_force_beta_stderr", r.contact_beta.beta_stderr);
    write_histogram(g, "contact_force_pdf", r.contact_force_pdf, r.contact_force_strain);
  }
  g.close();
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
