// `fiberdem analyze`: reads result files, analyses the triaxial ones (power-law exponent c
// and regime, peak/final stress, solid-fraction change, bond- and contact-force PDFs,
// beta_b; docs/analysis.md), writes the result into each file's /analysis group and prints
// one CSV row per file. The row starts with the run's summary (experiment, elements,
// steps, simulated time, wall time, status, final kinetic energy), so scene results are
// listed too, with the triaxial columns empty (nan).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "analysis/triaxial_analysis.h"

namespace fiberdem {

struct ResultSummary {
  std::string file;
  std::string status;      ///< provenance status: completed | running | failed: ...
  std::string experiment;  ///< from the stored config
  long long elements = 0, steps = 0;
  double simulated_time = 0.0;  ///< last /timeseries/time, s
  double wall_seconds = 0.0;
  double cpu_seconds = NAN;           ///< NaN in files written before CPU time was recorded
  double final_kinetic_energy = 0.0;  ///< J
  long long restarts = 0;             ///< times continued from a checkpoint
};

/// Summary of one result file; throws h5::H5Error when it cannot be read.
ResultSummary summarize_result(const std::string& path);

/// The result files to analyse: the file itself, or every *.h5 in a folder (sorted).
std::vector<std::string> result_files(const std::string& file_or_folder);

/// One file's summary and, for a triaxial result, its analysis.
struct FileAnalysis {
  ResultSummary run;
  bool triaxial = false;  ///< the file has /timeseries/stress_axial
  bool analyzed = false;  ///< triaxial and the analysis ran (the fit itself may be invalid)
  std::string error;      ///< why the file could not be read or analysed; "" otherwise
  double confining_pressure = 0.0, aspect_ratio = 0.0, friction = 0.0;  ///< from /config
  analysis::TriaxialAnalysis result;
};

/// Reads and analyses a result file without changing it. Never throws for a bad file: the
/// reason goes to `error` (run.file is always set).
FileAnalysis analyze_file(const std::string& path, const analysis::AnalysisOptions& options = {});

/// Writes /analysis/* (docs/analysis.md) of an analysed triaxial file, replacing any
/// existing /analysis group; does nothing when `a.analyzed` is false. Throws h5::H5Error.
void write_analysis(const std::string& path, const FileAnalysis& a,
                    const analysis::AnalysisOptions& options = {});

/// analyze_file + write_analysis (what `analyze` does to each file; `run` may call it on its
/// result at the end). Writes in place: use it on files no other process has open. Throws
/// h5::H5Error when the analysis cannot be written; read errors are in `error`.
FileAnalysis analyze_result_file(const std::string& path,
                                 const analysis::AnalysisOptions& options = {});

/// The analysis columns shared by `analyze --csv` and the sweep's summary.csv.
std::vector<std::string> analysis_csv_columns();
std::vector<std::string> analysis_csv_fields(const FileAnalysis& a);

/// One CSV line (RFC 4180 quoting where a field needs it), without the newline.
std::string csv_line(const std::vector<std::string>& fields);

/// A number for CSV files: %.6g, "nan" when not finite.
std::string csv_number(double x);

int analyze_command(const std::string& file_or_folder, const std::string& csv_path,
                    const analysis::AnalysisOptions& options = {});

}  // namespace fiberdem
