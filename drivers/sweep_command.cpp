#include "drivers/sweep_command.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "analysis/replica_aggregate.h"
#include "drivers/analyze_command.h"
#include "drivers/check_experiment.h"
#include "drivers/interrupt.h"
#include "drivers/progress.h"
#include "io/config_error.h"
#include "io/config_parser.h"
#include "io/h5_file.h"
#include "io/result_writer.h"

namespace fs = std::filesystem;

namespace fiberdem {

namespace {

// File-name-safe rendering of a YAML value: "1.4" stays, "[0, 0, -9.81]" becomes "0_0_-9.81".
std::string safe_token(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '+')
      out += ch;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_')
    out.pop_back();
  return out.empty() ? "x" : out;
}

std::string last_key_component(const std::string& dotted) {
  const auto dot = dotted.rfind('.');
  return dot == std::string::npos ? dotted : dotted.substr(dot + 1);
}

// The --set arguments that make the base experiment into case c.
std::vector<std::string> case_overrides(const SweepCase& c) {
  std::vector<std::string> out;
  for (const auto& [key, value] : c.values)
    out.push_back(key + "=" + value);
  out.push_back("seed=" + std::to_string(c.seed));
  out.push_back("name=" + c.name);
  return out;
}

// Threads per case so that jobs x threads fits the machine, unless given.
int case_threads(int jobs, int threads) {
  return threads > 0 ? threads : std::max(1, omp_get_num_procs() / jobs);
}

struct RunningCase {
  SweepCase c;
  pid_t pid;
  std::chrono::steady_clock::time_point started;
};

}  // namespace

std::vector<SweepCase> expand_sweep(const SweepConfig& sweep, std::uint64_t base_seed) {
  std::vector<SweepCase> cases;
  std::size_t points = 1;
  for (const auto& [key, values] : sweep.vary)
    points *= values.size();
  for (std::size_t p = 0; p < points; ++p) {
    std::vector<std::pair<std::string, std::string>> values;
    std::size_t rest = p;
    // Mixed-radix digits, last key fastest.
    std::vector<std::size_t> digit(sweep.vary.size());
    for (std::size_t k = sweep.vary.size(); k-- > 0;) {
      digit[k] = rest % sweep.vary[k].second.size();
      rest /= sweep.vary[k].second.size();
    }
    std::string stem = sweep.name;
    for (std::size_t k = 0; k < sweep.vary.size(); ++k) {
      const auto& [key, vals] = sweep.vary[k];
      values.emplace_back(key, vals[digit[k]]);
      stem += fmt::format("_{}-{}", last_key_component(key), safe_token(vals[digit[k]]));
    }
    for (int r = 0; r < sweep.replicas; ++r) {
      SweepCase c;
      c.index = cases.size();
      c.replica = r;
      c.point = p;
      c.values = values;
      c.seed = base_seed + static_cast<std::uint64_t>(r);
      c.name = fmt::format("{}_seed-{}", stem, c.seed);
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t used_i = 0, used_n = 0;
      const long i = std::stol(text.substr(0, slash), &used_i);
      const long n = std::stol(text.substr(slash + 1), &used_n);
      if (used_i == slash && used_n == text.size() - slash - 1 && n >= 1 && i >= 1 && i <= n)
        return {static_cast<std::size_t>(i), static_cast<std::size_t>(n)};
    }
  } catch (const std::exception&) {
  }
  throw ConfigError("--shard", "--shard", text, "must be I/N with 1 <= I <= N, e.g. 2/8");
}

std::vector<SweepCase> select_shard(const std::vector<SweepCase>& cases, std::size_t i,
                                    std::size_t n) {
  std::vector<SweepCase> out;
  for (const SweepCase& c : cases)
    if (c.index % n == i - 1) out.push_back(c);
  return out;
}

double sweep_wall_seconds(const std::vector<double>& case_seconds, int jobs) {
  // Each case goes to the slot that frees first.
  std::vector<double> slot(static_cast<std::size_t>(std::max(1, jobs)), 0.0);
  for (double t : case_seconds)
    *std::min_element(slot.begin(), slot.end()) += t;
  return *std::max_element(slot.begin(), slot.end());
}

