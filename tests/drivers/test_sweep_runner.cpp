// `fiberdem sweep` through the real binary on tiny triaxial cases (20 short fibers, about a
// second each on one thread): the case count, summary.csv and phase_diagram.csv columns, a
// deliberately impossible case reported while the others finish, --resume after SIGKILL of
// the sweep process, and --shard partitions covering every case exactly once.
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <chrono>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "drivers/sweep_command.h"
#include "io/config_parser.h"
#include "io/h5_file.h"
#include "tests/result_comparison.h"
#include "tests/test_support.h"
#include "tests/tiny_triaxial.h"

using namespace fiberdem;
using fiberdem::test::kTinyTriaxial;
using fiberdem::test::read_csv;
using fiberdem::test::row_map;
using fiberdem::test::run_fiberdem;
using fiberdem::test::TempDir;
namespace fs = std::filesystem;

namespace {

// 2 aspect ratios x 2 initial fractions x 2 replicas = 8 cases; a fraction of 0.7 is valid
// input (below 0.74) but random placement cannot reach it, so those 4 cases fail at once.
const char* kSweep = R"(base: tiny.yaml
name: tinysweep
replicas: 2
vary:
  fibers.aspect_ratio: [2, 3]
  triaxial.initial_solid_fraction: [0.1, 0.7]
)";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> result_files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".h5") out.push_back(e.path());
  return out;
}

// Identity of a finished file: inode, modification time (ns) and its bytes.
struct FileId {
  ino_t inode;
  long long mtime_ns;
  std::string bytes;
  bool operator==(const FileId&) const = default;
};
FileId file_id(const fs::path& p) {
  struct stat st {};
  ::stat(p.c_str(), &st);
  return {st.st_ino, st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec, slurp(p)};
}

std::size_t count_lines_with(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.find(what) != std::string::npos) ++n;
  return n;
}

}  // namespace

TEST_CASE("sweep cases: Cartesian product, names, shards cover every case once", "[sweep]") {
  SweepConfig s;
  s.name = "p";
  s.replicas = 3;
  s.vary = {{"fibers.aspect_ratio", {"2", "4", "7", "10"}}, {"contact.friction", {"0.05", "1.4"}}};
  const auto cases = expand_sweep(s, 5);
  REQUIRE(cases.size() == 24);
  CHECK(cases[0].name == "p_aspect_ratio-2_friction-0.05_seed-5");
  CHECK(cases[2].seed == 7);
  CHECK(cases[2].replica == 2);
  CHECK(cases[3].values[1].second == "1.4");  // replicas fastest, last key next
  CHECK(cases[23].point == 7);
  std::set<std::string> names;
  for (const auto& c : cases)
    names.insert(c.name);
  CHECK(names.size() == 24);  // names are unique
  for (std::size_t n = 1; n <= 7; ++n) {
    std::map<std::size_t, int> seen;
    for (std::size_t i = 1; i <= n; ++i)
      for (const auto& c : select_shard(cases, i, n))
        ++seen[c.index];
    CHECK(seen.size() == 24);
    for (const auto& [index, times] : seen)
      CHECK(times == 1);
  }
  CHECK(parse_shard("2/8") == std::pair<std::size_t, std::size_t>{2, 8});
  for (const char* bad : {"0/2", "3/2", "1/0", "a/b", "1", "1/2x"})
    CHECK_THROWS_AS(parse_shard(bad), ConfigError);
  CHECK(case_error_from_log("[00:00] info x\nfiberdem: error: bad key\n\n") ==
        "fiberdem: error: bad key");
  CHECK(case_error_from_log("Segmentation fault\n") == "Segmentation fault");
  CHECK(case_error_from_log("") == "");
}

