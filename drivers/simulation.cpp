#include "drivers/simulation.h"

#include <algorithm>
#include <cmath>

#include "core/integrator.h"
#include "core/parallel.h"
#include "core/reorder.h"
#include "fiber/bond_pass.h"
#include "fiber/fiber_builder.h"
#include "io/config_error.h"

namespace fiberdem {

namespace {

template <class T>
void permute_in_place(std::vector<T>& values, const std::vector<std::uint32_t>& order) {
  std::vector<T> scratch;
  permute(values, order, scratch);
}

// Places the fibers of a scene into the store and returns the rest flag of each fiber.
std::vector<std::uint8_t> build_scene_fibers(const ExperimentConfig& c, ElementStore& s) {
  std::vector<std::uint8_t> rest_straight;
  for (std::size_t k = 0; k < c.scene.fibers.size(); ++k) {
    const SceneFiber& sf = c.scene.fibers[k];
    const std::size_t fiber =
        sf.nodes.empty()
            ? add_straight_fiber(
                  s, *sf.start, *sf.end, sf.diameter,
                  sf.elements > 0 ? sf.elements
                                  : auto_element_count((*sf.end - *sf.start).norm() / sf.diameter),
                  c.material.density)
            : add_polyline_fiber(s, sf.nodes, sf.diameter, c.material.density);
    rest_straight.push_back(sf.rest_straight ? 1 : 0);
    const std::size_t first = s.first[fiber], last = s.first[fiber + 1];
    // Initial motion: rigid translation plus rigid rotation about the centre of mass.
    Vec3 centre = Vec3::Zero();
    double mass = 0.0;
    for (std::size_t i = first; i < last; ++i) {
      centre += s.mass[i] * s.position[i];
      mass += s.mass[i];
    }
    centre /= mass;
    for (std::size_t i = first; i < last; ++i) {
      s.velocity[i] = sf.velocity + sf.angular_velocity.cross(s.position[i] - centre);
      s.angular_velocity[i] = sf.angular_velocity;
    }
    for (int e : sf.fixed) {
      s.fixed[first + e] = 1;
      s.velocity[first + e].setZero();
      s.angular_velocity[first + e].setZero();
    }
    if (!sf.forces.empty() || !sf.torques.empty()) s.enable_external_loads();
    for (const SceneLoad& l : sf.forces)
      s.external_force[first + l.element] += l.value;
    for (const SceneLoad& l : sf.torques)
      s.external_torque[first + l.element] += l.value;
  }
  return rest_straight;
}

// The largest speed a contact may see, for the Hertz contact-duration limit: the
// configured value, or the fastest initial element or wall speed and the free-fall
// speed across the scene, with a floor of 0.1 m/s.
double expected_impact_speed(const ExperimentConfig& c, const ElementStore& s,
                             const std::vector<Wall>& walls) {
  if (c.numerics.impact_speed) return *c.numerics.impact_speed;
  double v = 0.1;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double reach = s.half_length[i] + s.radius[i];
    v = std::max(v, s.velocity[i].norm() + s.angular_velocity[i].norm() * reach);
    lo = lo.cwiseMin(s.position[i]);
    hi = hi.cwiseMax(s.position[i]);
  }
  for (const SceneWall& w : c.scene.walls)
    v = std::max(v, w.velocity.norm());
  for (const Wall& w : walls)
    v = std::max(v, w.velocity.norm());
  if (s.size() > 0) v = std::max(v, std::sqrt(2.0 * c.gravity.norm() * (hi - lo).norm()));
  return v;
}

TimeStepChoice select_time_step(const ExperimentConfig& c, const ElementStore& s,
                                const BondStore& b, const std::vector<Wall>& walls) {
  std::vector<TimeStepLimit> limits = bond_time_step_limits(s, b, c.material.bond_damping);
  for (TimeStepLimit& l : limits)
    l.safety = c.numerics.bond_time_step_safety;
  const MaterialConfig& m = c.material;
  const double shear_modulus = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  double r_min = 1e300, m_min = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i) {
    r_min = std::min(r_min, s.radius[i]);
    m_min = std::min(m_min, s.mass[i]);
  }
  if (s.size() > 0) {
    const double safety = c.numerics.time_step_safety;
    limits.push_back(
        {"Rayleigh", rayleigh_time(r_min, m.density, shear_modulus, m.poisson_ratio), safety});
    const double e_eff = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
    limits.push_back({"Hertz contact duration",
                      hertz_contact_duration(0.5 * m_min, 0.5 * r_min, e_eff,
                                             expected_impact_speed(c, s, walls)),
                      safety});
  }
  TimeStepChoice choice = choose_time_step(limits);
  if (!c.numerics.time_step && c.output.sample_time) {
    // Shrink the automatic step to a whole fraction of the sampling interval, so samples
    // fall exactly on multiples of sample_time (the step only ever gets smaller).
    const double sample = *c.output.sample_time;
    choice.time_step = sample / std::ceil(sample / choice.time_step * (1.0 - 1e-12));
  }
  if (c.numerics.time_step) {
    const double dt = *c.numerics.time_step;
    if (dt > choice.stability_limit && !c.numerics.force_time_step)
      throw ConfigError(c.source_file, "numerics.time_step", std::to_string(dt),
                        "is above the stability limit " + std::to_string(choice.stability_limit) +
                            " s set by " + choice.set_by +
                            " (use a smaller value, 'auto', or --force to run anyway)");
    choice.time_step = dt;
    choice.set_by = "user";
  }
  return choice;
}

}  // namespace

