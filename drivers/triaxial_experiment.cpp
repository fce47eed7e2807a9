#include "drivers/triaxial_experiment.h"

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "boundary/triaxial_box.h"
#include "core/reorder.h"
#include "drivers/crossing_monitor.h"
#include "drivers/interrupt.h"
#include "drivers/measurements.h"
#include "drivers/packing_generator.h"
#include "drivers/progress.h"
#include "drivers/rest_loop.h"
#include "drivers/run_error.h"
#include "drivers/run_record.h"
#include "drivers/simulation.h"
#include "drivers/triaxial_checkpoint.h"
#include "drivers/triaxial_deposition.h"
#include "fiberdem_version.h"
#include "io/checkpoint.h"
#include "io/config_error.h"
#include "io/config_parser.h"
#include "io/result_writer.h"
#include "io/xdmf_writer.h"

namespace fiberdem {

ServoParams servo_params(const ExperimentConfig& config, double pressure, double max_speed,
                         double element_mass) {
  return ServoParams{pressure,     config.triaxial.servo_gain,
                     max_speed,    servo_damping_factor(config.material.restitution),
                     element_mass, config.triaxial.servo_integral_steps};
}

double default_servo_max_speed(double box_side) {
  return box_side;
}

namespace {

constexpr BoxWall kServoWalls[] = {BoxWall::top, BoxWall::x_min, BoxWall::x_max, BoxWall::y_min,
                                   BoxWall::y_max};

// Largest relative deviation of the servo walls' stresses from the target.
double servo_stress_error(const TriaxialBox& box, double p, bool include_top) {
  double worst = 0.0;
  for (BoxWall w : kServoWalls) {
    if (w == BoxWall::top && !include_top) continue;
    worst = std::max(worst, std::abs(box.stress(w) - p) / p);
  }
  return worst;
}

}  // namespace

TriaxialStart triaxial_start(const ExperimentConfig& config) {
  const TriaxialConfig& tx = config.triaxial;
  Packing packing;
  try {
    packing = generate_packing(packing_spec(config));
  } catch (const PackingError& e) {
    throw ConfigError(config.source_file, "triaxial.initial_solid_fraction",
                      fmt::format("{}", tx.initial_solid_fraction), e.what());
  }
  TriaxialStart start;
  start.box_side = packing.box_side;
  start.servo_max_speed =
      tx.servo_max_speed ? *tx.servo_max_speed : default_servo_max_speed(start.box_side);
  start.config = config;
  // The fastest impacts: the servo walls closing at their cap, and with a deposition the
  // fibers landing after a free fall across the box.
  if (!start.config.numerics.impact_speed)
    start.config.numerics.impact_speed =
        tx.preparation == Preparation::deposition
            ? std::max(start.servo_max_speed,
                       std::sqrt(2.0 * deposition_gravity(config).norm() * start.box_side))
            : start.servo_max_speed;
  start.setup.elements = std::move(packing.elements);
  start.setup.walls = make_box_walls(Vec3::Zero(), Vec3::Constant(start.box_side));
  return start;
}

PreparationCriteria preparation_criteria(const TriaxialConfig& tx, double dt) {
  PreparationCriteria c;
  c.damping = tx.preparation_damping;
  c.stress_tolerance = tx.preparation_tolerance;
  c.force_ratio = tx.preparation_force_ratio;
  c.speed_ratio = tx.preparation_speed_ratio;
  c.fraction_drift = tx.preparation_fraction_drift;
  c.min_coordination = tx.preparation_min_coordination;
  c.strain_rate = tx.compression_strain_rate;
  c.check_every = 100;
  c.hold_checks = 10;  // criteria must hold over 10 consecutive checks (1000 steps)
  c.max_steps = steps_for(tx.preparation_max_time, dt);
  return c;
}

bool preparation_criteria_met(const PreparationCheck& c, const PreparationCriteria& criteria) {
  return c.stress_error < criteria.stress_tolerance && c.unbalanced_force < criteria.force_ratio &&
         c.speed_ratio < criteria.speed_ratio &&
         std::abs(c.solid_fraction - c.streak_fraction) <
             criteria.fraction_drift * c.streak_fraction &&
         c.coordination >= criteria.min_coordination;
}

PreparationCheck prepare_triaxial(Simulation& sim, TriaxialBox& box, const ServoParams& servo,
                                  const PreparationCriteria& criteria,
                                  const std::function<void(const PreparationCheck&)>& on_check,
                                  const PreparationCheck& from,
                                  const std::function<void(const PreparationCheck&)>& after_step) {
  sim.set_global_damping(criteria.damping);
  // Both sums run in the stable-id order, so a preparation continued from a checkpoint
  // (after reorderings) gets the same bits as the one that started it.
  const double fiber_volume = solid_volume(sim.elements());
  const double mass = total_mass(sim.elements());
  const double fibers = static_cast<double>(std::max<std::size_t>(1, sim.elements().fiber_count()));
  auto holds = [&](PreparationCheck& check) {
    check.stress_error = servo_stress_error(box, servo.pressure, true);
    check.unbalanced_force = unbalanced_force_ratio(sim);
    check.speed_ratio =
        std::sqrt(2.0 * sim.kinetic_energy() / mass) / (criteria.strain_rate * box.size().z());
    check.solid_fraction = fiber_volume / box.volume();
    check.coordination = 2.0 * static_cast<double>(interfiber_contacts(sim)) / fibers;
    if (check.held == 0) check.streak_fraction = check.solid_fraction;
    return preparation_criteria_met(check, criteria);
  };
  return step_until_at_rest<PreparationCheck>(sim, box, servo, criteria, holds, on_check, from,
                                              after_step);
}

namespace {

// What a restarted run continues from, read from its checkpoint.
struct TriaxialResume {
  CheckpointHeader header;
  SimulationState state;
  ResultPosition result;
  TriaxialProgress progress;
  std::string result_path;
};

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s));
}

