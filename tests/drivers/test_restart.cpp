// Checkpoints and exact restart through the real binary: a triaxial run interrupted once
// in preparation and once in compression, each time continued on the other thread count,
// ends with a result file bit-identical to the run without interruption; so do runs stopped
// by SIGTERM (checkpoint, exit status 3) and by SIGKILL (the last periodic checkpoint);
// checkpoints that do not fit are refused with exit status 2.
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "io/checkpoint.h"
#include "io/h5_file.h"
#include "tests/result_comparison.h"
#include "tests/test_support.h"

using fiberdem::test::run_fiberdem;
using fiberdem::test::spawn_fiberdem;
using fiberdem::test::TempDir;
using fiberdem::test::text_of;
namespace fs = std::filesystem;
namespace h5 = fiberdem::h5;

namespace {

// 30 fibers of 4 elements (bonds, joints, their contact terms) with a small skin, so the
// list rebuilds often and the run drivers' reorderings happen; snapshots and bond-force
// samples are written in compression, and the energy ledger is kept. A few seconds on one
// thread.
const char* kRestartTriaxial = R"(name: restart
experiment: triaxial
seed: 5
contact: {friction: 0.4}
fibers: {diameter: 2.4e-3, aspect_ratio: 8, elements_per_fiber: 4, count: 75}
triaxial:
  confining_pressure: 1.0e4
  initial_solid_fraction: 0.1
  compression_strain_rate: 4.0
  final_strain: 0.1
  preparation_damping: 20.0
numerics: {neighbor_skin: 2.0e-5}
output:
  sample_strain: 0.01
  snapshot_strain: 0.05
  bond_force_strains: [0.05, 0.1]
  thermo_interval: 100000
  energy_balance: true
)";

std::string arg(const fs::path& p) {
  return fmt::format("'{}'", p.string());
}

// The pieces of a command line, joined (std::string's operator+ chains trip GCC 12's
// -Wrestrict false positive).
template <class... Pieces>
std::string cmd(const Pieces&... pieces) {
  std::string out;
  ((out += pieces), ...);
  return out;
}

// Steps of the preparation and of the whole run, from a finished result file.
std::pair<std::uint64_t, std::uint64_t> step_counts(const fs::path& result) {
  const h5::File f = h5::File::open_read(result.string());
  const double dt = f.read_double_attribute("/provenance", "time_step");
  const double prep = f.read_double_attribute("/provenance", "preparation_time");
  return {static_cast<std::uint64_t>(std::llround(prep / dt)),
          static_cast<std::uint64_t>(f.read_int_attribute("/provenance", "steps"))};
}

// The run without interruption, on 1 thread, into DIR/ref/restart.h5.
fs::path reference_run(const TempDir& tmp, const std::string& config) {
  const auto ref = run_fiberdem(
      cmd("run ", arg(config), " --quiet --threads 1 --out ", arg(tmp.path() / "ref")));
  INFO(ref.output);
  REQUIRE(ref.exit_code == 0);
  return tmp.path() / "ref/restart.h5";
}

}  // namespace