double default_neighbor_skin(const ElementStore& s) {
  double r_min = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    r_min = i == 0 ? s.radius[i] : std::min(r_min, s.radius[i]);
  return 0.5 * r_min;
}

std::uint64_t steps_for(double duration, double dt) {
  if (!(duration > 0.0)) return 0;
  // Round to the nearest whole step, but never round a positive duration down to zero.
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(duration / dt)));
}

SimulationSetup scene_setup(const ExperimentConfig& c) {
  SimulationSetup setup;
  setup.rest_straight = build_scene_fibers(c, setup.elements);
  for (const SceneWall& w : c.scene.walls)
    setup.walls.push_back(Wall{{w.point, w.normal}, w.velocity});
  return setup;
}

Simulation::Simulation(const ExperimentConfig& config) : Simulation(config, scene_setup(config)) {}

Simulation::Simulation(const ExperimentConfig& config, SimulationSetup setup)
    : config_(config),
      elements_(std::move(setup.elements)),
      walls_(std::move(setup.walls)),
      gravity_(config.gravity) {
  const MaterialConfig& m = config_.material;
  bonds_ = make_bonds(elements_, {m.youngs_modulus, m.poisson_ratio, m.bond_damping},
                      setup.rest_straight);
  make_contact_models();
  skin_ = config_.numerics.neighbor_skin ? *config_.numerics.neighbor_skin
                                         : default_neighbor_skin(elements_);
  global_damping_ = config_.global_damping;
  wall_contacts_.reset(elements_.size(), walls_.size());
  time_step_ = select_time_step(config_, elements_, bonds_, walls_);
  if (config_.output.energy_balance) track_energy(true);
  compute_forces();
}

Simulation::Simulation(const ExperimentConfig& config, SimulationState state)
    : config_(config),
      elements_(std::move(state.elements)),
      bonds_(std::move(state.bonds)),
      walls_(std::move(state.walls)),
      skin_(state.skin),
      global_damping_(state.global_damping),
      gravity_(state.gravity),
      time_step_(std::move(state.time_step)),
      time_(state.time),
      steps_(state.steps),
      reorder_interval_(state.reorder_interval),
      last_reorder_(state.last_reorder),
      reorders_(state.reorders) {
  make_contact_models();
  neighbors_.restore(elements_, state.neighbors);
  contacts_.restore_history(elements_, neighbors_, std::move(state.pair_history),
                            std::move(state.joint_history));
  wall_contacts_.restore(elements_.size(), walls_.size(), std::move(state.wall_contacts));
  if (state.track_energy) track_energy(true);
  ledger_ = state.energy;
}

