// Throughput of the full step (bonds, contacts, walls, integration) on dense, confined
// packings, issue 4's benchmark:
//   (a) the paper's case: 550 fibers of AR 25, 10 elements, d = 2.4 mm, at 10 kPa;
//   (b) ten times that: the prepared packing (a) tiled 5 x 2 x 1 inside one box, prepared again;
//   (c) 5000 spheres (N = 1, L = d) at 10 kPa.
// A packing is prepared once with the project's own generator and servo walls (the
// triaxial preparation: five servo walls at p, bottom fixed, global damping, until the wall
// stresses are within 2 % of p and the unbalanced-force ratio is below 0.05) and cached
// in --cache (default ./bench_cache). Each timed run starts from the cache, runs warm-up
// steps (contacts re-form their history) and times --steps steps of the compression
// phase (top wall moving in at 0.5 H0/s, lateral servo walls, no global damping), so
// every run of a case does the same work on any thread count.
//
// Run (Release build): build/benchmarks/bench_step --case a,b,c --repeats 5
// Options: --case LIST  --steps N  --warmup N  --repeats R  --threads LIST  --cache DIR
//          --skin F (skin / r, default: the simulation's own)  --reorder N (steps, 0 = off)
//          --memory 1 (per-array bytes per element of each case, after the warm-up)
//          --prep-time S (at most S s simulated when preparing a case missing from the cache)
// Prints one markdown row per case and thread count: medians over the repeats, then, for
// each case, the peak RSS of a run of that case alone in a fresh process (this binary
// re-run with --rss-case), above the process's RSS once the cache is loaded.
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "boundary/triaxial_box.h"
#include "drivers/measurements.h"
#include "drivers/packing_generator.h"
#include "drivers/simulation.h"
#include "drivers/triaxial_experiment.h"

using namespace fiberdem;

