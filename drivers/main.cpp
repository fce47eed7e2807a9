// The fiberdem command line (docs/file-format.md, "Command line").
// Exit status: 0 success, 2 bad input (the message names file, key, value and rule),
// 1 a run that failed after it started (its partial result file stays readable),
// 3 a run stopped by SIGTERM/SIGINT after writing its checkpoint (restartable).
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

#include "drivers/analyze_command.h"
#include "drivers/check_experiment.h"
#include "drivers/interrupt.h"
#include "drivers/run_error.h"
#include "drivers/scene_experiment.h"
#include "drivers/sweep_command.h"
#include "drivers/triaxial_experiment.h"
#include "fiberdem_version.h"
#include "io/config_error.h"
#include "io/config_parser.h"
#include "io/h5_file.h"

using namespace fiberdem;

namespace {

constexpr int kExitRunFailed = 1;
constexpr int kExitBadInput = 2;

int run_command(const std::string& config_path, const std::vector<std::string>& overrides,
                bool force, const std::string& restart, const RunOptions& options) {
  std::vector<std::string> all = overrides;
  if (force) all.push_back("numerics.force_time_step=true");
  RunSummary s;
  if (!restart.empty()) {
    if (!options.output_directory.empty())
      throw ConfigError("--out", "--out", options.output_directory,
                        "does not go with --restart: the run continues into the checkpoint's "
                        "folder");
    if (config_path.empty() && !all.empty())
      throw ConfigError("--set", "--set", all.front(),
                        "does not go with --restart: the checkpoint's config is the one that ran");
    // The checkpoint holds the config; a config file given too must be the same one.
    const std::string expected = config_path.empty() ? "" : load_experiment(config_path, all).yaml;
    install_interrupt_handlers();
    s = restart_triaxial_experiment(restart, options, expected);
  } else {
    if (config_path.empty())
      throw ConfigError("", "run", "", "needs an experiment file or --restart CHECKPOINT");
    const ExperimentConfig config = load_experiment(config_path, all);
    if (config.experiment == ExperimentKind::scene) {
      s = run_scene_experiment(config, options);
      std::printf("%s\n", s.result_path.c_str());
      return 0;
    }
    install_interrupt_handlers();  // only the triaxial test checkpoints at a signal
    s = run_triaxial_experiment(config, options);
  }
  {
    // The run's own analysis (/analysis/*, docs/analysis.md). The result is complete
    // without it, so a failure here is a warning and `fiberdem analyze` can redo it.
    try {
      const FileAnalysis a = analyze_result_file(s.result_path);
      if (!a.error.empty()) {
        spdlog::warn("analysis of {} failed: {}", s.result_path, a.error);
      } else if (a.analyzed) {
        spdlog::info("analysis: c = {:.3g} +- {:.2g}, regime {}", a.result.fit.c,
                     a.result.fit.c_stderr, analysis::regime_name(a.result.regime));
      }
    } catch (const std::exception& e) {
      spdlog::warn("analysis of {} failed: {}", s.result_path, e.what());
    }
  }
  std::printf("%s\n", s.result_path.c_str());
  return 0;
}

int check_command(const std::string& config_path, const std::vector<std::string>& overrides,
                  bool force, int jobs, int threads) {
  std::vector<std::string> all = overrides;
  if (force) all.push_back("numerics.force_time_step=true");
  if (is_sweep_file(config_path)) {
    const SweepConfig sweep = load_sweep(config_path);
    std::fputs(format_sweep_plan(sweep, jobs, threads).c_str(), stdout);
    return 0;
  }
  const ExperimentConfig config = load_experiment(config_path, all);
  std::fputs(format_check_report(config, check_experiment(config, {.threads = threads})).c_str(),
             stdout);
  std::printf("%s: OK\n", config_path.c_str());
  return 0;
}

// The analysis settings of `analyze` and `sweep` (docs/analysis.md).
void add_analysis_options(CLI::App* app, analysis::AnalysisOptions& o) {
  app->add_option("--fit-min-strain", o.window.strain_min,
                  "Power-law fit window start, strain (default 0.1)");
  app->add_option("--fit-max-strain", o.window.strain_max,
                  "Power-law fit window end, strain (default: the last sample)");
  app->add_option("--yield-max-c", o.thresholds.yield_max_c,
                  "c below this is yielding (default 0.25)");
  app->add_option("--hardening-min-c", o.thresholds.hardening_min_c,
                  "c above this is hardening (default 1)");
}

void check_analysis_options(const analysis::AnalysisOptions& o) {
  if (!(o.window.strain_min < o.window.strain_max))
    throw ConfigError("--fit-min-strain", "--fit-min-strain", std::to_string(o.window.strain_min),
                      "must be below --fit-max-strain");
  if (!(o.thresholds.yield_max_c <= o.thresholds.hardening_min_c))
    throw ConfigError("--yield-max-c", "--yield-max-c", std::to_string(o.thresholds.yield_max_c),
                      "must not exceed --hardening-min-c");
}

}  // namespace

