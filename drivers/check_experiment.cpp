#include "drivers/check_experiment.h"

#include <fmt/format.h>

#include <omp.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>

#include "boundary/triaxial_box.h"
#include "core/capsule.h"
#include "drivers/progress.h"
#include "drivers/run_options.h"
#include "drivers/simulation.h"
#include "drivers/triaxial_experiment.h"
#include "fiber/fiber_builder.h"

namespace fiberdem {

namespace {

// A scene of straight, parallel, well-separated fibers with the packing's geometry:
// what a triaxial run is made of, for its time step and a cost calibration.
ExperimentConfig fibers_as_scene(const ExperimentConfig& c, int fibers, int elements) {
  ExperimentConfig s = c;
  s.experiment = ExperimentKind::scene;
  s.scene = {};
  s.duration = 1.0;
  const double d = c.fibers.diameter, length = c.fibers.aspect_ratio * d;
  for (int k = 0; k < fibers; ++k) {
    SceneFiber f;
    f.start = Vec3(0.0, 3.0 * d * k, 0.0);
    f.end = Vec3(length, 3.0 * d * k, 0.0);
    f.diameter = d;
    f.elements = elements;
    s.scene.fibers.push_back(f);
  }
  if (!s.numerics.impact_speed)  // the top platen is the fastest thing in a triaxial test
    s.numerics.impact_speed = std::max(0.1, c.triaxial.compression_strain_rate * length);
  return s;
}

// CPU seconds of this process so far (all threads).
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Wall seconds per element-step on `threads` free cores, from `step` run on one core up to
// `steps` times or 0.3 s of CPU, divided by the threads (ideal scaling). One core, because
// process CPU time measures a single thread's work on any load, while OpenMP threads that
// wait at a barrier for a thread the scheduler has taken off its core spin for the whole
// time slice: on a loaded machine a trial on two threads costs many times its work. The
// caller has set one OpenMP thread (TrialThreads). The first step (the first neighbor-list
// build, allocations) is not timed: a run spreads it over all its steps.
double trial_cost(const std::function<void()>& step, std::size_t elements, int threads,
                  std::uint64_t steps) {
  step();
  const double c0 = process_cpu_seconds();
  std::uint64_t n = 0;
  double used = 0;
  while (n < steps && used < 0.3) {
    step();
    ++n;
    used = process_cpu_seconds() - c0;
  }
  return used / (static_cast<double>(threads) * static_cast<double>(n) *
                 static_cast<double>(std::max<std::size_t>(1, elements)));
}

// One OpenMP thread while the check builds and times its trial simulations; the caller's
// thread count afterwards (`run` goes on to simulate).
class TrialThreads {
 public:
  TrialThreads() : previous_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~TrialThreads() { omp_set_num_threads(previous_); }
  TrialThreads(const TrialThreads&) = delete;
  TrialThreads& operator=(const TrialThreads&) = delete;

