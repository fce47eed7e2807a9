// `sweep --slurm` end to end against a real SLURM (Debian's slurm-wlm and munge, installed by
// scripts/install-deps): the fixture starts munged, slurmctld and slurmd for one node in a
// temporary folder (as root, proctrack/linuxproc, task/none; no systemd), the generated
// scripts are submitted, one array task gets `scancel --signal=TERM`, is requeued and
// finishes its case from the checkpoint, and the collect job's summary has every case
// exactly once. Needs root; without root it is reported and skipped.
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "drivers/sweep_command.h"
#include "io/config_parser.h"
#include "tests/test_support.h"
#include "tests/tiny_triaxial.h"

using fiberdem::test::read_csv;
using fiberdem::test::row_map;
using fiberdem::test::TempDir;
using fiberdem::test::text_of;
namespace fs = std::filesystem;

namespace {

// Runs a shell command; returns its exit status and its output (stdout and stderr).
std::pair<int, std::string> sh(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, ""};
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe))
    out += buf;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

template <class Done>
bool wait_for(Done done, int seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return true;
}

// One node of SLURM with its own munged, all under `dir`, stopped (by their pid files)
// when the fixture dies. SLURM_CONF points the client commands at it.
class SlurmCluster {
 public:
  explicit SlurmCluster(const fs::path& dir) : dir_(dir) {
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    const int port = 20000 + 2 * (static_cast<int>(getpid()) % 10000);
    for (const char* sub : {"state", "spool", "munge"})
      fs::create_directories(dir_ / sub);
    fs::permissions(dir_ / "munge", fs::perms::owner_all, fs::perm_options::replace);
    const fs::path m = dir_ / "munge";
    run(fmt::format("mungekey --create --keyfile='{}/munge.key'", m.string()));
    fs::permissions(m / "munge.key", fs::perms::owner_read, fs::perm_options::replace);
    run(
        fmt::format("munged --socket='{0}/munge.socket' --key-file='{0}/munge.key' "
                    "--pid-file='{0}/munged.pid' --log-file='{0}/munged.log' "
                    "--seed-file='{0}/munged.seed' --force",
                    m.string()));
    const std::string d = dir_.string();
    std::ofstream(dir_ / "slurm.conf") << fmt::format(
        "ClusterName=fiberdemtest\nSlurmctldHost={0}\nSlurmUser=root\nSlurmdUser=root\n"
        "SlurmctldPort={1}\nSlurmdPort={2}\nAuthType=auth/munge\n"
        "AuthInfo=socket={3}/munge/munge.socket\nStateSaveLocation={3}/state\n"
        "SlurmdSpoolDir={3}/spool\nSlurmctldPidFile={3}/slurmctld.pid\n"
        "SlurmdPidFile={3}/slurmd.pid\nProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
        "SchedulerType=sched/builtin\nSelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
        "ReturnToService=2\nMpiDefault=none\nJobCompType=jobcomp/none\n"
        "AccountingStorageType=accounting_storage/none\nJobAcctGatherType=jobacct_gather/none\n"
        "SlurmctldLogFile={3}/slurmctld.log\nSlurmdLogFile={3}/slurmd.log\n"
        "NodeName={0} CPUs={4} State=UNKNOWN\n"
        "PartitionName=debug Nodes={0} Default=YES MaxTime=INFINITE State=UP\n",
        host, port, port + 1, d, std::max(2u, std::thread::hardware_concurrency()));
    setenv("SLURM_CONF", (dir_ / "slurm.conf").c_str(), 1);
    run(fmt::format("slurmctld -f '{}/slurm.conf' -i", d));
    run(fmt::format("slurmd -f '{}/slurm.conf'", d));
    up_ =
        wait_for([] { return sh("sinfo -h -o %t").second.find("idle") != std::string::npos; }, 60);
  }
  ~SlurmCluster() {
    sh("scancel --user=root");
    for (const char* pid_file : {"slurmd.pid", "slurmctld.pid", "munge/munged.pid"}) {
      std::ifstream in(dir_ / pid_file);
      pid_t pid = 0;
      if (!(in >> pid) || pid <= 0) continue;
      ::kill(pid, SIGTERM);
      for (int i = 0; i < 50 && ::kill(pid, 0) == 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (::kill(pid, 0) == 0) ::kill(pid, SIGKILL);
    }
    unsetenv("SLURM_CONF");
  }
  bool up() const { return up_; }
  std::string logs() const {
    return started_ + text_of(dir_ / "slurmctld.log") + text_of(dir_ / "slurmd.log") +
           text_of(dir_ / "munge/munged.log");
  }

 private:
  void run(const std::string& command) {
    const auto [status, out] = sh(command);
    if (status != 0) started_ += command + ": " + out;
  }
  fs::path dir_;
  bool up_ = false;
  std::string started_;
};

}  // namespace