SimulationState Simulation::state() const {
  SimulationState s;
  s.elements = elements_;
  s.bonds = bonds_;
  s.walls = walls_;
  s.neighbors = neighbors_.saved_state();
  s.pair_history = contacts_.pair_records(elements_, neighbors_);
  s.joint_history = contacts_.joint_records(elements_);
  s.wall_contacts = wall_contacts_.contacts();
  s.time_step = time_step_;
  s.time = time_;
  s.steps = steps_;
  s.global_damping = global_damping_;
  s.gravity = gravity_;
  s.skin = skin_;
  s.reorder_interval = reorder_interval_;
  s.last_reorder = last_reorder_;
  s.reorders = reorders_;
  s.track_energy = tracking_energy_;
  s.energy = ledger_;
  return s;
}

void Simulation::make_contact_models() {
  const MaterialConfig& m = config_.material;
  element_model_ = FiberContactModel(
      same_material(m.youngs_modulus, m.poisson_ratio, m.restitution, config_.contact.friction));
  const FiberContactModel frictional(against_rigid_wall(
      m.youngs_modulus, m.poisson_ratio, m.restitution, config_.contact.wall_friction));
  const FiberContactModel frictionless(
      against_rigid_wall(m.youngs_modulus, m.poisson_ratio, m.restitution, 0.0));
  // A platen is a wall normal to z, the compression axis (walls do not turn, so the choice
  // made here holds for the whole run).
  wall_models_.clear();
  for (const Wall& w : walls_) {
    const bool platen = w.plane.normal.x() == 0.0 && w.plane.normal.y() == 0.0;
    const bool rough = config_.contact.wall_friction_walls == WallFrictionWalls::all || platen;
    wall_models_.push_back(rough ? frictional : frictionless);
  }
}

void Simulation::reorder_fibers() {
  const std::vector<std::uint32_t> order = fiber_morton_order(elements_);
  permute_elements(elements_, order);
  // Bonds are indexed by their lower element and whole fibers moved, so the same order
  // applies (the unused entry of each fiber's last element stays last in its fiber).
  permute_in_place(bonds_.active, order);
  permute_in_place(bonds_.param_index, order);
  permute_in_place(bonds_.rest_rotation, order);
  permute_in_place(bonds_.axial_force, order);
  wall_contacts_.permute(order);
  // Pair history was saved by stable ids (compute_forces); the rebuild that follows maps
  // it onto the new list.
  neighbors_.invalidate();
  last_reorder_ = steps_;
  ++reorders_;
}

void Simulation::compute_forces() {
  Clock::time_point t = Clock::now();
  const bool rebuild = neighbors_.needs_rebuild(elements_) || neighbors_.skin() != skin_;
  t = lap(t, times_.broad_phase);
  elements_.clear_forces();
  add_body_forces(elements_, gravity_, global_damping_);
  lap(t, times_.body);
  add_interaction_forces(rebuild);
}

void Simulation::add_interaction_forces(bool rebuild) {
  Clock::time_point t = Clock::now();
  // The list is rebuilt when some element has moved half the skin; the contact history is
  // saved by stable ids first, while the old list still describes the store (the
  // reordering below moves the elements the old slots point at, forces included).
  if (rebuild) contacts_.save_history(elements_, neighbors_);
  t = lap(t, times_.broad_phase);
  if (rebuild && reorder_interval_ > 0 && steps_ - last_reorder_ >= reorder_interval_) {
    reorder_fibers();
    t = lap(t, times_.reorder);
  }
  compute_bonds(elements_, bonds_);
  t = lap(t, times_.bonds);
  if (rebuild) {
    neighbors_.build(elements_, skin_);
    contacts_.on_rebuild(elements_, neighbors_);
    ++times_.rebuilds;
  }
  t = lap(t, times_.broad_phase);
  contacts_.compute(elements_, neighbors_, element_model_, time_step_.time_step);
  t = lap(t, times_.contacts);
  wall_contacts_.compute(elements_, walls_, std::span<const FiberContactModel>(wall_models_),
                         time_step_.time_step);
  lap(t, times_.walls);
}