TEST_CASE(
    "a triaxial run interrupted in preparation and in compression, restarted on "
    "another thread count, is bit-identical to the run without interruption",
    "[drivers][restart]") {
  TempDir tmp;
  const std::string config = tmp.write("restart.yaml", kRestartTriaxial);
  const fs::path reference = reference_run(tmp, config);
  CHECK_FALSE(fs::exists(tmp.path() / "ref/restart.checkpoint.h5"));  // removed when complete
  const auto [prep_steps, total_steps] = step_counts(reference);
  INFO("preparation " << prep_steps << " steps of " << total_steps);
  REQUIRE(prep_steps > 10);
  REQUIRE(total_steps > prep_steps + 10);

  const fs::path dir = tmp.path() / "cut";
  const fs::path checkpoint = dir / "restart.checkpoint.h5";
  // In preparation, on 1 thread.
  const auto a = run_fiberdem(cmd("run ", arg(config), " --quiet --threads 1 --out ", arg(dir),
                                  " --stop-at-step ", std::to_string(prep_steps / 2)));
  INFO(a.output);
  REQUIRE(a.exit_code == 3);
  REQUIRE(fs::exists(checkpoint));
  CHECK_FALSE(fs::exists(dir / "restart.checkpoint.h5.tmp"));
  {
    const h5::File c = h5::File::open_read(checkpoint.string());
    CHECK(c.read_int_attribute("/simulation", "steps") ==
          static_cast<std::int64_t>(prep_steps / 2));
    CHECK(c.read_int_attribute("/triaxial", "compressing") == 0);
    const h5::File r = h5::File::open_read((dir / "restart.h5").string());
    CHECK(r.read_string_attribute("/provenance", "status") == "interrupted");
  }
  // Continued on 2 threads, interrupted again in compression.
  double cpu_at_checkpoint = 0.0;
  const std::uint64_t cut = prep_steps + (total_steps - prep_steps) / 2;
  const auto b = run_fiberdem(cmd("run --restart ", arg(checkpoint),
                                  " --quiet --threads 2 --stop-at-step ", std::to_string(cut)));
  INFO(b.output);
  REQUIRE(b.exit_code == 3);
  {
    const h5::File c = h5::File::open_read(checkpoint.string());
    CHECK(c.read_int_attribute("/simulation", "steps") == static_cast<std::int64_t>(cut));
    CHECK(c.read_int_attribute("/triaxial", "compressing") == 1);
    CHECK(c.read_int_attribute("/", "restarts") == 1);
    cpu_at_checkpoint = c.read_double_attribute("/", "cpu_seconds");
    CHECK(cpu_at_checkpoint > 0);
  }
  // Finished on 1 thread.
  const auto c = run_fiberdem(cmd("run --restart ", arg(checkpoint), " --quiet --threads 1"));
  INFO(c.output);
  REQUIRE(c.exit_code == 0);
  CHECK_FALSE(fs::exists(checkpoint));

  const h5::File one = h5::File::open_read(reference.string());
  const h5::File two = h5::File::open_read((dir / "restart.h5").string());
  CHECK(two.read_string_attribute("/provenance", "status") == "completed");
  CHECK(two.read_int_attribute("/provenance", "restarts") == 2);
  // The CPU time counts every attempt: at least what the last checkpoint carried.
  CHECK(two.read_double_attribute("/provenance", "cpu_seconds") > cpu_at_checkpoint);
  CHECK(two.read_int_attribute("/provenance", "steps") == static_cast<std::int64_t>(total_steps));
  const int compared = fiberdem::test::compare_results(one, two);
  CHECK(compared >= 40);
  for (const char* path : {"/timeseries/stress_axial", "/preparation/time", "/snapshots/1",
                           "/bond_forces/1", "/final/positions", "/analysis",
                           "/timeseries/energy/boundary_work", "/timeseries/crossing_flips"})
    CHECK(two.exists(path));
}

TEST_CASE("a checkpoint that does not fit is refused with exit status 2, naming what differs",
          "[drivers][restart][cli]") {
  TempDir tmp;
  const std::string config = tmp.write("restart.yaml", kRestartTriaxial);
  const fs::path dir = tmp.path() / "out";
  const fs::path checkpoint = dir / "restart.checkpoint.h5";
  const auto a = run_fiberdem(
      cmd("run ", arg(config), " --quiet --threads 1 --out ", arg(dir), " --stop-at-step 20"));
  INFO(a.output);
  REQUIRE(a.exit_code == 3);
  REQUIRE(fs::exists(checkpoint));

  SECTION("another config given with it") {
    const auto r = run_fiberdem(cmd("run ", arg(config), " --set triaxial.final_strain=0.03",
                                    " --restart ", arg(checkpoint), " --quiet"));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("triaxial.final_strain") != std::string::npos);
    CHECK(r.output.find("0.03") != std::string::npos);
  }
  SECTION("the same config given with it is accepted") {
    const auto r =
        run_fiberdem(cmd("run ", arg(config), " --restart ", arg(checkpoint), " --quiet"));
    INFO(r.output);
    CHECK(r.exit_code == 0);
  }
  SECTION("another version") {
    h5::File::open_write(checkpoint.string()).write_attribute("/", "version", std::string("0.0.1"));
    const auto r = run_fiberdem(cmd("run --restart ", arg(checkpoint), " --quiet"));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("version") != std::string::npos);
    CHECK(r.output.find("0.0.1") != std::string::npos);
  }
  SECTION("another format") {
    h5::File::open_write(checkpoint.string())
        .write_attribute("/", "format", std::string("fiberdem-checkpoint-0"));
    const auto r = run_fiberdem(cmd("run --restart ", arg(checkpoint), " --quiet"));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("fiberdem-checkpoint-0") != std::string::npos);
  }
  SECTION("a result file of another run") {
    const std::string other =
        tmp.write("other.yaml", std::string(kRestartTriaxial) + "gravity: [0, 0, -9.81]\n");
    REQUIRE(run_fiberdem(cmd("run ", arg(other), " --quiet --out ", arg(tmp.path() / "o"),
                             " --stop-at-step 5"))
                .exit_code == 3);
    fs::copy_file(tmp.path() / "o/restart.h5", dir / "restart.h5",
                  fs::copy_options::overwrite_existing);
    const auto r = run_fiberdem(cmd("run --restart ", arg(checkpoint), " --quiet"));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("gravity") != std::string::npos);
  }
  SECTION("a missing checkpoint") {
    const auto r = run_fiberdem(cmd("run --restart ", arg(dir / "nope.checkpoint.h5")));
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("nope.checkpoint.h5") != std::string::npos);
  }
}