namespace {

constexpr double kPressure = 1.0e4;       // Pa, confining pressure of every case
constexpr double kCompressionRate = 0.5;  // 1/s, the example config's strain rate
// The benchmark's preparation (a benchmark needs a dense, confined, frictional packing at
// p, not the quiet state a triaxial test starts from), chosen so that case (a) prepares in
// minutes on one core:
constexpr double kPrepDamping = 50.0;      // 1/s: 2.5x the paper configs' 20
constexpr double kPrepTolerance = 0.05;    // wall stresses within 5 % of p (the driver: 2 %)
constexpr double kPrepForceRatio = 0.1;    // unbalanced-force ratio (the driver: 0.05)
constexpr int kPrepHoldChecks = 3;         // consecutive checks 100 steps apart (the driver: 10)
constexpr double kPrepMaxTime = 2.0;       // s simulated (--prep-time); cached even if not at rest
constexpr double kPrepTiledMaxTime = 0.1;  // s simulated, case (b): its tiles start prepared

struct CaseSpec {
  std::string name;
  double aspect_ratio;
  int elements_per_fiber;
  int fibers;
  double initial_fraction;
};

ExperimentConfig base_config(const CaseSpec& c) {
  ExperimentConfig cfg;
  cfg.name = "bench_" + c.name;
  cfg.experiment = ExperimentKind::triaxial;
  cfg.seed = 1;
  cfg.contact.friction = 1.4;
  cfg.contact.wall_friction = 0.0;
  cfg.fibers.diameter = 2.4e-3;
  cfg.fibers.aspect_ratio = c.aspect_ratio;
  cfg.fibers.elements_per_fiber = c.elements_per_fiber;
  cfg.fibers.count = c.fibers;
  cfg.triaxial.confining_pressure = kPressure;
  cfg.triaxial.initial_solid_fraction = c.initial_fraction;
  return cfg;
}

// ---- cache: the elements (fiber structure, state) and the six walls -------------------

struct Cached {
  std::vector<int> fiber_sizes;
  std::vector<double> radius, half_length;
  std::vector<Vec3> x, v, w;
  std::vector<Quat> q;
  std::vector<Wall> walls;
  double density = 0.0;
  double impact_speed = 0.0;
};

template <class T>
void put(std::ofstream& f, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  f.write(reinterpret_cast<const char*>(&n), sizeof n);
  f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
template <class T>
void get(std::ifstream& f, std::vector<T>& v) {
  std::uint64_t n = 0;
  f.read(reinterpret_cast<char*>(&n), sizeof n);
  v.resize(n);
  f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}

Cached capture(const Simulation& sim, double impact_speed) {
  Cached c;
  const ElementStore& s = sim.elements();
  for (std::size_t f = 0; f < s.fiber_count(); ++f)
    c.fiber_sizes.push_back(static_cast<int>(s.fiber_size(f)));
  c.radius = s.radius;
  c.half_length = s.half_length;
  c.x = s.position;
  c.v = s.velocity;
  c.w = s.angular_velocity;
  c.q = s.orientation;
  c.walls = sim.walls();
  for (Wall& w : c.walls)
    w.velocity.setZero();
  c.density = sim.config().material.density;
  c.impact_speed = impact_speed;
  return c;
}

// The arrays of a cache file in their order, for save and load alike (C is Cached or const
// Cached); the walls are stored as their planes, the scalars as a pair.
template <class C, class Planes, class Extra, class Visit>
void for_each_array(C& c, Planes& planes, Extra& extra, Visit&& visit) {
  visit(c.fiber_sizes);
  visit(c.radius);
  visit(c.half_length);
  visit(c.x);
  visit(c.v);
  visit(c.w);
  visit(c.q);
  visit(planes);
  visit(extra);
}

void save(const std::string& path, const Cached& c) {
  std::ofstream f(path, std::ios::binary);
  std::vector<Plane> planes;
  for (const Wall& w : c.walls)
    planes.push_back(w.plane);
  const std::vector<double> extra{c.density, c.impact_speed};
  for_each_array(c, planes, extra, [&](const auto& v) { put(f, v); });
}

bool load(const std::string& path, Cached& c) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::vector<Plane> planes;
  std::vector<double> extra;
  for_each_array(c, planes, extra, [&](auto& v) { get(f, v); });
  if (!f || extra.size() != 2 || planes.size() != 6) return false;
  c.walls.assign(6, Wall{});
  for (int k = 0; k < 6; ++k)
    c.walls[k].plane = planes[k];
  c.density = extra[0];
  c.impact_speed = extra[1];
  return true;
}

SimulationSetup setup_from(const Cached& c) {
  SimulationSetup setup;
  ElementStore& s = setup.elements;
  s.reserve(c.x.size());
  std::size_t e = 0;
  for (int size : c.fiber_sizes) {
    for (int k = 0; k < size; ++k, ++e) {
      s.add_element(c.x[e], c.q[e], c.radius[e], c.half_length[e], c.density);
      s.velocity[e] = c.v[e];
      s.angular_velocity[e] = c.w[e];
    }
    s.end_fiber();
  }
  setup.walls = c.walls;
  return setup;
}

// Box corners from the six walls (BoxWall order).
void box_of(const std::vector<Wall>& w, Vec3& lo, Vec3& hi) {
  lo = Vec3(w[2].plane.point.x(), w[4].plane.point.y(), w[0].plane.point.z());
  hi = Vec3(w[3].plane.point.x(), w[5].plane.point.y(), w[1].plane.point.z());
}

// (b): copies of a prepared packing side by side, nx x ny x nz, inside one box.
Cached tile(const Cached& one, int nx, int ny, int nz) {
  Vec3 lo, hi;
  box_of(one.walls, lo, hi);
  const Vec3 size = hi - lo;
  Cached out = one;
  out.fiber_sizes.clear();
  out.radius.clear();
  out.half_length.clear();
  out.x.clear();
  out.v.clear();
  out.w.clear();
  out.q.clear();
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec3 shift(i * size.x(), j * size.y(), k * size.z());
        out.fiber_sizes.insert(out.fiber_sizes.end(), one.fiber_sizes.begin(),
                               one.fiber_sizes.end());
        out.radius.insert(out.radius.end(), one.radius.begin(), one.radius.end());
        out.half_length.insert(out.half_length.end(), one.half_length.begin(),
                               one.half_length.end());
        for (const Vec3& x : one.x)
          out.x.push_back(x + shift);
        out.v.insert(out.v.end(), one.v.begin(), one.v.end());
        out.w.insert(out.w.end(), one.w.begin(), one.w.end());
        out.q.insert(out.q.end(), one.q.begin(), one.q.end());
      }
  out.walls = make_box_walls(lo, lo + Vec3(nx * size.x(), ny * size.y(), nz * size.z()));
  return out;
}

