// `fiberdem analyze`: reads result files and prints one row per file. For every result
// it reports the run (experiment, elements, steps, simulated time, wall time, status)
// and the energy at the end; the triaxial quantities (c, regime, beta_b) join when the
// triaxial experiment writes /timeseries/stress_axial.
#pragma once

#include <string>
#include <vector>

namespace fiberdem {

struct ResultSummary {
  std::string file;
  std::string status;           ///< provenance status: completed | running | failed: ...
  std::string experiment;       ///< from the stored config
  long long elements = 0, steps = 0;
  double simulated_time = 0.0;  ///< last /timeseries/time, s
  double wall_seconds = 0.0;
  double final_kinetic_energy = 0.0;  ///< J
};

/// Summary of one result file; throws h5::H5Error when it cannot be read.
ResultSummary summarize_result(const std::string& path);

/// The result files to analyse: the file itself, or every *.h5 in a folder (sorted).
std::vector<std::string> result_files(const std::string& file_or_folder);

int analyze_command(const std::string& file_or_folder, const std::string& csv_path);

}  // namespace fiberdem