namespace {

// Waits (up to 300 s, for a loaded machine) until done() holds.
template <class Done>
bool wait_for(Done done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

int exit_status(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST_CASE(
    "SIGTERM checkpoints and exits 3, a SIGKILL leaves the last checkpoint, and both runs "
    "continue bit-identically",
    "[drivers][restart][signals]") {
  TempDir tmp;
  const std::string config = tmp.write("restart.yaml", kRestartTriaxial);
  const h5::File one = h5::File::open_read(reference_run(tmp, config).string());

  SECTION("SIGTERM") {
    const fs::path dir = tmp.path() / "term", log = tmp.path() / "term.log";
    const pid_t pid =
        spawn_fiberdem({"run", config, "--quiet", "--threads", "2", "--out", dir.string()}, log);
    // Stepping has begun once the time step is logged (the handler is in place before).
    REQUIRE(wait_for([&] { return text_of(log).find("time step") != std::string::npos; }));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ::kill(pid, SIGTERM);
    const int code = exit_status(pid);
    INFO(text_of(log));
    REQUIRE(code == 3);
    CHECK(text_of(log).find("interrupted at step") != std::string::npos);
    const fs::path checkpoint = dir / "restart.checkpoint.h5";
    REQUIRE(fs::exists(checkpoint));
    {
      const h5::File r = h5::File::open_read((dir / "restart.h5").string());
      CHECK(r.read_string_attribute("/provenance", "status") == "interrupted");
    }
    const auto c = run_fiberdem(cmd("run --restart ", arg(checkpoint), " --quiet --threads 1"));
    INFO(c.output);
    REQUIRE(c.exit_code == 0);
    const h5::File two = h5::File::open_read((dir / "restart.h5").string());
    CHECK(fiberdem::test::compare_results(one, two) >= 40);
  }
  SECTION("SIGKILL") {
    const fs::path dir = tmp.path() / "kill", log = tmp.path() / "kill.log";
    const fs::path checkpoint = dir / "restart.checkpoint.h5";
    const pid_t pid = spawn_fiberdem({"run", config, "--quiet", "--threads", "1", "--out",
                                      dir.string(), "--set", "output.checkpoint_interval=0.02"},
                                     log);
    REQUIRE(wait_for([&] { return fs::exists(checkpoint); }));
    ::kill(pid, SIGKILL);
    INFO(text_of(log));
    REQUIRE(exit_status(pid) == 128 + SIGKILL);
    const auto c = run_fiberdem(cmd("run --restart ", arg(checkpoint), " --quiet --threads 2"));
    INFO(c.output);
    REQUIRE(c.exit_code == 0);
    const h5::File two = h5::File::open_read((dir / "restart.h5").string());
    CHECK(two.read_int_attribute("/provenance", "restarts") == 1);
    CHECK(fiberdem::test::compare_results(one, two) >= 40);
  }
}