// Runs the triaxial preparation (five servo walls at p, bottom fixed, global damping) on sim
// with the benchmark's criteria (kPrep*, above) and at most max_time simulated; returns the
// prepared state.
Cached settle(Simulation& sim, const std::string& name, double servo_max_speed, double max_time) {
  TriaxialBox box(sim.walls());
  const ServoParams servo =
      servo_params(sim.config(), kPressure, servo_max_speed, sim.elements().mass[0]);
  PreparationCriteria criteria = preparation_criteria(sim.config().triaxial, sim.time_step());
  criteria.damping = kPrepDamping;
  criteria.stress_tolerance = kPrepTolerance;
  criteria.force_ratio = kPrepForceRatio;
  criteria.hold_checks = kPrepHoldChecks;
  criteria.max_steps = steps_for(max_time, sim.time_step());
  const double solid = solid_volume(sim.elements());
  const auto t0 = std::chrono::steady_clock::now();
  std::fprintf(stderr, "preparing %s: %zu elements, dt %.3g s, phi %.3f\n", name.c_str(),
               sim.elements().size(), sim.time_step(), solid / box.volume());
  const PreparationCheck last =
      prepare_triaxial(sim, box, servo, criteria, [&](const PreparationCheck& k) {
        if (k.step % 2000 == 0)
          std::fprintf(
              stderr, "  step %llu  t %.4f s  phi %.3f  stress err %.3f  ufr %.3g  (%.0f s)\n",
              static_cast<unsigned long long>(k.step), sim.time(), solid / box.volume(),
              k.stress_error, k.unbalanced_force,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      });
  std::fprintf(
      stderr,
      "prepared %s (%s) in %llu steps, %.0f s: phi %.4f, Z %.3f, stress err %.4f, ufr %.3g, "
      "walls [Pa] top %.4g x %.4g %.4g y %.4g %.4g\n",
      name.c_str(), last.at_rest ? "at rest" : "NOT at rest: step budget spent",
      static_cast<unsigned long long>(sim.steps_done()),
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
      solid / box.volume(), coordination(sim), last.stress_error, last.unbalanced_force,
      box.stress(BoxWall::top), box.stress(BoxWall::x_min), box.stress(BoxWall::x_max),
      box.stress(BoxWall::y_min), box.stress(BoxWall::y_max));
  return capture(sim, servo_max_speed);
}

// Generates a packing with the triaxial driver's own functions and prepares it (settle).
Cached prepare(const CaseSpec& c, double max_time) {
  TriaxialStart start = triaxial_start(base_config(c));
  Simulation sim(start.config, std::move(start.setup));
  return settle(sim, c.name, start.servo_max_speed, max_time);
}

// (b): the tiles of (a) side by side are not at rest where they meet (elements pressed on a
// wall now press on the next tile's), so the whole box is prepared again, as (a) was; a
// shorter budget suffices since each tile starts prepared.
Cached prepare_tiled(const Cached& tiled) {
  ExperimentConfig cfg = base_config({"b", 1.0, 1, 1, 0.1});
  cfg.numerics.impact_speed = tiled.impact_speed;
  Simulation sim(cfg, setup_from(tiled));
  return settle(sim, "b", tiled.impact_speed, kPrepTiledMaxTime);
}

double prep_max_time = kPrepMaxTime;  // --prep-time

Cached cached_packing(const std::string& name, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name + ".bin";
  Cached c;
  if (load(path, c)) return c;
  if (name == "b") {
    c = prepare_tiled(tile(cached_packing("a", dir), 5, 2, 1));
  } else if (name == "a") {
    // ~0.9 of the random-placement jamming fraction of AR 25
    c = prepare({"a", 25.0, 10, 550, 0.11}, prep_max_time);
  } else if (name == "c") {
    c = prepare({"c", 1.0, 1, 5000, 0.3}, prep_max_time);  // ~0.85 of spheres' jamming fraction
  } else {
    throw std::invalid_argument("unknown case " + name);
  }
  save(path, c);
  return c;
}

// ---- timing ------------------------------------------------------------------------------

struct Sample {
  double seconds = 0.0;
  PhaseTimes phases;
  double neighbors = 0.0, contacts = 0.0;  // per element, mean over the timed steps' end
  std::uint64_t rebuilds = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// kB field of /proc/self/status (VmRSS: now, VmHWM: peak); -1 if unavailable.
long status_kib(const char* field) {
  std::ifstream f("/proc/self/status");
  const std::string key = std::string(field) + ":";
  for (std::string line; std::getline(f, line);)
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size()));
  return -1;
}

long rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

Sample time_run(const Cached& c, int threads, int warmup, int steps, double skin_factor,
                int reorder) {
  omp_set_num_threads(threads);
  ExperimentConfig cfg = base_config({"", 1.0, 1, 1, 0.1});
  cfg.numerics.impact_speed = c.impact_speed;
  if (skin_factor > 0.0) cfg.numerics.neighbor_skin = skin_factor * c.radius.front();
  Simulation sim(cfg, setup_from(c));
  if (reorder > 0) sim.set_reorder_interval(static_cast<std::uint64_t>(reorder));
  TriaxialBox box(sim.walls());
  const ServoParams servo = servo_params(cfg, kPressure, c.impact_speed, sim.elements().mass[0]);
  box.set_control(BoxWall::top, WallControl::prescribed);
  box.set_prescribed_speed(BoxWall::top, kCompressionRate * box.size().z());
  const double dt = sim.time_step();
  for (int k = 0; k < warmup; ++k) {
    box.update_velocities(servo, dt);
    sim.step();
  }
  sim.reset_phase_times();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    box.update_velocities(servo, dt);
    sim.step();
  }
  Sample out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.phases = sim.phase_times();
  const double n = static_cast<double>(sim.elements().size());
  out.neighbors = 2.0 * static_cast<double>(sim.neighbors().pairs().size()) / n;
  out.contacts = 2.0 * static_cast<double>(sim.contacts().active_count()) / n;
  out.rebuilds = out.phases.rebuilds;
  return out;
}