// The run, from a fresh packing (resume null) or from a checkpoint.
RunSummary run_triaxial(const ExperimentConfig& config_in, const RunOptions& options,
                        TriaxialResume* resume) {
  RunSummary summary;
  summary.threads = resolve_threads(options.threads, config_in.threads);
  omp_set_num_threads(summary.threads);
  const TriaxialConfig& tx = config_in.triaxial;
  const double p = tx.confining_pressure;

  // 1. The packing (bad input when random placement cannot reach the fraction), or the
  // checkpoint's state.
  TriaxialProgress run_state;
  ExperimentConfig config = config_in;
  std::unique_ptr<Simulation> simulation;
  if (resume) {
    run_state = resume->progress;
    if (!config.numerics.impact_speed) config.numerics.impact_speed = run_state.servo_max_speed;
    simulation = std::make_unique<Simulation>(config, std::move(resume->state));
  } else {
    TriaxialStart start = triaxial_start(config_in);
    run_state.box_side = start.box_side;
    run_state.servo_max_speed = start.servo_max_speed;
    run_state.depositing = tx.preparation == Preparation::deposition;
    config = start.config;
    // The deposition's gravity acts from the set-up's force pass on (it feeds the first half
    // kick); the simulation is built with it and set back to the config's after the deposition.
    ExperimentConfig built = config;
    if (run_state.depositing) built.gravity = deposition_gravity(config);
    simulation = std::make_unique<Simulation>(built, std::move(start.setup));
    run_state.fiber_volume = solid_volume(simulation->elements());
    run_state.element_mass = simulation->elements().mass[0];
  }
  Simulation& sim = *simulation;
  const double side = run_state.box_side;
  const double max_speed = run_state.servo_max_speed;
  sim.set_reorder_interval(kRunReorderInterval);  // the file is in id order regardless
  TriaxialBox box(sim.walls());
  if (resume) restore_box(run_state, box);
  const ServoParams servo = servo_params(config, p, max_speed, run_state.element_mass);
  const double dt = sim.time_step();
  const double fiber_volume = run_state.fiber_volume;
  const double d = 2.0 * sim.elements().radius[0];
  const double inertial_number =
      tx.compression_strain_rate * d * std::sqrt(config.material.density / p);

  // 2. The result file: new, or the checkpoint's, cut back to where the checkpoint was.
  summary.result_path = resume ? resume->result_path : result_path(config, options);
  Provenance prov = opening_provenance(config, summary.threads, dt, sim.elements().size());
  ResultWriter out = resume ? ResultWriter(summary.result_path, resume->result)
                            : ResultWriter(summary.result_path, config.yaml, prov);
  const std::size_t fibers = sim.elements().fiber_count();
  const std::size_t per_fiber = sim.elements().size() / fibers + 1;
  if (resume) {
    prov.started = resume->header.started;
    prov.restarts = resume->header.restarts + 1;
    out.write_provenance(prov);
  } else {
    out.write_topology(sim.elements());
    out.write_attribute("/provenance", "inertial_number", inertial_number);
    out.write_attribute("/provenance", "initial_box_side", side);
    out.write_attribute("/provenance", "servo_max_speed", max_speed);
    // Static parts of the ParaView view: polyline connectivity, radius per point, box faces.
    std::vector<std::int64_t> connectivity(fibers * per_fiber);
    for (std::size_t k = 0; k < connectivity.size(); ++k)
      connectivity[k] = static_cast<std::int64_t>(k);
    out.write_int_dataset("/fibers/polyline_connectivity", connectivity, {fibers, per_fiber});
    out.write_dataset("/fibers/point_radius",
                      std::vector<double>(fibers * per_fiber, sim.elements().radius[0]),
                      {fibers * per_fiber});
    out.write_int_dataset("/fibers/box_faces",
                          {0, 1, 3, 2, 4, 5, 7, 6, 0, 2, 6, 4, 1, 3, 7, 5, 0, 1, 5, 4, 2, 3, 7, 6},
                          {6, 4});
  }
  const std::string xdmf_path =
      (std::filesystem::path(summary.result_path).replace_extension(".xdmf")).string();
  std::vector<XdmfSnapshot> xdmf_snapshots = run_state.snapshots;
  // A restart's view lists the snapshots the result file still has.
  if (resume && !xdmf_snapshots.empty())
    write_xdmf(xdmf_path, std::filesystem::path(summary.result_path).filename().string(),
               xdmf_snapshots, fibers, per_fiber, "/fibers/point_radius");
  else if (resume)
    std::filesystem::remove(xdmf_path);

  spdlog::info(
      "triaxial '{}': {} fibers x {} elements, box {:.4g} m, initial solid fraction {:.4g}",
      config.name, sim.elements().fiber_count(),
      sim.elements().size() / std::max<std::size_t>(1, sim.elements().fiber_count()), side,
      fiber_volume / (side * side * side));
  spdlog::info("time step {:.4g} s (set by {}), confining pressure {:.4g} Pa, gravity {}", dt,
               sim.time_step_choice().set_by, p,
               config.gravity.norm() > 0 ? fmt::format("[{}, {}, {}] m/s^2", config.gravity.x(),
                                                       config.gravity.y(), config.gravity.z())
                                         : std::string("off"));
  spdlog::info("inertial number I = {:.3g} (quasi-static needs I <~ 1e-3)", inertial_number);
  if (inertial_number > 1e-3)
    spdlog::warn(
        "I = {:.3g} > 1e-3: the compression may not be quasi-static; lower "
        "triaxial.compression_strain_rate",
        inertial_number);
  if (resume)
    spdlog::info("continuing from step {} (t = {:.6g} s, {}), restart {}", sim.steps_done(),
                 sim.time(), run_state.compressing ? "compressing" : "preparing", prov.restarts);

  // The clocks of the run count every attempt.
  const RunClock clock(resume ? resume->header.wall_seconds : 0.0,
                       resume ? resume->header.cpu_seconds : 0.0);
  auto finish = [&](const std::string& status) {
    close_record(out, prov, summary, sim.steps_done(), clock, status);
  };
  auto fail = [&](const std::string& why) {
    finish("failed: " + why);
    throw RunError(why);
  };
  auto stop_if_not_finite = [&](const std::string& when) {
    if (!state_is_finite(sim.elements()))
      fail(
          fmt::format("the state became non-finite {}: lower numerics.time_step_safety and "
                      "numerics.bond_time_step_safety",
                      when));
  };
  auto thermo = [&](const char* phase, double strain) {
    const Vec3 size = box.size();
    spdlog::info(
        "{:>9} step {:>9} t {:.5f} s  strain {:.4f}  s_axial {:.4g} Pa  s_lat {:.4g} Pa  "
        "phi {:.4f}  Z {:.3f}  KE {:.3e} J  ufr {:.3e}",
        phase, sim.steps_done(), sim.time(), strain, box.stress(BoxWall::top), box.lateral_stress(),
        fiber_volume / size.prod(), coordination(sim), sim.kinetic_energy(),
        unbalanced_force_ratio(sim));
  };

  // Checkpoints: every checkpoint_interval of simulated time, every checkpoint_wall_minutes
  // of wall time, and at an interrupt (which then ends the run). Writing one reads the state
  // and flushes the result file; neither changes what the run computes.
  const std::string checkpoint_path = checkpoint_path_for(summary.result_path);
  // A fresh run's result file is new, so an older checkpoint next to it no longer fits it.
  if (!resume) std::filesystem::remove(checkpoint_path);
  const double every = config.output.checkpoint_interval;
  const auto wall_every = seconds(60.0 * config.output.checkpoint_wall_minutes);
  auto next_time_after = [&](double t) {
    return every > 0 ? (std::floor(t / every) + 1.0) * every : HUGE_VAL;
  };
  double next_checkpoint_time = next_time_after(sim.time());
  auto last_checkpoint_wall = std::chrono::steady_clock::now();
  auto checkpoint_due = [&] {
    if (options.stop_at_step > 0 && sim.steps_done() >= options.stop_at_step) request_interrupt();
    return interrupt_requested() || sim.time() >= next_checkpoint_time ||
           (config.output.checkpoint_wall_minutes > 0 &&
            std::chrono::steady_clock::now() - last_checkpoint_wall >= wall_every);
  };
  auto checkpoint = [&] {
    const auto w0 = std::chrono::steady_clock::now();
    save_box(box, run_state);
    run_state.snapshots = xdmf_snapshots;
    CheckpointHeader h;
    h.version = FIBERDEM_VERSION;
    h.git_hash = FIBERDEM_GIT_HASH;
    h.config_yaml = config.yaml;
    h.result_file = std::filesystem::path(summary.result_path).filename().string();
    h.started = prov.started;
    h.wall_seconds = clock.wall_seconds();
    h.cpu_seconds = clock.cpu_seconds();
    h.restarts = prov.restarts;
    write_checkpoint(checkpoint_path, h, sim.state(), out.position(),
                     [&](h5::File& f) { write_triaxial_progress(f, run_state); });
    last_checkpoint_wall = std::chrono::steady_clock::now();
    next_checkpoint_time = next_time_after(sim.time());
    spdlog::info("checkpoint at step {} (t = {:.6g} s): {} in {:.2f} s", sim.steps_done(),
                 sim.time(), checkpoint_path,
                 std::chrono::duration<double>(last_checkpoint_wall - w0).count());
    if (interrupt_requested()) {
      finish("interrupted");
      throw RunInterrupted(fmt::format(
          "interrupted at step {}: checkpoint {} written; continue with `fiberdem run --restart "
          "{}`",
          sim.steps_done(), checkpoint_path, checkpoint_path));
    }
  };

  // 3. Preparation: with a deposition first the fall under gravity in the fixed box, then
  // five servo walls at p, bottom fixed, until at rest.
  double h0 = run_state.h0, prep_time = run_state.prep_time;
  if (!run_state.compressing) {
    Progress progress(options.quiet);
    const PreparationCriteria criteria = preparation_criteria(tx, dt);
    const std::uint64_t max_prep_steps = criteria.max_steps;
    const std::uint64_t check_every = criteria.check_every;
    if (run_state.depositing) {
      const double area = box.area(BoxWall::bottom);
      auto on_check = [&](const DepositionCheck& c) {
        const std::uint64_t k = c.step;
        stop_if_not_finite(fmt::format("during the deposition at t = {:.6g} s", sim.time()));
        if (k % (10 * check_every) == 0) {
          out.append_scalar("/deposition/time", sim.time());
          out.append_scalar("/deposition/bed_height", c.bed_height);
          out.append_scalar("/deposition/bed_solid_fraction", fiber_volume / (area * c.bed_height));
          out.append_scalar("/deposition/kinetic_energy", sim.kinetic_energy());
          out.append_scalar("/deposition/unbalanced_force", c.unbalanced_force);
          out.flush();
        }
        if (k % static_cast<std::uint64_t>(config.output.thermo_interval) == 0)
          thermo("depositing", 0.0);
        progress.update(
            std::min(1.0, static_cast<double>(k) / max_prep_steps), k,
            fmt::format("depositing  bed phi {:.3f}  ufr {:.2e}  speed {:.2e}",
                        fiber_volume / (area * c.bed_height), c.unbalanced_force, c.speed_ratio),
            true);
      };
      auto after_step = [&](const DepositionCheck& c) {
        if (!checkpoint_due()) return;
        run_state.deposition = c;
        checkpoint();
      };
      if (!resume || sim.steps_done() == 0) {
        const Vec3 g = deposition_gravity(config);
        spdlog::info(
            "deposition: the fibers fall under gravity [{}, {}, {}] m/s^2 in the fixed box", g.x(),
            g.y(), g.z());
      }
      const DepositionCheck last =
          deposit_triaxial(sim, box, criteria, on_check, run_state.deposition, after_step);
      if (!last.at_rest)
        fail(fmt::format(
            "the deposition did not come to rest within triaxial.preparation_max_time = {} s: "
            "{} contacts on the bottom wall, unbalanced-force ratio {:.3g} (need {:.3g}), rms "
            "speed {:.3g} of the compression speed (need {:.3g}), bed height {:.4g} m; raise "
            "preparation_max_time or set triaxial.preparation_damping",
            tx.preparation_max_time, last.bottom_contacts, last.unbalanced_force,
            tx.preparation_force_ratio, last.speed_ratio, tx.preparation_speed_ratio,
            last.bed_height));
      close_box_on_bed(sim, box);
      // Confinement and compression under the config's gravity (off unless set).
      sim.set_gravity(config.gravity);
      const double deposited_fraction = fiber_volume / box.volume();
      out.write_attribute("/provenance", "deposition_time", sim.time());
      out.write_attribute("/provenance", "deposition_height", box.size().z());
      out.write_attribute("/provenance", "deposition_solid_fraction", deposited_fraction);
      thermo("deposited", 0.0);
      spdlog::info(
          "deposited in {:.4g} s simulated: bed {:.4g} m high, solid fraction {:.4f} under the "
          "top wall",
          sim.time(), box.size().z(), deposited_fraction);
      run_state.deposition = last;
      run_state.depositing = false;
    }
    auto on_check = [&](const PreparationCheck& c) {
      const std::uint64_t k = c.step;
      stop_if_not_finite(fmt::format("during preparation at t = {:.6g} s", sim.time()));
      if (k % (10 * check_every) == 0) {
        out.append_scalar("/preparation/time", sim.time());
        out.append_scalar("/preparation/stress_axial", box.stress(BoxWall::top));
        out.append_scalar("/preparation/stress_lateral", box.lateral_stress());
        out.append_scalar("/preparation/solid_fraction", fiber_volume / box.volume());
        out.append_scalar("/preparation/kinetic_energy", sim.kinetic_energy());
        out.append_scalar("/preparation/unbalanced_force", c.unbalanced_force);
        out.flush();
      }
      if (k % static_cast<std::uint64_t>(config.output.thermo_interval) == 0)
        thermo("preparing", 0.0);
      // Preparation ends when the criteria hold, so its share of preparation_max_time only
      // bounds the time left.
      progress.update(
          std::min(1.0, static_cast<double>(k) / max_prep_steps), k,
          fmt::format("preparing  phi {:.3f}  stress err {:.1f}%  ufr {:.2e}  speed {:.2e}",
                      fiber_volume / box.volume(), 100 * c.stress_error, c.unbalanced_force,
                      c.speed_ratio),
          true);
    };
    auto after_step = [&](const PreparationCheck& c) {
      if (!checkpoint_due()) return;
      run_state.check = c;
      checkpoint();
    };
    const PreparationCheck last =
        prepare_triaxial(sim, box, servo, criteria, on_check, run_state.check, after_step);
    if (!last.at_rest)
      fail(fmt::format(
          "preparation did not come to rest within triaxial.preparation_max_time = {} "
          "s: wall stresses within {:.2g}% of p (need {:.2g}%), unbalanced-force ratio "
          "{:.3g} (need {:.3g}), rms speed {:.3g} of the compression speed (need {:.3g}), "
          "solid fraction {:.4g}, {:.3g} contacts per fiber (need {:.3g}: fewer means the "
          "walls, not a fiber network, hold the fibers); raise preparation_max_time or set "
          "triaxial.preparation_damping",
          tx.preparation_max_time, 100 * last.stress_error, 100 * tx.preparation_tolerance,
          last.unbalanced_force, tx.preparation_force_ratio, last.speed_ratio,
          tx.preparation_speed_ratio, last.solid_fraction, last.coordination,
          tx.preparation_min_coordination));
    progress.finish(sim.steps_done(), "prepared");
    thermo("prepared", 0.0);
    h0 = box.size().z();
    prep_time = sim.time();
    out.write_attribute("/provenance", "preparation_time", prep_time);
    out.write_attribute("/provenance", "initial_height", h0);
    out.write_attribute("/provenance", "preparation_speed_ratio", last.speed_ratio);
    out.write_attribute("/provenance", "preparation_unbalanced_force", last.unbalanced_force);
    spdlog::info("prepared in {:.4g} s simulated: H0 = {:.4g} m, solid fraction {:.4f}", prep_time,
                 h0, fiber_volume / box.volume());

    // The walls of the compression: the top one prescribed, the lateral ones keep p.
    sim.set_global_damping(config.global_damping);
    box.set_control(BoxWall::top, WallControl::prescribed);
    box.set_prescribed_speed(BoxWall::top, tx.compression_strain_rate * h0);
    run_state.check = last;
    run_state.compressing = true;
    run_state.h0 = h0;
    run_state.prep_time = prep_time;
  }

  // 4. Compression: top wall at rate * H0 downwards, lateral walls keep p.
  const double strain_per_step = tx.compression_strain_rate * dt;
  const std::uint64_t total = steps_for(tx.final_strain / tx.compression_strain_rate, dt);
  const std::uint64_t sample_every =
      std::max<std::uint64_t>(1, steps_for(config.output.sample_strain, strain_per_step));
  // A snapshot interval of at least the sample interval is a whole number of samples, so
  // that every snapshot is taken at a sample's step (tools join the two by step).
  const double snapshot_strain = config.output.snapshot_strain;
  const std::uint64_t snapshot_every =
      snapshot_strain <= 0 ? 0
      : snapshot_strain >= config.output.sample_strain
          ? sample_every * std::max<std::uint64_t>(
                               1, static_cast<std::uint64_t>(
                                      std::llround(snapshot_strain / config.output.sample_strain)))
          : steps_for(snapshot_strain, strain_per_step);
  std::size_t next_bond_sample = run_state.next_bond_sample;
  int snapshots = static_cast<int>(xdmf_snapshots.size());

  auto strain_now = [&] { return (h0 - box.size().z()) / h0; };
  std::optional<EnergyBalance> compression_start_energy, last_energy;
  CrossingMonitor crossings(run_state.crossings);
  auto sample = [&](double strain) {
    out.append_scalar("time", sim.time() - prep_time);
    out.append_scalar("strain", strain);
    out.append_scalar("stress_axial", box.stress(BoxWall::top));
    out.append_scalar("stress_lateral", box.lateral_stress());
    out.append_scalar("solid_fraction", fiber_volume / box.volume());
    out.append_scalar("coordination", coordination(sim));
    out.append_scalar("kinetic_energy", sim.kinetic_energy());
    out.append_scalar("unbalanced_force", unbalanced_force_ratio(sim));
    std::vector<double> walls(6);
    for (int w = 0; w < 6; ++w)
      walls[w] = box.stress(static_cast<BoxWall>(w));
    out.append_row("wall_stress", walls, {6});
    const Vec3 size = box.size();
    out.append_row("box_size", {size.x(), size.y(), size.z()}, {3});
    const Eigen::Matrix3d fabric = fabric_tensor(sim);
    out.append_row("fabric", std::vector<double>(fabric.data(), fabric.data() + 9), {3, 3});
    crossings.sample(sim);
    out.append_scalar("overlap_max", crossings.overlap_ratio());
    out.append_scalar("crossing_flips", static_cast<double>(crossings.flips()));
    if (sim.tracks_energy()) {
      const EnergyBalance e = sim.energy_balance();
      if (strain == 0.0) compression_start_energy = e;
      last_energy = e;
      out.append_scalar("energy/boundary_work", e.ledger.boundary_work);
      out.append_scalar("energy/load_work", e.ledger.load_work);
      out.append_scalar("energy/contact_damping", e.ledger.contact_damping);
      out.append_scalar("energy/friction", e.ledger.friction);
      out.append_scalar("energy/bond_damping", e.ledger.bond_damping);
      out.append_scalar("energy/global_damping", e.ledger.global_damping);
      out.append_scalar("energy/kinetic", e.kinetic);
      out.append_scalar("energy/bond_elastic", e.bond_elastic);
      out.append_scalar("energy/contact_elastic", e.contact_elastic);
      out.append_scalar("energy/gravity_potential", e.gravity_potential);
    }
    out.flush();
  };
  auto snapshot = [&](double strain) {
    out.write_snapshot(snapshots, sim.elements(), sim.time() - prep_time, strain);
    const std::vector<double> points = fiber_polyline_points(sim.elements());
    const std::string g = "/snapshots/" + std::to_string(snapshots);
    out.write_dataset(g + "/fiber_points", points, {points.size() / 3, 3});
    const Vec3 lo(box.wall(BoxWall::x_min).plane.point.x(),
                  box.wall(BoxWall::y_min).plane.point.y(),
                  box.wall(BoxWall::bottom).plane.point.z());
    const Vec3 hi = lo + box.size();
    out.write_dataset(g + "/box", {lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()}, {2, 3});
    std::vector<double> corners;
    for (int c = 0; c < 8; ++c)
      corners.insert(corners.end(),
                     {c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z()});
    out.write_dataset(g + "/box_corners", corners, {8, 3});
    out.flush();
    xdmf_snapshots.push_back({snapshots, sim.time() - prep_time, strain});
    write_xdmf(xdmf_path, std::filesystem::path(summary.result_path).filename().string(),
               xdmf_snapshots, fibers, per_fiber, "/fibers/point_radius");
    ++snapshots;
  };
  auto bond_sample = [&](double strain) {
    const std::string g = "/bond_forces/" + std::to_string(next_bond_sample);
    const std::vector<double> fb = normalized_bond_forces(sim);
    out.write_dataset(g + "/axial_normalized", fb, {fb.size()});
    out.write_attribute(g, "strain", strain);
    const std::string c = "/contact_forces/" + std::to_string(next_bond_sample);
    const std::vector<double> fc = contact_normal_forces(sim);
    out.write_dataset(c + "/normal", fc, {fc.size()});
    out.write_attribute(c, "strain", strain);
    ++next_bond_sample;
  };

  // Its own progress line: steps/s and the ETA from the compression steps alone (the
  // preparation's time would skew both).
  Progress compression_progress(options.quiet);
  if (run_state.compression_steps == 0) {
    sample(0.0);
    if (snapshot_every) snapshot(0.0);
  }
  for (std::uint64_t k = run_state.compression_steps + 1; k <= total; ++k) {
    box.update_velocities(servo, dt);
    sim.step();
    const double strain = strain_now();
    if (k % sample_every == 0 || k == total) {
      stop_if_not_finite(fmt::format("at strain {:.4g}", strain));
      sample(strain);
      compression_progress.update(
          static_cast<double>(k) / total, k,
          fmt::format("compressing  strain {:.4f}  s_axial {:.4g}  s_lat {:.4g}", strain,
                      box.stress(BoxWall::top), box.lateral_stress()));
    }
    while (next_bond_sample < config.output.bond_force_strains.size() &&
           strain >= config.output.bond_force_strains[next_bond_sample] * (1.0 - 1e-9))
      bond_sample(strain);
    if (snapshot_every && k % snapshot_every == 0) snapshot(strain);
    if (k % static_cast<std::uint64_t>(config.output.thermo_interval) == 0)
      thermo("compressing", strain);
    if (k < total && checkpoint_due()) {
      run_state.compression_steps = k;
      run_state.next_bond_sample = next_bond_sample;
      run_state.crossings = crossings.state();
      checkpoint();
    }
  }
  // A bond-force strain equal to final_strain can be missed by a hair: the last step's
  // strain comes from the wall positions (whole steps of rate * H0 * dt), not from the
  // target. The parser keeps every entry <= final_strain, so what is left is taken now.
  while (next_bond_sample < config.output.bond_force_strains.size())
    bond_sample(strain_now());
  thermo("done", strain_now());
  spdlog::info("interpenetration: largest overlap {:.3g} d, {} pairs changed sides between samples",
               crossings.max_overlap_ratio(), crossings.flips());
  if (compression_start_energy && last_energy) {
    const double work = last_energy->supplied() - compression_start_energy->supplied();
    const double residual = energy_residual(*compression_start_energy, *last_energy);
    spdlog::info(
        "energy balance of the compression: walls supplied {:.4g} J, residual {:.3g} J "
        "({:.2g} % of it)",
        work, residual, work != 0.0 ? 100.0 * residual / work : 0.0);
  }
  out.write_final_state(sim.elements());
  finish("completed");
  std::filesystem::remove(checkpoint_path);  // the result is complete: nothing to continue
  compression_progress.finish(summary.steps, fmt::format("strain {:.4f}", strain_now()));
  spdlog::info("wrote {} ({}, {:.3g} element-steps/s)", summary.result_path,
               format_duration(summary.wall_seconds),
               summary.wall_seconds > 0 ? static_cast<double>(summary.steps) *
                                              sim.elements().size() / summary.wall_seconds
                                        : 0.0);
  return summary;
}

