// Helpers shared by tests: temporary folders and running the real fiberdem binary.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fiberdem::test {

/// A fresh folder under the system temp directory, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("fiberdem-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// Writes text to a file in the folder and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code;
  std::string output;  ///< stdout and stderr together
};

/// Runs `fiberdem ARGS` (ARGS already shell-quoted) and captures its output.
inline CommandResult run_fiberdem(const std::string& args) {
  const std::string cmd = std::string("'") + FIBERDEM_BINARY + "' " + args + " 2>&1";
  CommandResult r{-1, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe))
    r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// The whole text of a file ("" when it cannot be read).
inline std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Starts `fiberdem ARGS...` in the background with its output into `log`; returns its pid
/// (wait for it with waitpid).
inline pid_t spawn_fiberdem(const std::vector<std::string>& args,
                            const std::filesystem::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "w", stderr)) _exit(126);
    std::vector<std::string> all = {FIBERDEM_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(FIBERDEM_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

/// The rows of a CSV file as fields; a quoted field may hold commas (the sweep tables quote
/// error messages).
inline std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string f;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"')
        quoted = !quoted;  // "" inside quotes toggles twice: fine for reading
      else if (ch == ',' && !quoted) {
        fields.push_back(f);
        f.clear();
      } else
        f += ch;
    }
    fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

/// One CSV row by column name.
inline std::map<std::string, std::string> row_map(const std::vector<std::string>& header,
                                                  const std::vector<std::string>& row) {
  std::map<std::string, std::string> m;
  for (std::size_t i = 0; i < header.size() && i < row.size(); ++i)
    m[header[i]] = row[i];
  return m;
}

}  // namespace fiberdem::test