void Simulation::step() {
  const double dt = time_step_.time_step;
  Clock::time_point t = Clock::now();
  // The first kick, the drift, the cleared forces with the body loads, and the rebuild
  // test, element by element in one loop (one parallel region): each reads and writes
  // element i only (core/integrator.h), and the body loads and the rebuild test see the
  // drifted state, as they would in separate loops.
  ElementStore& s = elements_;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  const bool listed = !neighbors_.rebuild_required(s) && neighbors_.skin() == skin_;
  const Vec3 gravity = gravity_;
  const double gamma = global_damping_;
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(|| : moved) if (parallel_worth(n))
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    kick_element(s, i, 0.5 * dt);
    drift_element(s, i, dt);
    s.force[i].setZero();
    s.torque[i].setZero();
    add_body_forces_element(s, i, gravity, gamma);
    if (listed && neighbors_.end_moved(s, static_cast<std::size_t>(i))) moved = true;
  }
  const double wall_power_before = tracking_energy_ ? wall_power() : 0.0;
  move_walls(walls_, dt);
  lap(t, times_.integration);
  add_interaction_forces(!listed || moved);
  if (tracking_energy_) account_energy(dt, wall_power_before);
  t = Clock::now();
  kick(elements_, 0.5 * dt);
  lap(t, times_.integration);
  ++steps_;
  ++times_.steps;
  time_ = static_cast<double>(steps_) * dt;  // no accumulated round-off in the clock
}

void Simulation::advance(double duration) {
  const std::uint64_t n = steps_for(duration, time_step_.time_step);
  for (std::uint64_t k = 0; k < n; ++k)
    step();
}

double Simulation::kinetic_energy() const {
  return fiberdem::kinetic_energy(elements_);
}

double Simulation::bond_energy() const {
  return fiberdem::bond_energy(elements_, bonds_);
}

void Simulation::track_energy(bool on) {
  tracking_energy_ = on;
  contacts_.track_energy(on);
  bonds_.damping_power.assign(on ? bonds_.size() : 0, 0.0);
}

double Simulation::wall_power() const {
  // Wall::force is the force of the elements on the wall; the wall's on them is its negative.
  double p = 0.0;
  for (const Wall& w : walls_)
    p -= w.force.dot(w.velocity);
  return p;
}

void Simulation::account_energy(double dt, double wall_power_before) {
  // Forces of a step are evaluated at the new positions with the half-kicked velocities:
  // the dissipation rates are midpoint values over the step, and the walls' work is the
  // trapezoid of their power at the two force passes (the wall velocity is constant within
  // a step).
  ledger_.boundary_work += 0.5 * dt * (wall_power_before + wall_power());
  Dissipation d = contacts_.dissipated();
  d += wall_contacts_.dissipated();
  ledger_.contact_damping += d.damping;
  ledger_.friction += d.friction;
  ledger_.bond_damping += dt * bond_damping_power(bonds_);
  const ElementStore& s = elements_;
  const bool loads = s.has_external_loads();
  if (global_damping_ == 0.0 && !loads) return;
  double damping = 0.0, work = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.fixed[i]) continue;
    if (global_damping_ != 0.0)
      damping += global_damping_ * (s.mass[i] * s.velocity[i].squaredNorm() +
                                    s.angular_velocity[i].dot(spin_momentum(s, i)));
    if (loads)
      work +=
          s.external_force[i].dot(s.velocity[i]) + s.external_torque[i].dot(s.angular_velocity[i]);
  }
  ledger_.global_damping += dt * damping;
  ledger_.load_work += dt * work;
}

EnergyBalance Simulation::energy_balance() const {
  EnergyBalance b;
  b.ledger = ledger_;
  b.kinetic = kinetic_energy();
  b.bond_elastic = bond_energy();
  b.contact_elastic = contacts_.elastic_energy(elements_, neighbors_, element_model_) +
                      wall_contacts_.elastic_energy(
                          elements_, walls_, std::span<const FiberContactModel>(wall_models_));
  b.gravity_potential = gravity_energy();
  return b;
}

double Simulation::gravity_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < elements_.size(); ++i)
    e -= elements_.mass[i] * gravity_.dot(elements_.position[i]);
  return e;
}

}  // namespace fiberdem