std::string format_sweep_plan(const SweepConfig& sweep, int jobs_in, int threads_in,
                              bool calibrate) {
  const ExperimentConfig base = load_experiment(sweep.base);
  const auto cases = expand_sweep(sweep, base.seed);
  const int jobs = std::max(1, jobs_in);
  const int threads = case_threads(jobs, threads_in);
  std::string out = fmt::format("sweep '{}' over {}: {} cases ({} replicas)\n", sweep.name,
                                sweep.base, cases.size(), sweep.replicas);
  TrialCache cache;
  std::vector<double> seconds;
  std::vector<std::string> warnings;
  for (const SweepCase& c : cases) {
    const ExperimentConfig config = load_experiment(sweep.base, case_overrides(c));
    const CheckReport r = check_experiment(config, {calibrate, threads, &cache});
    seconds.push_back(r.estimated_wall_seconds);
    out += fmt::format("  {:<48} {:>9}", c.name, format_duration(r.estimated_wall_seconds));
    if (r.estimated_preparation_seconds > 0)
      out += fmt::format("  (preparation {}, compression {})",
                         format_duration(r.estimated_preparation_seconds),
                         format_duration(r.estimated_compression_seconds));
    out += "\n";
    for (const std::string& w : r.warnings)
      warnings.push_back(c.name + ": " + w);
  }
  if (calibrate) {
    double total = 0;
    for (double t : seconds)
      total += t;
    out += fmt::format("total CPU time         {} ({} cases x {} thread{}, on free cores)\n",
                       format_duration(total * threads), cases.size(), threads,
                       threads == 1 ? "" : "s");
    out += fmt::format("wall time              {} at --jobs {} --threads {}\n",
                       format_duration(sweep_wall_seconds(seconds, jobs)), jobs, threads);
    if (jobs * threads > omp_get_num_procs())
      warnings.push_back(fmt::format(
          "--jobs {} x --threads {} is more than the {} cores: the wall time will be longer", jobs,
          threads, omp_get_num_procs()));
  }
  for (const std::string& w : warnings)
    out += "warning: " + w + "\n";
  return out;
}

std::string case_error_from_log(const std::string& log_text) {
  std::istringstream in(log_text);
  std::string line, last, last_fiberdem;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
      line.pop_back();
    if (line.empty()) continue;
    last = line;
    if (line.rfind("fiberdem: ", 0) == 0) last_fiberdem = line;
  }
  return last_fiberdem.empty() ? last : last_fiberdem;
}

