#include "drivers/sweep_command.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>

#include "io/config_error.h"
#include "io/config_parser.h"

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
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "x" : out;
}

std::string last_key_component(const std::string& dotted) {
  const auto dot = dotted.rfind('.');
  return dot == std::string::npos ? dotted : dotted.substr(dot + 1);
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
  for (const auto& [key, values] : sweep.vary) points *= values.size();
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

std::string format_sweep_plan(const SweepConfig& sweep) {
  const ExperimentConfig base = load_experiment(sweep.base);
  const auto cases = expand_sweep(sweep, base.seed);
  std::string out = fmt::format("sweep '{}' over {}: {} cases ({} replicas)\n", sweep.name,
                                sweep.base, cases.size(), sweep.replicas);
  for (const SweepCase& c : cases) out += "  " + c.name + "\n";
  return out;
}

int sweep_command(const SweepOptions& o) {
  const SweepConfig sweep = load_sweep(o.sweep_path);
  const ExperimentConfig base = load_experiment(sweep.base);
  std::vector<SweepCase> cases = expand_sweep(sweep, base.seed);
  if (!o.shard.empty()) {
    const auto [i, n] = parse_shard(o.shard);
    cases = select_shard(cases, i, n);
  }
  const fs::path dir = o.output_directory.empty() ? fs::path(base.output.directory) / sweep.name
                                                  : fs::path(o.output_directory);
  const fs::path partial = dir / ".partial";
  fs::create_directories(partial);
  const int jobs = std::max(1, o.jobs);
  // Threads per case so that jobs x threads fits the machine.
  const int threads = std::max(1, omp_get_num_procs() / jobs);
  const std::string self = fs::read_symlink("/proc/self/exe").string();

  std::vector<SweepCase> todo;
  std::size_t skipped = 0;
  for (const SweepCase& c : cases) {
    if (o.resume && fs::exists(dir / (c.name + ".h5")))
      ++skipped;
    else
      todo.push_back(c);
  }
  spdlog::info("sweep '{}': {} cases, {} to run, {} already complete, {} jobs x {} threads",
               sweep.name, cases.size(), todo.size(), skipped, jobs, threads);

  std::map<pid_t, RunningCase> running;
  std::size_t next = 0, done = 0, failed = 0;
  std::ofstream status_log(dir / "sweep.log", std::ios::app);
  const auto t0 = std::chrono::steady_clock::now();
  auto launch = [&](const SweepCase& c) {
    std::vector<std::string> args = {self, "run", sweep.base, "--quiet", "--out", partial.string(),
                                     "--threads", std::to_string(threads)};
    for (const auto& [key, value] : c.values) args.insert(args.end(), {"--set", key + "=" + value});
    args.insert(args.end(), {"--set", "seed=" + std::to_string(c.seed), "--set", "name=" + c.name});
    const std::string log_path = (dir / (c.name + ".log")).string();
    const pid_t pid = fork();
    if (pid == 0) {
      const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        close(fd);
      }
      std::vector<char*> cargv;
      for (auto& a : args) cargv.push_back(a.data());
      cargv.push_back(nullptr);
      execv(self.c_str(), cargv.data());
      _exit(127);
    }
    running[pid] = {c, pid, std::chrono::steady_clock::now()};
  };

  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && running.size() < static_cast<std::size_t>(jobs)) launch(todo[next++]);
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const SweepCase c = it->second.c;
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.started).count();
    running.erase(it);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    const fs::path tmp = partial / (c.name + ".h5");
    if (ok && fs::exists(tmp)) {
      fs::rename(tmp, dir / (c.name + ".h5"));  // atomic on one file system
      ++done;
      status_log << fmt::format("completed {} in {:.1f} s\n", c.name, secs);
    } else {
      ++failed;
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      status_log << fmt::format("failed {} (exit {}), see {}.log\n", c.name, code, c.name);
      spdlog::error("case {} failed (exit {}); its log: {}", c.name, code,
                    (dir / (c.name + ".log")).string());
    }
    status_log.flush();
    if (!o.quiet) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::size_t finished = done + failed;
      const double eta = finished ? elapsed / finished * (todo.size() - finished) : 0.0;
      std::fprintf(stderr, "sweep: %zu done, %zu running, %zu failed, %zu left, ETA %.0f s\n", done,
                   running.size(), failed, todo.size() - finished - running.size(), eta);
    }
  }
  spdlog::info("sweep '{}' finished: {} completed, {} failed, {} skipped; results in {}",
               sweep.name, done, failed, skipped, dir.string());
  return failed == 0 ? 0 : 1;
}

}  // namespace fiberdem