// Bytes per element of every per-element, per-pair and per-bond array of a case (vector
// capacities, after the warm-up), as a markdown table.
void memory_audit(const std::string& name, const Cached& c, int warmup) {
  ExperimentConfig cfg = base_config({"", 1.0, 1, 1, 0.1});
  cfg.numerics.impact_speed = c.impact_speed;
  Simulation sim(cfg, setup_from(c));
  for (int k = 0; k < warmup; ++k)
    sim.step();
  const double n = static_cast<double>(sim.elements().size());
  const ElementStore& s = sim.elements();
  const BondStore& b = sim.bonds();
  const ContactPass& cp = sim.contacts();
  const double slots = static_cast<double>(cp.slot_capacity());
  auto cap = [](const auto& v) {
    return static_cast<double>(v.capacity() *
                               sizeof(typename std::decay_t<decltype(v)>::value_type));
  };
  const double store = cap(s.position) + cap(s.orientation) + cap(s.axis) + cap(s.velocity) +
                       cap(s.angular_velocity) + cap(s.force) + cap(s.torque) + cap(s.radius) +
                       cap(s.half_length) + cap(s.mass) + cap(s.inertia_axial) +
                       cap(s.inertia_transverse) + cap(s.fiber) + cap(s.id) + cap(s.fixed) +
                       cap(s.external_force) + cap(s.external_torque) + cap(s.first);
  const double bonds = static_cast<double>(b.memory_bytes());
  const double pass = static_cast<double>(cp.memory_bytes());
  const double results = static_cast<double>(cp.result_bytes());
  const double history = static_cast<double>(cp.history().memory_bytes());
  const double joints = static_cast<double>(cp.joints().memory_bytes());
  const double list = static_cast<double>(sim.neighbors().memory_bytes());
  const double walls = static_cast<double>(sim.wall_contacts().memory_bytes());
  std::printf(
      "\nmemory of case %s: %.0f elements, %.2f listed pairs per element, pair arrays sized for "
      "%.2f (capacity), %.2f touching pairs per element (results for %.2f), %.3f touching wall "
      "contacts (element ends) per element\n\n",
      name.c_str(), n, static_cast<double>(sim.neighbors().pairs().size()) / n, slots / n,
      static_cast<double>(cp.touching().size()) / n, static_cast<double>(cp.result_capacity()) / n,
      static_cast<double>(sim.wall_contacts().active_count()) / n);
  std::printf("| array | B/element |\n|---|---|\n");
  const std::pair<const char*, double> rows[] = {
      {"element store (18 arrays)", store},
      {"bond store (active, constants index, rest rotation, axial force; the parameter table)",
       bonds},
      {"neighbor list (pairs, CSR slots, axis ends, cells, scratch)", list},
      {"wall contacts (CSR offsets, list of touching ends, thread buffers)", walls},
      {"contact pass: per slot (swap flag, result index), per element (count)", pass},
      {"contact pass: touching slots (force, point, normal force, slot, flags)", results},
      {"contact pass: pair history (state, touching, states saved at a rebuild)", history},
      {"contact pass: joint terms (terms, springs, forces, points, CSR, saved states)", joints},
  };
  double total = 0.0;
  for (const auto& [label, bytes] : rows) {
    std::printf("| %s | %.0f |\n", label, bytes / n);
    total += bytes;
  }
  std::printf("| **total** | **%.0f** |\n", total / n);
}