TEST_CASE("sweep through the binary: bad case reported, SIGKILL then --resume, tables",
          "[sweep][slow]") {
  TempDir tmp;
  tmp.write("tiny.yaml", kTinyTriaxial);
  const std::string sweep_file = tmp.write("sweep.yaml", kSweep);
  const fs::path out = tmp.path() / "out";

  // 1. Start the sweep one case at a time and kill it with SIGKILL once the first case is
  //    complete (the second is then running).
  const pid_t pid = fiberdem::test::spawn_fiberdem(
      {"sweep", sweep_file, "--out", out.string(), "--jobs", "1", "--threads", "1"},
      tmp.path() / "first.log");
  REQUIRE(pid >= 0);
  // The wait ends as soon as the first result file exists (a second or two); the deadline
  // only bounds a hang. 60 s was once too short on a machine loaded 3x over its cores.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (std::chrono::steady_clock::now() < deadline &&
         (!fs::exists(out) || result_files_in(out).empty()))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  const auto finished = result_files_in(out);
  INFO(slurp(tmp.path() / "first.log") << slurp(out / "sweep.log"));
  REQUIRE(finished.size() >= 1);
  REQUIRE(finished.size() < 4);  // killed mid-way: good cases remain
  std::map<fs::path, FileId> before;
  for (const auto& f : finished)
    before[f] = file_id(f);

  // The case in flight died with the sweep (no orphan left writing into .partial).
  const std::string first_log = slurp(out / "sweep.log");
  const auto started = first_log.rfind("(pid ");
  REQUIRE(started != std::string::npos);
  const pid_t child = std::stoi(first_log.substr(started + 5));
  bool child_gone = false;
  for (int i = 0; i < 100 && !child_gone; ++i) {
    child_gone = ::kill(child, 0) != 0;
    if (!child_gone) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  CHECK(child_gone);

  // 2. Resume on two jobs: the rest runs, the impossible cases fail, the finished files are
  //    neither rerun nor touched.
  const auto r = run_fiberdem("sweep '" + sweep_file + "' --out '" + out.string() +
                              "' --jobs 2 --threads 1 --resume --quiet");
  INFO(r.output);
  CHECK(r.exit_code == 1);  // failed cases make the sweep's exit status 1
  CHECK(r.output.find("already complete") != std::string::npos);
  for (const auto& [path, id] : before) {
    INFO(path);
    CHECK(file_id(path) == id);
  }
  const std::string log = slurp(out / "sweep.log");
  for (const auto& [path, id] : before)
    CHECK(count_lines_with(log, "started " + path.stem().string() + " ") == 1);

  const auto results = result_files_in(out);
  CHECK(results.size() == 4);  // every good case, once
  for (const auto& f : results) {
    const h5::File h = h5::File::open_read(f.string());
    CHECK(h.read_string_attribute("/provenance", "status") == "completed");
    CHECK(h.exists("/analysis/power_law_c"));
    CHECK(h.exists("/analysis/regime"));
  }
  CHECK(fs::is_empty(out / ".partial"));

  // 3. summary.csv: one row per case with the documented columns.
  const auto summary = read_csv(out / "summary.csv");
  REQUIRE(summary.size() == 9);
  const auto& h = summary[0];
  for (const char* col : {"case",
                          "fibers.aspect_ratio",
                          "triaxial.initial_solid_fraction",
                          "replica",
                          "seed",
                          "status",
                          "power_law_c",
                          "c_stderr",
                          "fit_r2",
                          "regime",
                          "beta_b",
                          "peak_normalized_stress",
                          "final_normalized_stress",
                          "initial_solid_fraction",
                          "final_solid_fraction",
                          "solid_fraction_change",
                          "wall_seconds",
                          "error",
                          "log",
                          "cpu_seconds"})
    CHECK(std::find(h.begin(), h.end(), col) != h.end());
  int completed = 0, failed = 0;
  for (std::size_t i = 1; i < summary.size(); ++i) {
    auto row = row_map(h, summary[i]);
    INFO(row["case"]);
    if (row["triaxial.initial_solid_fraction"] == "0.7") {
      ++failed;
      CHECK(row["status"] == "failed");
      CHECK(row["error"].find("initial_solid_fraction") != std::string::npos);
      CHECK(fs::exists(out / (row["case"] + ".log")));
    } else {
      ++completed;
      CHECK(row["status"] == "completed");
      CHECK(row["regime"] != "");
      CHECK(std::stod(row["wall_seconds"]) > 0);
      CHECK(std::stod(row["cpu_seconds"]) > 0);
      CHECK(std::stod(row["peak_normalized_stress"]) > 0);
    }
    CHECK((row["seed"] == "7" || row["seed"] == "8"));
  }
  CHECK(completed == 4);
  CHECK(failed == 4);

  // 4. phase_diagram.csv: one row per parameter point, replicas counted.
  const auto phase = read_csv(out / "phase_diagram.csv");
  REQUIRE(phase.size() == 5);
  for (std::size_t i = 1; i < phase.size(); ++i) {
    auto row = row_map(phase[0], phase[i]);
    CHECK(row["replicas"] == "2");
    if (row["triaxial.initial_solid_fraction"] == "0.7") {
      CHECK(row["completed"] == "0");
      CHECK(row["regime"] == "undetermined");
    } else {
      CHECK(row["completed"] == "2");
      CHECK(row["analyzed"] == "2");
      CHECK(row["power_law_c_mean"] != "nan");
    }
  }

  // 5. A second --resume has nothing left but the failed cases, which it retries.
  const auto again = run_fiberdem("sweep '" + sweep_file + "' --out '" + out.string() +
                                  "' --jobs 2 --threads 1 --resume --quiet");
  CHECK(again.output.find("4 to run, 4 already complete") != std::string::npos);
}