TEST_CASE(
    "sweep --slurm on a real SLURM: a task sent SIGTERM is requeued and finishes from "
    "its checkpoint, and the collected summary has every case once",
    "[sweep][slurm][cluster]") {
  if (geteuid() != 0) {
    WARN("not root: the SLURM fixture cannot start its daemons; test skipped");
    return;
  }
  for (const char* tool : {"slurmctld", "slurmd", "munged", "mungekey", "sbatch", "scancel"})
    REQUIRE(sh(fmt::format("command -v {}", tool)).first == 0);  // scripts/install-deps
  TempDir tmp;
  SlurmCluster cluster(tmp.path() / "slurm");
  INFO(cluster.logs());
  REQUIRE(cluster.up());

  // Three tiny cases compressed slowly and far (several seconds each), two array tasks.
  std::string base = fiberdem::test::kTinyTriaxial;
  base.replace(base.find("compression_strain_rate: 4.0"), 28, "compression_strain_rate: 0.5");
  base.replace(base.find("final_strain: 0.2"), 17, "final_strain: 0.4");
  tmp.write("tiny.yaml", base);
  const std::string sweep_file =
      tmp.write("sweep.yaml", "base: tiny.yaml\nname: cl\nreplicas: 3\n");
  const fs::path out = tmp.path() / "out";
  const auto cases = fiberdem::expand_sweep(fiberdem::load_sweep(sweep_file), 7);
  REQUIRE(cases.size() == 3);
  REQUIRE(fiberdem::test::run_fiberdem(fmt::format("sweep '{}' --out '{}' --slurm --tasks 2 "
                                                   "--time 00:10:00",
                                                   sweep_file, out.string()))
              .exit_code == 0);
  const auto [submitted, said] = sh(fmt::format("sh '{}'", (out / "slurm/submit.sh").string()));
  INFO(said);
  REQUIRE(submitted == 0);
  std::istringstream words(said.substr(said.find("job array ") + 10));
  std::string array;
  words >> array;
  const std::string task = array + "_1";  // shard 1/2: cases 0 and 2

  // SIGTERM to task 1 while its first case steps: the case checkpoints, the task requeues.
  const fs::path first_log = out / (cases[0].name + ".log");
  REQUIRE(wait_for([&] { return text_of(first_log).find("time step") != std::string::npos; }, 120));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  REQUIRE(sh("scancel --signal=TERM --full " + task).first == 0);
  const std::string interrupted = "interrupted " + cases[0].name;
  REQUIRE(wait_for(
      [&] { return text_of(out / "sweep.log").find(interrupted) != std::string::npos; }, 60));
  // A requeued job waits out a begin time before it runs again; the test does not.
  const std::string continued = "continued " + cases[0].name;
  REQUIRE(wait_for(
      [&] {
        sh(fmt::format("scontrol update JobId={} StartTime=now", task));
        return text_of(out / "sweep.log").find(continued) != std::string::npos;
      },
      120));
  // Everything, the collect job included, ends.
  REQUIRE(wait_for([] { return sh("squeue -h").second.empty(); }, 300));

  const std::string log = text_of(out / "sweep.log");
  INFO(log << text_of(out / "slurm/task-1.out") << text_of(out / "slurm/collect.out"));
  const auto summary = read_csv(out / "summary.csv");
  REQUIRE_FALSE(summary.empty());
  std::map<std::string, std::string> restarts;
  for (std::size_t i = 1; i < summary.size(); ++i) {
    auto row = row_map(summary[0], summary[i]);
    CHECK(restarts.count(row["case"]) == 0);  // every case exactly once
    CHECK(row["status"] == "completed");
    restarts[row["case"]] = row["restarts"];
  }
  REQUIRE(restarts.size() == 3);
  CHECK(restarts[cases[0].name] == "1");
  CHECK(restarts[cases[1].name] == "0");
  CHECK(restarts[cases[2].name] == "0");
  CHECK(fs::exists(out / "phase_diagram.csv"));
  CHECK(text_of(out / "slurm/collect.out").find("summary.csv") != std::string::npos);
}