// Child mode (--rss-case): one run of the case in this fresh process; prints the peak RSS
// above the RSS once the cache is loaded, per element.
int rss_child(const std::string& name, const std::string& cache, int warmup, int steps) {
  const Cached c = cached_packing(name, cache);
  const long base = status_kib("VmRSS");
  time_run(c, 1, warmup, steps, 0.0, 0);
  const long peak = status_kib("VmHWM");
  std::printf("%.0f\n",
              1024.0 * static_cast<double>(peak - base) / static_cast<double>(c.x.size()));
  return 0;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string cases = "a,b,c", thread_list = "1,2", cache = "bench_cache";
  std::string rss_case;
  int repeats = 5, warmup = 200, steps = 0, reorder = 0, memory = 0;
  double skin = 0.0;
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) {
      std::printf(
          "usage: bench_step [--case a,b,c] [--steps N] [--warmup N] [--repeats R]\n"
          "                  [--threads LIST] [--cache DIR] [--skin F] [--reorder N]\n"
          "                  [--memory 1] [--prep-time S]\n"
          "Times the full step on the prepared packings (a) 550 AR-25 fibers, (b) ten times\n"
          "that, (c) 5000 spheres; see the comment at the top of benchmarks/bench_step.cpp\n"
          "and docs/benchmarks.md.\n");
      return 0;
    }
  if (argc % 2 == 0) {
    std::fprintf(stderr, "option %s needs a value (bench_step --help)\n", argv[argc - 1]);
    return 2;
  }
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string key = argv[k], value = argv[k + 1];
    if (key == "--case")
      cases = value;
    else if (key == "--threads")
      thread_list = value;
    else if (key == "--cache")
      cache = value;
    else if (key == "--repeats")
      repeats = std::stoi(value);
    else if (key == "--warmup")
      warmup = std::stoi(value);
    else if (key == "--steps")
      steps = std::stoi(value);
    else if (key == "--skin")
      skin = std::stod(value);
    else if (key == "--reorder")
      reorder = std::stoi(value);
    else if (key == "--memory")
      memory = std::stoi(value);
    else if (key == "--rss-case")
      rss_case = value;
    else if (key == "--prep-time")
      prep_max_time = std::stod(value);
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  if (!rss_case.empty()) return rss_child(rss_case, cache, warmup, steps > 0 ? steps : 20);
  const long rss_start = rss_kib();
  std::printf(
      "| case | elements | threads | element-steps/s | us/element-step | speed-up | "
      "neighbors/el | contacts/el | rebuild every | broad | contacts | bonds | walls | "
      "integr. | body | reorder | peak RSS B/el |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& name : split(cases)) {
    const Cached c = cached_packing(name, cache);
    const std::size_t n = c.x.size();
    const int case_steps = steps > 0 ? steps : (n > 20000 ? 200 : 1000);
    double one_thread = 0.0;
    for (const std::string& t : split(thread_list)) {
      const int threads = std::stoi(t);
      std::vector<Sample> runs;
      for (int r = 0; r < repeats; ++r)
        runs.push_back(time_run(c, threads, warmup, case_steps, skin, reorder));
      auto med = [&](auto field) {
        std::vector<double> v;
        for (const Sample& s : runs)
          v.push_back(field(s));
        return median(v);
      };
      const double sec = med([](const Sample& s) { return s.seconds; });
      const double rate = static_cast<double>(n) * case_steps / sec;
      if (threads == 1) one_thread = rate;
      auto share = [&](double PhaseTimes::*p) {
        return med([&](const Sample& s) { return s.phases.*p / s.phases.total(); });
      };
      const double rebuild_every = med([&](const Sample& s) {
        return s.rebuilds > 0 ? static_cast<double>(case_steps) / static_cast<double>(s.rebuilds)
                              : 0.0;
      });
      std::printf(
          "| %s | %zu | %d | %.3g M | %.4f | %s | %.2f | %.2f | %.1f | %.0f%% | %.0f%% | %.0f%% | "
          "%.0f%% | %.0f%% | %.0f%% | %.0f%% | %.0f |\n",
          name.c_str(), n, threads, rate * 1e-6, 1e6 / rate,
          one_thread > 0.0 ? std::to_string(rate / one_thread).substr(0, 4).c_str() : "-",
          med([](const Sample& s) { return s.neighbors; }),
          med([](const Sample& s) { return s.contacts; }), rebuild_every,
          100 * share(&PhaseTimes::broad_phase), 100 * share(&PhaseTimes::contacts),
          100 * share(&PhaseTimes::bonds), 100 * share(&PhaseTimes::walls),
          100 * share(&PhaseTimes::integration), 100 * share(&PhaseTimes::body),
          100 * share(&PhaseTimes::reorder),
          1024.0 * static_cast<double>(rss_kib() - rss_start) / static_cast<double>(n));
      std::fflush(stdout);
    }
  }
  std::printf(
      "\npeak RSS of one 1-thread run per case in its own process, above the loaded cache:\n");
  for (const std::string& name : split(cases)) {
    const std::string cmd = std::filesystem::read_symlink("/proc/self/exe").string() +
                            " --rss-case " + name + " --cache '" + cache + "' --warmup " +
                            std::to_string(warmup) + " --steps " +
                            std::to_string(steps > 0 ? steps : 20);
    FILE* child = popen(cmd.c_str(), "r");
    double per_element = -1.0;
    if (child) {
      if (std::fscanf(child, "%lf", &per_element) != 1) per_element = -1.0;
      pclose(child);
    }
    std::printf("  %s: %.0f B/element\n", name.c_str(), per_element);
  }
  if (memory)
    for (const std::string& name : split(cases))
      memory_audit(name, cached_packing(name, cache), warmup);
  return 0;
}