TEST_CASE("sweep --shard I/N through the binary: shards run every case exactly once", "[sweep]") {
  // Scene cases (a 4-element fiber for 1 ms) take milliseconds: the partition is under test.
  TempDir tmp;
  tmp.write("scene.yaml", R"(experiment: scene
name: s
duration: 0.001
scene:
  fibers:
    - {start: [0, 0, 0], end: [0.024, 0, 0], diameter: 2.4e-3, elements: 4}
)");
  const std::string sweep_file = tmp.write("sweep.yaml", R"(base: scene.yaml
name: shards
replicas: 2
vary:
  duration: [0.001, 0.002, 0.003, 0.004]
)");
  const fs::path out = tmp.path() / "out";
  const auto collect = [&] {
    const auto r = run_fiberdem(
        fmt::format("sweep '{}' --out '{}' --collect --quiet", sweep_file, out.string()));
    INFO(r.output);
    CHECK(r.exit_code == 0);
    return read_csv(out / "summary.csv");
  };
  for (int i = 1; i <= 3; ++i) {
    const auto r = run_fiberdem(fmt::format(
        "sweep '{}' --out '{}' --shard {}/3 --threads 1 --quiet", sweep_file, out.string(), i));
    INFO(r.output);
    CHECK(r.exit_code == 0);
    if (i == 1) {
      // --collect after the first shard: its cases completed, the others pending.
      fs::remove(out / "summary.csv");
      const auto table = collect();
      REQUIRE(table.size() == 9);
      const auto row_of = [&](std::size_t k) { return row_map(table[0], table[k]); };
      for (std::size_t k = 1; k < table.size(); ++k)
        CHECK(row_of(k)["status"] ==
              (std::stoi(row_of(k)["index"]) % 3 == 0 ? "completed" : "pending"));
    }
  }
  CHECK(collect().size() == 9);
  const std::string log = slurp(out / "sweep.log");
  const auto cases = expand_sweep(load_sweep(sweep_file), 1);
  REQUIRE(cases.size() == 8);
  for (const auto& c : cases) {
    INFO(c.name);
    CHECK(count_lines_with(log, "started " + c.name + " ") == 1);
    CHECK(count_lines_with(log, "completed " + c.name + " ") == 1);
    CHECK(fs::exists(out / (c.name + ".h5")));
  }
  // Each shard writes the tables of the whole sweep; after the last all are completed.
  const auto summary = read_csv(out / "summary.csv");
  REQUIRE(summary.size() == 9);
  const auto status =
      std::find(summary[0].begin(), summary[0].end(), "status") - summary[0].begin();
  for (std::size_t i = 1; i < summary.size(); ++i)
    CHECK(summary[i][status] == "completed");
}

TEST_CASE(
    "sweep: SIGTERM checkpoints the case in flight and exits 3, and --resume continues it "
    "from its checkpoint, bit-identically, and counts the restart",
    "[sweep][restart][signals]") {
  TempDir tmp;
  // The tiny case compressed 8 times slower: a few seconds, so the signal lands in it.
  std::string base = kTinyTriaxial;
  base.replace(base.find("compression_strain_rate: 4.0"), 28, "compression_strain_rate: 0.5");
  tmp.write("tiny.yaml", base);
  const std::string sweep_file =
      tmp.write("sweep.yaml", "base: tiny.yaml\nname: held\nreplicas: 2\n");
  const fs::path out = tmp.path() / "out";
  const pid_t pid = fiberdem::test::spawn_fiberdem(
      {"sweep", sweep_file, "--out", out.string(), "--jobs", "1", "--threads", "1", "--quiet"},
      tmp.path() / "first.log");
  REQUIRE(pid >= 0);
  const auto cases = expand_sweep(load_sweep(sweep_file), 7);
  REQUIRE(cases.size() == 2);
  const fs::path first_log = out / (cases[0].name + ".log");
  // The first case is stepping once its time step is logged (its handlers are in place).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (std::chrono::steady_clock::now() < deadline &&
         slurp(first_log).find("time step") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  INFO(slurp(tmp.path() / "first.log") << slurp(out / "sweep.log") << slurp(first_log));
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 3);
  CHECK(fs::exists(out / ".partial" / (cases[0].name + ".checkpoint.h5")));
  CHECK_FALSE(fs::exists(out / (cases[1].name + ".log")));  // never started
  CHECK(count_lines_with(slurp(out / "sweep.log"), "interrupted " + cases[0].name) == 1);

  const auto r = run_fiberdem("sweep '" + sweep_file + "' --out '" + out.string() +
                              "' --jobs 1 --threads 2 --resume --quiet");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::string log = slurp(out / "sweep.log");
  CHECK(count_lines_with(log, "continued " + cases[0].name + " ") == 1);
  CHECK(count_lines_with(log, "started " + cases[1].name + " ") == 1);
  CHECK(fs::is_empty(out / ".partial"));

  const auto summary = read_csv(out / "summary.csv");
  REQUIRE(summary.size() == 3);
  for (std::size_t i = 1; i < summary.size(); ++i) {
    auto row = row_map(summary[0], summary[i]);
    CHECK(row["status"] == "completed");
    CHECK(row["restarts"] == (row["case"] == cases[0].name ? "1" : "0"));
  }
  // The continued case equals the same case run in one go.
  const auto ref = run_fiberdem(fmt::format(
      "run '{}' --set seed=7 --set name={} --out '{}' --threads 1 --quiet",
      (tmp.path() / "tiny.yaml").string(), cases[0].name, (tmp.path() / "ref").string()));
  REQUIRE(ref.exit_code == 0);
  const h5::File one = h5::File::open_read((tmp.path() / "ref" / (cases[0].name + ".h5")).string());
  const h5::File two = h5::File::open_read((out / (cases[0].name + ".h5")).string());
  CHECK(fiberdem::test::compare_results(one, two) >= 30);
}