std::string case_status(const std::string& directory, const SweepCase& c) {
  const fs::path dir(directory);
  if (fs::exists(dir / (c.name + ".failed"))) return "failed";
  if (fs::exists(dir / (c.name + ".h5"))) return "completed";
  return "pending";
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes the file under a temporary name and renames it, so a reader (or a concurrent
// shard writing the same table) never sees half a table.
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

// "key: value" lines of a <case>.failed file.
std::map<std::string, std::string> read_failure(const fs::path& p) {
  std::map<std::string, std::string> out;
  std::istringstream in(read_text(p));
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(": ");
    if (colon != std::string::npos) out[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return out;
}

// True when a result file left in .partial by a killed sweep is complete: the run closed
// it as completed and it reads and analyses without error.
bool is_complete_result(const fs::path& p, const analysis::AnalysisOptions& options) {
  try {
    const FileAnalysis a = analyze_file(p.string(), options);
    return a.error.empty() && a.run.status == "completed";
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

void write_sweep_tables(const SweepConfig& sweep, const std::vector<SweepCase>& cases,
                        const std::string& directory, const analysis::AnalysisOptions& options) {
  const fs::path dir(directory);
  std::vector<std::string> header = {"case", "index"};
  for (const auto& [key, values] : sweep.vary)
    header.push_back(key);
  for (const char* c : {"replica", "seed", "status"})
    header.push_back(c);
  for (const std::string& c : analysis_csv_columns())
    header.push_back(c);
  for (const char* c : {"wall_seconds", "error", "file", "log", "restarts", "cpu_seconds"})
    header.push_back(c);
  std::string summary = csv_line(header) + "\n";

  std::vector<std::vector<analysis::ReplicaOutcome>> points;
  std::vector<const SweepCase*> point_case;  // the first case of each point (its values)
  std::vector<std::size_t> point_completed;
  for (const SweepCase& c : cases) {
    if (c.point >= points.size()) {
      points.resize(c.point + 1);
      point_case.resize(c.point + 1, nullptr);
      point_completed.resize(c.point + 1, 0);
    }
    if (!point_case[c.point]) point_case[c.point] = &c;
    const std::string status = case_status(directory, c);
    std::vector<std::string> row = {c.name, std::to_string(c.index)};
    for (const auto& [key, value] : c.values)
      row.push_back(value);
    row.insert(row.end(), {std::to_string(c.replica), std::to_string(c.seed), status});
    analysis::ReplicaOutcome outcome;
    std::string wall = "nan", error, file, restarts, cpu = "nan";
    if (status == "completed") {
      ++point_completed[c.point];
      file = c.name + ".h5";
      const FileAnalysis a = analyze_file((dir / file).string(), options);
      for (std::string& f : analysis_csv_fields(a))
        row.push_back(std::move(f));
      wall = csv_number(a.run.wall_seconds);
      restarts = std::to_string(a.run.restarts);
      cpu = csv_number(a.run.cpu_seconds);
      error = a.error;
      if (a.analyzed) {
        outcome.analyzed = true;
        outcome.c = a.result.fit.c;
        outcome.regime = a.result.regime;
        outcome.beta_b = a.result.beta_b.beta;
      }
    } else {
      for (std::size_t k = 0; k < analysis_csv_columns().size(); ++k)
        row.push_back("");
      if (status == "failed") {
        const auto f = read_failure(dir / (c.name + ".failed"));
        error = f.count("error") ? f.at("error") : "";
        if (f.count("wall_seconds")) wall = f.at("wall_seconds");
      }
    }
    points[c.point].push_back(outcome);
    const std::string log = fs::exists(dir / (c.name + ".log")) ? c.name + ".log" : "";
    row.insert(row.end(), {wall, error, file, log, restarts, cpu});
    summary += csv_line(row) + "\n";
  }
  write_atomically(dir / "summary.csv", summary);

  std::vector<std::string> pheader;
  for (const auto& [key, values] : sweep.vary)
    pheader.push_back(key);
  for (const char* c :
       {"replicas", "completed", "analyzed", "regime", "votes_yielding", "votes_transitional",
        "votes_hardening", "power_law_c_mean", "power_law_c_std", "power_law_c_min",
        "power_law_c_max", "beta_b_mean", "beta_b_std"})
    pheader.push_back(c);
  std::string phase = csv_line(pheader) + "\n";
  for (std::size_t p = 0; p < points.size(); ++p) {
    if (!point_case[p]) continue;
    const analysis::PhasePoint pt = analysis::aggregate_replicas(points[p], options.thresholds);
    std::vector<std::string> row;
    for (const auto& [key, value] : point_case[p]->values)
      row.push_back(value);
    row.insert(row.end(), {std::to_string(pt.replicas), std::to_string(point_completed[p]),
                           std::to_string(pt.analyzed), analysis::regime_name(pt.regime),
                           std::to_string(pt.votes[0]), std::to_string(pt.votes[1]),
                           std::to_string(pt.votes[2]), csv_number(pt.c_mean), csv_number(pt.c_std),
                           csv_number(pt.c_min), csv_number(pt.c_max), csv_number(pt.beta_b_mean),
                           csv_number(pt.beta_b_std)});
    phase += csv_line(row) + "\n";
  }
  write_atomically(dir / "phase_diagram.csv", phase);
}

int sweep_command(const SweepOptions& o) {
  const SweepConfig sweep = load_sweep(o.sweep_path);
  const ExperimentConfig base = load_experiment(sweep.base);
  const std::vector<SweepCase> all_cases = expand_sweep(sweep, base.seed);
  std::vector<SweepCase> cases = all_cases;
  if (!o.shard.empty()) {
    const auto [i, n] = parse_shard(o.shard);
    cases = select_shard(all_cases, i, n);
  }
  const fs::path dir = o.output_directory.empty() ? fs::path(base.output.directory) / sweep.name
                                                  : fs::path(o.output_directory);
  if (o.slurm) {
    check_slurm_options(o.slurm_options, all_cases.size());
    fs::create_directories(dir);
    const SlurmJob job{fs::read_symlink("/proc/self/exe").string(),
                       fs::absolute(o.sweep_path).string(), fs::absolute(dir).string(), sweep.name,
                       all_cases.size()};
    const std::string submit = write_slurm_scripts(job, o.slurm_options);
    std::printf("wrote %s/{array.sbatch,collect.sbatch,submit.sh}; submit with:\n  sh %s\n",
                fs::path(submit).parent_path().c_str(), submit.c_str());
    return 0;
  }
  if (o.collect) {
    // The tables of the whole sweep from the finished cases; nothing runs (e.g. a cluster
    // job after the shards' jobs).
    if (!fs::is_directory(dir))
      throw ConfigError(o.sweep_path, "--out", dir.string(),
                        "is not a folder: no case of this sweep has run there");
    write_sweep_tables(sweep, all_cases, dir.string(), o.analysis);
    spdlog::info("sweep '{}': summary.csv and phase_diagram.csv of {} cases written in {}",
                 sweep.name, all_cases.size(), dir.string());
    return 0;
  }
  const fs::path partial = dir / ".partial";
  fs::create_directories(partial);
  const int jobs = std::max(1, o.jobs);
  const int threads = case_threads(jobs, o.threads);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::ofstream status_log(dir / "sweep.log", std::ios::app);
  auto log_line = [&](const std::string& text) {
    status_log << "[" << utc_timestamp() << "] " << text << "\n";
    status_log.flush();
  };

  // A finished case: analyse its file while it is still in .partial, then rename it into
  // place, so the file under its final name is complete and never written again.
  auto finish_case = [&](const SweepCase& c) {
    const fs::path tmp = partial / (c.name + ".h5");
    try {
      analyze_result_file(tmp.string(), o.analysis);
    } catch (const std::exception& e) {
      spdlog::warn("case {}: analysis not written: {}", c.name, e.what());
    }
    fs::rename(tmp, dir / (c.name + ".h5"));  // atomic on one file system
    fs::remove(dir / (c.name + ".failed"));
  };

  auto checkpoint_of = [&](const SweepCase& c) { return partial / (c.name + ".checkpoint.h5"); };
  std::vector<SweepCase> todo;
  std::size_t skipped = 0, adopted = 0, continued = 0;
  for (const SweepCase& c : cases) {
    if (o.resume && fs::exists(dir / (c.name + ".h5")) && !fs::exists(dir / (c.name + ".failed"))) {
      ++skipped;
    } else if (o.resume && fs::exists(partial / (c.name + ".h5")) &&
               is_complete_result(partial / (c.name + ".h5"), o.analysis)) {
      // Completed, but the sweep died before renaming it.
      finish_case(c);
      log_line(fmt::format("completed {} (found complete in .partial)", c.name));
      ++adopted;
    } else {
      continued += o.resume && fs::exists(checkpoint_of(c));
      todo.push_back(c);
    }
  }
  // Replica after replica: an interrupted sweep has whole replicas of every parameter point
  // rather than every replica of some points.
  std::stable_sort(todo.begin(), todo.end(),
                   [](const SweepCase& a, const SweepCase& b) { return a.replica < b.replica; });
  spdlog::info(
      "sweep '{}': {} cases{}, {} to run, {} already complete, {} from checkpoints, {} jobs x "
      "{} threads",
      sweep.name, cases.size(),
      o.shard.empty() ? "" : fmt::format(" in shard {} (of {})", o.shard, all_cases.size()),
      todo.size(), skipped + adopted, continued, jobs, threads);
  log_line(fmt::format(
      "sweep {} started: {} cases{}, {} to run, {} already complete, {} from checkpoints, {} "
      "jobs x {} threads",
      sweep.name, cases.size(), o.shard.empty() ? "" : " in shard " + o.shard, todo.size(),
      skipped + adopted, continued, jobs, threads));

  std::map<pid_t, RunningCase> running;
  std::size_t next = 0, done = 0, failed = 0;
  const pid_t sweep_pid = ::getpid();
  const auto t0 = std::chrono::steady_clock::now();
  auto launch = [&](const SweepCase& c) {
    std::vector<std::string> args = {self,      "run",       sweep.base,
                                     "--quiet", "--threads", std::to_string(threads)};
    for (const std::string& set : case_overrides(c))
      args.insert(args.end(), {"--set", set});
    // A case in flight when the sweep stopped continues from its checkpoint (the run checks
    // that the checkpoint is of this case's config); otherwise it starts into .partial.
    const fs::path checkpoint = checkpoint_of(c);
    const bool restart = o.resume && fs::exists(checkpoint);
    if (restart)
      args.insert(args.end(), {"--restart", checkpoint.string()});
    else
      args.insert(args.end(), {"--out", partial.string()});
    const std::string log_path = (dir / (c.name + ".log")).string();
    const pid_t pid = fork();
    if (pid == 0) {
      // Die with the sweep: an orphan would go on writing .partial/<case>.h5 while a
      // resumed sweep starts the same case there.
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != sweep_pid) _exit(127);  // the sweep died before prctl
      const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        close(fd);
      }
      std::vector<char*> cargv;
      for (auto& a : args)
        cargv.push_back(a.data());
      cargv.push_back(nullptr);
      execv(self.c_str(), cargv.data());
      _exit(127);
    }
    if (pid < 0) throw std::runtime_error("sweep: fork failed");
    running[pid] = {c, pid, std::chrono::steady_clock::now()};
    log_line(fmt::format("{} {} (pid {})", restart ? "continued" : "started", c.name, pid));
  };

  // SIGTERM/SIGINT (a batch system's notice): no case is started any more, the running
  // ones get SIGTERM, write their checkpoints and exit 3, and the sweep exits 3 after them
  // (`sweep --resume` continues them). The sweep must outlive its cases for that: they die
  // with it (PR_SET_PDEATHSIG).
  install_interrupt_handlers();
  bool forwarded = false;
  std::size_t interrupted = 0;
  while ((next < todo.size() && !interrupt_requested()) || !running.empty()) {
    while (next < todo.size() && running.size() < static_cast<std::size_t>(jobs) &&
           !interrupt_requested())
      launch(todo[next++]);
    if (interrupt_requested() && !forwarded) {
      for (const auto& [child, rc] : running)
        ::kill(child, SIGTERM);
      forwarded = true;
      log_line("interrupted: the running cases write their checkpoints");
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const SweepCase c = it->second.c;
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.started)
            .count();
    running.erase(it);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    const fs::path tmp = partial / (c.name + ".h5");
    if (ok && fs::exists(tmp)) {
      finish_case(c);
      ++done;
      log_line(fmt::format("completed {} in {:.1f} s", c.name, secs));
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == kExitInterrupted) {
      ++interrupted;
      log_line(fmt::format("interrupted {} after {:.1f} s: its checkpoint is in .partial", c.name,
                           secs));
    } else {
      ++failed;
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      std::string error = case_error_from_log(read_text(dir / (c.name + ".log")));
      if (error.empty()) error = fmt::format("exit status {} and an empty log", code);
      std::ofstream(dir / (c.name + ".failed")) << fmt::format(
          "exit: {}\nerror: {}\nwall_seconds: {:.3f}\nlog: {}.log\n", code, error, secs, c.name);
      log_line(fmt::format("failed {} (exit {}): {}; see {}.log", c.name, code, error, c.name));
      spdlog::error("case {} failed (exit {}): {}; its log: {}", c.name, code, error,
                    (dir / (c.name + ".log")).string());
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::size_t finished = done + failed + interrupted;
    const double eta = finished ? elapsed / finished * (todo.size() - finished) : 0.0;
    const std::string progress = fmt::format(
        "sweep: {}/{} done, {} running, {} failed, {} left, elapsed {:.0f} s, ETA {:.0f} s",
        done + skipped + adopted, cases.size(), running.size(), failed,
        todo.size() - finished - running.size(), elapsed, eta);
    log_line(progress);
    if (!o.quiet) std::fprintf(stderr, "%s\n", progress.c_str());
    // The tables are kept current, so a long sweep's results can be used as they land.
    if (next < todo.size() || !running.empty())
      write_sweep_tables(sweep, all_cases, dir.string(), o.analysis);
  }
  write_sweep_tables(sweep, all_cases, dir.string(), o.analysis);
  log_line(
      fmt::format("sweep {} finished: {} completed, {} failed, {} interrupted, {} already complete",
                  sweep.name, done, failed, interrupted, skipped + adopted));
  spdlog::info(
      "sweep '{}' finished: {} completed, {} failed, {} interrupted, {} already complete; "
      "results, summary.csv and phase_diagram.csv in {}",
      sweep.name, done, failed, interrupted, skipped + adopted, dir.string());
  if (failed > 0) return 1;
  // Interrupted (restartable) when a case stopped at a checkpoint or cases were left.
  return interrupted > 0 || next < todo.size() ? kExitInterrupted : 0;
}

}  // namespace fiberdem