int main(int argc, char** argv) {
  // Logs go to standard error; standard output carries results (the result path, tables).
  spdlog::set_default_logger(spdlog::stderr_color_mt("fiberdem"));
  spdlog::set_pattern("[%H:%M:%S] %^%l%$ %v");
  CLI::App app{
      "fiberdem: DEM of flexible fiber packings (sphero-cylinder chains with elastic bonds)"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "Print the version and git hash");

  std::string config_path, out_dir, sweep_path, analyze_path, csv_path, shard, restart;
  std::vector<std::string> overrides;
  int threads = 0, jobs = 0;
  bool force = false, quiet = false, resume = false;
  analysis::AnalysisOptions analysis_options;

  CLI::App* run = app.add_subcommand("run", "Run an experiment file");
  run->add_option("config", config_path, "Experiment YAML file (optional with --restart)");
  run->add_option("--restart", restart,
                  "Continue a run from its DIR/<name>.checkpoint.h5 into DIR/<name>.h5")
      ->type_name("CHECKPOINT");
  run->add_option("--out", out_dir, "Output folder (default: output.directory of the file)");
  run->add_option("--threads", threads, "OpenMP threads (default: the file's `threads`, 0 = all)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--set", overrides, "Override one key: --set fibers.aspect_ratio=13")
      ->type_name("KEY=VALUE");
  run->add_flag("--force", force, "Accept a time step above the stability limit");
  run->add_flag("--quiet", quiet, "No progress line");
  std::uint64_t stop_at_step = 0;
  run->add_option("--stop-at-step", stop_at_step,
                  "Stop after this step as at SIGTERM: checkpoint, exit 3 (to test restarts)");

  CLI::App* sweep = app.add_subcommand("sweep", "Run every case of a sweep file");
  sweep->add_option("sweep", sweep_path, "Sweep YAML file")->required();
  sweep->add_option("--out", out_dir, "Output folder (default: <output.directory>/<sweep name>)");
  sweep->add_option("--jobs", jobs, "Cases run at once (default: 1)")
      ->check(CLI::NonNegativeNumber);
  sweep->add_option("--shard", shard, "Run only shard I of N (I in 1..N), e.g. --shard 2/8")
      ->type_name("I/N");
  sweep->add_flag("--resume", resume,
                  "Skip complete cases, continue in-flight ones from their checkpoints");
  bool collect = false;
  sweep->add_flag("--collect", collect,
                  "Run nothing: write summary.csv and phase_diagram.csv of the finished cases");
  bool slurm = false;
  SlurmOptions slurm_options;
  sweep->add_flag("--slurm", slurm,
                  "Run nothing: write a SLURM job array (task i = --shard i/N) and a collect job");
  sweep->add_option("--tasks", slurm_options.tasks,
                    "With --slurm: array tasks (default: one a case)");
  sweep->add_option("--time", slurm_options.time, "With --slurm: time limit of a task")
      ->type_name("HH:MM:SS");
  sweep->add_option("--partition", slurm_options.partition, "With --slurm: the partition");
  sweep->add_option("--cpus-per-task", slurm_options.cpus_per_task,
                    "With --slurm: CPUs of a task, also the threads of its cases (default 1)");
  sweep->add_flag("--quiet", quiet, "No progress line");
  sweep
      ->add_option("--threads", threads,
                   "OpenMP threads per case (default: the machine's cores / jobs)")
      ->check(CLI::NonNegativeNumber);
  add_analysis_options(sweep, analysis_options);

  CLI::App* analyze = app.add_subcommand("analyze", "Analyse a result file or a folder of them");
  analyze->add_option("result", analyze_path, "RESULT.h5 or a folder")->required();
  analyze->add_option("--csv", csv_path, "Also write the table to this CSV file");
  add_analysis_options(analyze, analysis_options);

  CLI::App* check = app.add_subcommand("check", "Validate a file and print derived quantities");
  check->add_option("config", config_path, "Experiment or sweep YAML file")->required();
  check->add_option("--set", overrides, "Override one key")->type_name("KEY=VALUE");
  check->add_flag("--force", force, "Accept a time step above the stability limit");
  check
      ->add_option("--threads", threads,
                   "Threads of the run the estimate is for (default: the file's `threads`; for a "
                   "sweep file: the machine's cores / jobs)")
      ->check(CLI::NonNegativeNumber);
  check->add_option("--jobs", jobs, "Sweep file: cases run at once for the wall time (default: 1)")
      ->check(CLI::NonNegativeNumber);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  if (show_version) {
    std::printf("fiberdem %s (git %s)\n", FIBERDEM_VERSION, FIBERDEM_GIT_HASH);
    return 0;
  }
  try {
    if (*run)
      return run_command(config_path, overrides, force, restart,
                         {out_dir, threads, quiet, stop_at_step});
    if (*check) return check_command(config_path, overrides, force, jobs, threads);
    if (*sweep) {
      SweepOptions o;
      o.sweep_path = sweep_path;
      o.output_directory = out_dir;
      o.jobs = jobs;
      o.threads = threads;
      o.shard = shard;
      o.resume = resume;
      o.collect = collect;
      o.slurm = slurm;
      o.slurm_options = slurm_options;
      o.quiet = quiet;
      o.argv0 = argv[0];
      o.analysis = analysis_options;
      check_analysis_options(analysis_options);
      return sweep_command(o);
    }
    if (*analyze) {
      check_analysis_options(analysis_options);
      return analyze_command(analyze_path, csv_path, analysis_options);
    }
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "fiberdem: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const RunInterrupted& e) {
    std::fprintf(stderr, "fiberdem: %s\n", e.what());
    return kExitInterrupted;
  } catch (const RunError& e) {
    std::fprintf(stderr, "fiberdem: run failed: %s\n", e.what());
    return kExitRunFailed;
  } catch (const h5::H5Error& e) {
    std::fprintf(stderr, "fiberdem: HDF5 error: %s\n", e.what());
    return kExitRunFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fiberdem: error: %s\n", e.what());
    return kExitRunFailed;
  }
}