 private:
  int previous_;
};

constexpr std::uint64_t kTrialSteps = 400;

// The prepared packing of the Figure 1 runs (seed means, docs/reproduction.md): aspect
// ratio, prepared solid fraction, coordination (2 x inter-fiber contacts / elements).
struct PreparedPoint {
  double aspect_ratio, solid_fraction, coordination;
};
constexpr PreparedPoint kMeasuredPrepared[] = {{2, 0.573, 5.18},  {4, 0.496, 5.38},
                                               {7, 0.440, 2.55},  {10, 0.404, 2.32},
                                               {13, 0.386, 2.20}, {25, 0.362, 1.85}};

// A step of the prepared packing costs more than one of the loose trial packing by the
// contact pass, which grows with the solid fraction (not with the coordination: see
// docs/user-guide.md, "Run-time estimates"): cost(phi) = cost(phi0) * (1 + kDensityCost *
// (phi / phi0 - 1)), kDensityCost fitted to the compression phases of the Figure 1 runs.
constexpr double kDensityCost = 2.0;

// The settling's decay rate in units of the preparation damping (estimate_preparation).
constexpr double kSettleRate = 2.0;

double density_factor(double fraction, double initial_fraction) {
  return 1.0 + kDensityCost * (fraction / initial_fraction - 1.0);
}

// The trial cost of a triaxial config: a few hundred preparation steps on its generated
// packing (cached by what sets the cost: the packing's geometry and the threads it is
// divided by).
double packing_trial_cost(const ExperimentConfig& c, const CheckReport& r, TrialCache* cache) {
  const std::string key =
      fmt::format("{}|{}|{}|{}|{}|{}", c.fibers.aspect_ratio, r.elements_per_fiber, r.fibers,
                  c.fibers.diameter, c.triaxial.initial_solid_fraction, r.threads);
  if (cache) {
    const auto it = cache->find(key);
    if (it != cache->end()) return it->second;
  }
  TriaxialStart start = triaxial_start(c);
  Simulation sim(start.config, std::move(start.setup));
  TriaxialBox box(sim.walls());
  const ServoParams servo = servo_params(start.config, c.triaxial.confining_pressure,
                                         start.servo_max_speed, sim.elements().mass[0]);
  sim.set_global_damping(c.triaxial.preparation_damping);
  const double dt = sim.time_step();
  const double cost = trial_cost(
      [&] {
        box.update_velocities(servo, dt);
        sim.step();
      },
      sim.elements().size(), r.threads, kTrialSteps);
  if (cache) (*cache)[key] = cost;
  return cost;
}

}  // namespace

std::pair<double, double> expected_prepared_state(double ar) {
  const auto& t = kMeasuredPrepared;
  const std::size_t n = std::size(t);
  if (ar <= t[0].aspect_ratio) return {t[0].solid_fraction, t[0].coordination};
  if (ar >= t[n - 1].aspect_ratio) return {t[n - 1].solid_fraction, t[n - 1].coordination};
  std::size_t k = 1;
  while (t[k].aspect_ratio < ar)
    ++k;
  const double w =
      std::log(ar / t[k - 1].aspect_ratio) / std::log(t[k].aspect_ratio / t[k - 1].aspect_ratio);
  return {(1 - w) * t[k - 1].solid_fraction + w * t[k].solid_fraction,
          (1 - w) * t[k - 1].coordination + w * t[k].coordination};
}

PreparationEstimate estimate_preparation(const ExperimentConfig& c, double dt, double side,
                                         double cap, double prepared_fraction) {
  const TriaxialConfig& tx = c.triaxial;
  PreparationEstimate e;
  e.solid_fraction = std::max(prepared_fraction, tx.initial_solid_fraction);
  // Closing: the packing is a gas, every servo wall runs at the cap. The lateral sides
  // close from both ends (2 x cap), the height from the top only, so after a time
  // tau L0 / cap the volume is (1 - 2 tau)^2 (1 - tau) L0^3: solve for the volume ratio
  // of the initial to the prepared fraction (bisection: monotone on [0, 1/2]).
  const double ratio = tx.initial_solid_fraction / e.solid_fraction;
  double lo = 0.0, hi = 0.5;
  for (int i = 0; i < 60; ++i) {
    const double tau = 0.5 * (lo + hi);
    ((1 - 2 * tau) * (1 - 2 * tau) * (1 - tau) > ratio ? lo : hi) = tau;
  }
  const double tau = 0.5 * (lo + hi);
  e.close_time = tau * side / cap;
  // Settling: when the packing jams, its rms speed (of the order of the cap) decays
  // exponentially to the rest criterion speed_ratio x rate x H0. The global damping gamma
  // and the inelastic contacts take it away at about the same rate, so the rate is
  // kSettleRate x gamma (fitted to the settling of the Figure 1 runs, docs/user-guide.md).
  // Without damping the contacts' dissipation is not modelled and the closing time stands
  // in for the settling.
  const double rest_speed =
      tx.preparation_speed_ratio * tx.compression_strain_rate * (1 - tau) * side;
  const double gamma = tx.preparation_damping > 0 ? tx.preparation_damping : c.global_damping;
  e.settle_time = cap <= rest_speed ? 0.0
                  : gamma > 0       ? std::log(cap / rest_speed) / (kSettleRate * gamma)
                                    : e.close_time;
  const PreparationCriteria criteria = preparation_criteria(tx, dt);
  e.hold_time = static_cast<double>(criteria.hold_checks * criteria.check_every) * dt;
  e.steps = std::min(steps_for(e.close_time + e.settle_time + e.hold_time, dt), criteria.max_steps);
  return e;
}

CheckReport check_experiment(const ExperimentConfig& c, const CheckOptions& o) {
  CheckReport r;
  r.threads = resolve_threads(o.threads, c.threads);
  const TrialThreads one_thread;
  if (c.experiment == ExperimentKind::scene) {
    Simulation sim(c);
    const ElementStore& s = sim.elements();
    r.fibers = s.fiber_count();
    r.elements = s.size();
    r.bonds = sim.bonds().bond_count();
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (std::size_t i = 0; i < s.size(); ++i) {
      r.total_mass += s.mass[i];
      const Vec3 reach =
          (s.half_length[i] * body_axis(s.orientation[i])).cwiseAbs() + Vec3::Constant(s.radius[i]);
      lo = lo.cwiseMin(s.position[i] - reach);
      hi = hi.cwiseMax(s.position[i] + reach);
    }
    r.box_size = hi - lo;
    for (std::size_t f = 0; f < s.fiber_count(); ++f) {
      double length = 0;  // the chain's axis plus the two end caps
      for (std::size_t e = s.first[f]; e < s.first[f + 1]; ++e)
        length += 2.0 * s.half_length[e];
      r.longest_fiber = std::max(r.longest_fiber, length + 2.0 * s.radius[s.first[f]]);
    }
    r.time_step = sim.time_step_choice();
    r.steps = steps_for(c.duration, sim.time_step());
    r.simulated_time = c.duration;
    if (o.calibrate)
      r.seconds_per_element_step =
          trial_cost([&] { sim.step(); }, s.size(), r.threads, kTrialSteps);
    r.throughput_source = fmt::format("trial of up to {} steps of the scene", kTrialSteps);
    r.estimate_note = "the whole scene";
    r.estimated_compression_seconds =
        r.seconds_per_element_step * static_cast<double>(r.elements) * static_cast<double>(r.steps);
  } else {
    const FibersConfig& f = c.fibers;
    r.elements_per_fiber =
        f.elements_per_fiber > 0 ? f.elements_per_fiber : auto_element_count(f.aspect_ratio);
    const double d = f.diameter, radius = 0.5 * d;
    r.element_axis_length = (f.aspect_ratio * d - d) / r.elements_per_fiber;
    const double volume = fiber_solid_volume(radius, r.element_axis_length, r.elements_per_fiber);
    const double fiber_mass = c.material.density * volume;
    r.fibers =
        f.count ? static_cast<std::uint64_t>(*f.count)
                : static_cast<std::uint64_t>(std::max(1.0, std::round(*f.total_mass / fiber_mass)));
    r.elements = r.fibers * r.elements_per_fiber;
    r.bonds = r.fibers * (r.elements_per_fiber - 1);
    r.total_mass = fiber_mass * r.fibers;
    const double side = std::cbrt(r.fibers * volume / c.triaxial.initial_solid_fraction);
    r.box_size = Vec3::Constant(side);
    r.longest_fiber = f.aspect_ratio * d;
    const int sample_fibers = static_cast<int>(std::min<std::uint64_t>(r.fibers, 20));
    Simulation probe(fibers_as_scene(c, sample_fibers, r.elements_per_fiber));
    r.time_step = probe.time_step_choice();
    const double dt = r.time_step.time_step;
    r.simulated_time = c.triaxial.final_strain / c.triaxial.compression_strain_rate;
    r.steps = steps_for(r.simulated_time, dt);
    const double cap =
        c.triaxial.servo_max_speed ? *c.triaxial.servo_max_speed : default_servo_max_speed(side);
    const auto [fraction, z] = expected_prepared_state(f.aspect_ratio);
    r.preparation = estimate_preparation(c, dt, side, cap, fraction);
    r.preparation.coordination = z;
    if (o.calibrate) r.seconds_per_element_step = packing_trial_cost(c, r, o.cache);
    r.throughput_source =
        fmt::format("trial of {} preparation steps on the generated packing", kTrialSteps);
    // The closing is a gas pressed by the walls, as in the trial; the settling, the held
    // checks and the compression are steps of the prepared packing and denser.
    const double dense = density_factor(fraction, c.triaxial.initial_solid_fraction);
    const double steps = static_cast<double>(r.preparation.steps);
    const double closing_steps = std::min(steps, r.preparation.close_time / dt);
    const double per_step = r.seconds_per_element_step * static_cast<double>(r.elements);
    r.compression_seconds_per_element_step = r.seconds_per_element_step * dense;
    r.estimated_preparation_seconds = per_step * (closing_steps + (steps - closing_steps) * dense);
    r.estimated_compression_seconds = per_step * dense * static_cast<double>(r.steps);
    r.estimate_note = "preparation and compression, contacts at the prepared solid fraction";
  }
  r.estimated_wall_seconds = r.estimated_preparation_seconds + r.estimated_compression_seconds;
  r.warnings = check_warnings(r);
  return r;
}

std::vector<std::string> check_warnings(const CheckReport& r) {
  std::vector<std::string> warnings;
  if (r.estimated_wall_seconds > kAbsurdRunSeconds)
    warnings.push_back(fmt::format(
        "the estimated run time, {}, is over a day: check the sizes, rates and duration",
        format_duration(r.estimated_wall_seconds)));
  const double extent = r.box_size.maxCoeff();
  if (r.longest_fiber > 0 && extent > kAbsurdGeometryRatio * r.longest_fiber)
    warnings.push_back(fmt::format(
        "the {:.4g} m box is {:.3g} times the longest fiber ({:.4g} m): check the coordinates",
        extent, extent / r.longest_fiber, r.longest_fiber));
  return warnings;
}

std::string format_check_report(const ExperimentConfig& c, const CheckReport& r) {
  std::string out;
  auto line = [&](const std::string& key, const std::string& value) {
    out += fmt::format("{:<22} {}\n", key, value);
  };
  line("experiment", c.experiment == ExperimentKind::scene ? "scene" : "triaxial");
  line("name", c.name);
  line("fibers", std::to_string(r.fibers));
  line("elements", std::to_string(r.elements));
  if (r.elements_per_fiber > 0)
    line("elements per fiber", fmt::format("{} (axis length Lc = {:.4g} m)", r.elements_per_fiber,
                                           r.element_axis_length));
  line("bonds", std::to_string(r.bonds));
  line("total mass", fmt::format("{:.4g} kg", r.total_mass));
  line(c.experiment == ExperimentKind::scene ? "bounding box" : "initial box",
       fmt::format("{:.4g} x {:.4g} x {:.4g} m", r.box_size.x(), r.box_size.y(), r.box_size.z()));
  line("time step", fmt::format("{:.4g} s (set by {})", r.time_step.time_step, r.time_step.set_by));
  line("stability limit", fmt::format("{:.4g} s", r.time_step.stability_limit));
  for (const TimeStepLimit& l : r.time_step.limits)
    line("  limit", fmt::format("{:<24} {:.4g} s (safety {:.3g})", l.name, l.seconds, l.safety));
  const bool triaxial = c.experiment == ExperimentKind::triaxial;
  if (triaxial) {
    const PreparationEstimate& p = r.preparation;
    line("preparation steps",
         fmt::format("~{} ({:.3g} s simulated: closing {:.3g} s at the servo cap, settling "
                     "{:.3g} s, held {:.3g} s)",
                     p.steps, p.close_time + p.settle_time + p.hold_time, p.close_time,
                     p.settle_time, p.hold_time));
    line(
        "expected prepared",
        fmt::format("solid fraction {:.3f}, coordination {:.2f} (~{:.0f} contacts; Figure 1 "
                    "runs at AR {:.3g})",
                    p.solid_fraction, p.coordination,
                    0.5 * p.coordination * static_cast<double>(r.elements), c.fibers.aspect_ratio));
  }
  line(triaxial ? "compression steps" : "steps",
       fmt::format("{} ({:.4g} s simulated)", r.steps, r.simulated_time));
  if (r.seconds_per_element_step > 0) {
    line("throughput",
         fmt::format("{:.3g} element-steps/s per run on {} free core{} ({}; process CPU time "
                     "on one core, divided by the threads)",
                     1.0 / r.seconds_per_element_step, r.threads, r.threads == 1 ? "" : "s",
                     r.throughput_source));
    if (triaxial)
      line("  dense packing", fmt::format("{:.3g} element-steps/s at the prepared fraction",
                                          1.0 / r.compression_seconds_per_element_step));
    line("estimated run time",
         triaxial ? fmt::format("{} on free cores (preparation {}, compression {}; {})",
                                format_duration(r.estimated_wall_seconds),
                                format_duration(r.estimated_preparation_seconds),
                                format_duration(r.estimated_compression_seconds), r.estimate_note)
                  : fmt::format("{} on free cores ({})", format_duration(r.estimated_wall_seconds),
                                r.estimate_note));
  }
  for (const std::string& w : r.warnings)
    out += "warning: " + w + "\n";
  return out;
}

}  // namespace fiberdem