[[noreturn]] void refuse(const std::string& file, const std::string& key, const std::string& value,
                         const std::string& rule) {
  throw ConfigError(file, key, value, rule);
}

}  // namespace

RunSummary run_triaxial_experiment(const ExperimentConfig& config, const RunOptions& options) {
  return run_triaxial(config, options, nullptr);
}

RunSummary restart_triaxial_experiment(const std::string& checkpoint_path,
                                       const RunOptions& options,
                                       const std::string& expected_yaml) {
  if (!std::filesystem::is_regular_file(checkpoint_path))
    refuse(checkpoint_path, "", "", "no such checkpoint file");
  TriaxialResume r;
  ExperimentConfig config;
  {
    std::optional<h5::File> opened;
    std::string format;
    try {
      opened.emplace(h5::File::open_read(checkpoint_path));
      format = opened->read_string_attribute("/", "format");
    } catch (const h5::H5Error& e) {
      refuse(checkpoint_path, "", "", std::string("is not a fiberdem checkpoint: ") + e.what());
    }
    const h5::File& f = *opened;
    if (format != kCheckpointFormat)
      refuse(
          checkpoint_path, "format", format,
          std::string("is not ") + kCheckpointFormat + ", the checkpoint format of this fiberdem");
    r.header = read_checkpoint_header(f);
    if (r.header.version != FIBERDEM_VERSION || r.header.git_hash != FIBERDEM_GIT_HASH)
      refuse(checkpoint_path, "version", r.header.version + " (git " + r.header.git_hash + ")",
             fmt::format("was written by another build; this is fiberdem {} (git {}), and a "
                         "run continues bit for bit only on the build that started it",
                         FIBERDEM_VERSION, FIBERDEM_GIT_HASH));
    if (!expected_yaml.empty()) {
      const ConfigDifference diff = config_difference(r.header.config_yaml, expected_yaml);
      if (!diff.key.empty())
        refuse(checkpoint_path, diff.key, diff.first + " (checkpoint) vs " + diff.second,
               "the checkpoint is of another config: restart it without a config file, or "
               "run the config anew");
    }
    config = parse_experiment(r.header.config_yaml, checkpoint_path);
    if (config.experiment != ExperimentKind::triaxial)
      refuse(checkpoint_path, "experiment", "scene", "only triaxial runs are restarted");
    r.state = read_checkpoint_state(f);
    r.result = read_checkpoint_result(f);
    r.progress = read_triaxial_progress(f);
  }
  r.result_path =
      (std::filesystem::path(checkpoint_path).parent_path() / r.header.result_file).string();
  if (!std::filesystem::is_regular_file(r.result_path))
    refuse(checkpoint_path, "result", r.result_path,
           "the result file the checkpoint continues is missing");
  {
    const h5::File f = h5::File::open_read(r.result_path);
    const ConfigDifference diff =
        config_difference(r.header.config_yaml, f.read_string_attribute("/", "config"));
    if (!diff.key.empty())
      refuse(r.result_path, diff.key, diff.first + " (checkpoint) vs " + diff.second,
             "the result file is of another run than the checkpoint " + checkpoint_path);
  }
  return run_triaxial(config, options, &r);
}

}  // namespace fiberdem
