#include "drivers/scene_experiment.h"

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "core/element_order.h"
#include "core/reorder.h"
#include "drivers/progress.h"
#include "drivers/run_error.h"
#include "drivers/run_record.h"
#include "drivers/simulation.h"
#include "io/result_writer.h"

namespace fiberdem {

int resolve_threads(int option_threads, int config_threads) {
  if (option_threads > 0) return option_threads;
  if (config_threads > 0) return config_threads;
  return omp_get_num_procs();
}

namespace {

// Bonds by the id of their lower element (the set-up order, whatever the reorderings).
std::vector<double> bond_axial_forces(const Simulation& sim) {
  std::vector<double> f;
  for (std::uint32_t i : id_order(sim.elements()))
    if (sim.bonds().active[i]) f.push_back(sim.bonds().axial_force[i]);
  return f;
}

}  // namespace

RunSummary run_scene_experiment(const ExperimentConfig& config, const RunOptions& options) {
  RunSummary summary;
  summary.threads = resolve_threads(options.threads, config.threads);
  omp_set_num_threads(summary.threads);

  Simulation sim(config);
  sim.set_reorder_interval(kRunReorderInterval);  // the file is in id order regardless
  const double dt = sim.time_step();
  const std::uint64_t total_steps = steps_for(config.duration, dt);
  // Sample every output.sample_time (positions included), or 100 times per run.
  const bool with_positions = config.output.sample_time.has_value();
  const std::uint64_t sample_every = with_positions ? steps_for(*config.output.sample_time, dt)
                                                    : std::max<std::uint64_t>(1, total_steps / 100);

  summary.result_path = result_path(config, options);
  Provenance prov = opening_provenance(config, summary.threads, dt, sim.elements().size());
  ResultWriter out(summary.result_path, config.yaml, prov);
  out.write_topology(sim.elements());

  spdlog::info("scene '{}': {} fibers, {} elements, {} bonds", config.name,
               sim.elements().fiber_count(), sim.elements().size(), sim.bonds().bond_count());
  spdlog::info("time step {:.4g} s (set by {}), {} steps, {} threads", dt,
               sim.time_step_choice().set_by, total_steps, summary.threads);

  auto sample = [&] {
    out.append_scalar("time", sim.time());
    out.append_scalar("kinetic_energy", sim.kinetic_energy());
    out.append_scalar("bond_energy", sim.bond_energy());
    out.append_scalar("contacts", static_cast<double>(sim.contacts().active_count()));
    out.append_scalar("wall_contacts", static_cast<double>(sim.wall_contacts().active_count()));
    if (with_positions) out.append_positions(sim.elements());
    out.flush();
  };

  const RunClock clock;
  auto finish = [&](const std::string& status) {
    close_record(out, prov, summary, sim.steps_done(), clock, status);
  };

  Progress progress(options.quiet);
  sample();
  for (std::uint64_t k = 1; k <= total_steps; ++k) {
    sim.step();
    if (k % sample_every == 0 || k == total_steps) {
      if (!state_is_finite(sim.elements())) {
        const std::string why = fmt::format(
            "the state became non-finite at t = {:.6g} s (step {}): the time step {:.4g} s is "
            "too large for this scene; lower numerics.time_step_safety or numerics.time_step",
            sim.time(), k, dt);
        finish("failed: " + why);
        throw RunError(why);
      }
      sample();
      progress.update(static_cast<double>(k) / total_steps, k,
                      fmt::format("t = {:.4g} s", sim.time()));
    }
  }
  out.write_final_state(sim.elements());
  const std::vector<double> fb = bond_axial_forces(sim);
  out.write_dataset("/final/bond_axial_force", fb, {fb.size()});
  finish("completed");
  progress.finish(summary.steps, fmt::format("t = {:.4g} s", sim.time()));
  spdlog::info(
      "wrote {} ({:.3g} s, {:.3g} element-steps/s)", summary.result_path, summary.wall_seconds,
      summary.wall_seconds > 0
          ? static_cast<double>(summary.steps) * sim.elements().size() / summary.wall_seconds
          : 0.0);
  return summary;
}

}  // namespace fiberdem
