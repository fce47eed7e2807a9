// A running simulation: the element store, the bonds, the contacts and the walls, built
// from an ExperimentConfig and advanced by the step loop of docs/physics.md, "Time integration":
//   kick(dt/2) -> drift(dt), walls move -> neighbor list (rebuilt when needed)
//   -> forces (body loads, bonds, element contacts, wall contacts) -> kick(dt/2)
// The first kick, the drift, the body loads and the rebuild test run in one loop over the
// elements, since each touches one element only.
// Element indexing: the fibers of a scene in the order they are listed; element e of
// scene fiber k is store index elements().first[k] + e.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>

#include "boundary/wall.h"
#include "boundary/wall_contacts.h"
#include "contact/contact_model.h"
#include "contact/contact_pass.h"
#include "core/element_store.h"
#include "core/energy_ledger.h"
#include "core/neighbor_list.h"
#include "core/time_step.h"
#include "fiber/bond_store.h"
#include "io/config.h"
#include "io/simulation_state.h"

namespace fiberdem {

/// What a simulation starts from: the elements, the rest shape of each fiber's bonds and
/// the walls.
struct SimulationSetup {
  ElementStore elements;
  std::vector<std::uint8_t> rest_straight;  ///< per fiber; empty = all straight
  std::vector<Wall> walls;
};

/// The set-up of a scene experiment: its fibers (fixed elements, loads, initial motion)
/// and walls.
SimulationSetup scene_setup(const ExperimentConfig& config);

/// Wall-clock seconds spent in each part of the step loop since the last reset (cheap:
/// a steady_clock read between parts, ~7 per step). For benchmarks and run provenance only:
/// no result depends on them.
struct PhaseTimes {
  /// kick, drift, kick and wall motion; in step() also the clearing of forces, the body
  /// loads and the rebuild test, which share the drift's loop
  double integration = 0.0;
  double body = 0.0;           ///< clearing forces, body loads and damping at set-up
  double bonds = 0.0;          ///< bond pass
  double broad_phase = 0.0;    ///< neighbor-list check, rebuilds and the history remap
  double contacts = 0.0;       ///< element-element contact pass
  double walls = 0.0;          ///< element-wall contact pass
  double reorder = 0.0;        ///< spatial reordering of the fibers
  std::uint64_t steps = 0;     ///< steps timed
  std::uint64_t rebuilds = 0;  ///< neighbor-list builds during them
  double total() const {
    return integration + body + bonds + broad_phase + contacts + walls + reorder;
  }
};

class Simulation {
 public:
  /// Builds the scene of a scene experiment and chooses the time step. Throws ConfigError
  /// when the time step is above the stability limit and numerics.force_time_step is off.
  explicit Simulation(const ExperimentConfig& config);
  /// Starts from a prepared set-up (e.g. a generated packing in a triaxial box).
  Simulation(const ExperimentConfig& config, SimulationSetup setup);
  /// Continues from a saved state (a checkpoint): the next step() is the one the run that
  /// saved it would have taken, bit for bit, on any number of threads.
  Simulation(const ExperimentConfig& config, SimulationState state);

  /// The complete state between two steps (io/simulation_state.h).
  SimulationState state() const;

  /// One time step of length time_step().
  void step();
  /// Steps until time() has advanced by `duration` (rounded to whole steps).
  void advance(double duration);

  double time() const { return time_; }
  std::uint64_t steps_done() const { return steps_; }
  double time_step() const { return time_step_.time_step; }
  const TimeStepChoice& time_step_choice() const { return time_step_; }

  ElementStore& elements() { return elements_; }
  const ElementStore& elements() const { return elements_; }
  BondStore& bonds() { return bonds_; }
  const BondStore& bonds() const { return bonds_; }
  const ExperimentConfig& config() const { return config_; }
  std::vector<Wall>& walls() { return walls_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const ContactPass& contacts() const { return contacts_; }
  const WallContacts& wall_contacts() const { return wall_contacts_; }
  /// Verlet skin of the neighbor list, m.
  double neighbor_skin() const { return skin_; }
  /// Global viscous damping now in force, 1/s (changes take effect at the next step).
  double global_damping() const { return global_damping_; }
  void set_global_damping(double gamma) { global_damping_ = gamma; }
  /// Gravitational acceleration now in force, m/s^2: the config's at first (changes take
  /// effect at the next step; a triaxial deposition turns it on for its phase only).
  const Vec3& gravity() const { return gravity_; }
  void set_gravity(const Vec3& g) { gravity_ = g; }

  /// Reorders whole fibers along a Morton curve of their centroids (core/reorder.h) every
  /// `steps` steps, at the first neighbor-list rebuild due after that many (0 = never,
  /// the default). Store indices change; elements().id stays with each element, and
  /// bonds, wall-contact and pair-contact histories follow.
  void set_reorder_interval(std::uint64_t steps) { reorder_interval_ = steps; }
  /// Reorders now (see above) and makes the neighbor list rebuild at the next force pass.
  void reorder_fibers();
  std::uint64_t reorders() const { return reorders_; }

  /// Time spent per phase since construction or the last reset_phase_times().
  const PhaseTimes& phase_times() const { return times_; }
  void reset_phase_times() { times_ = PhaseTimes{}; }

  /// Kinetic energy now, J.
  double kinetic_energy() const;
  /// Elastic energy of the bonds in the present configuration (that of the last force
  /// evaluation: the positions do not move after it within a step), J.
  double bond_energy() const;
  /// Potential energy of the gravity now in force, -sum m g.x, J.
  double gravity_energy() const;

  /// Energy bookkeeping (docs/physics.md, "Energy balance"; output.energy_balance turns it
  /// on from the start). While on, every step adds to energy_ledger() what the walls and
  /// loads supplied and what damping and friction dissipated. It costs two doubles per
  /// listed contact slot and a serial sum over the touching ones each step. Turning it on
  /// keeps the ledger's totals; the first step after counts from then on.
  void track_energy(bool on);
  bool tracks_energy() const { return tracking_energy_; }
  const EnergyLedger& energy_ledger() const { return ledger_; }
  /// The ledger with the energies stored now (contact energies evaluated again: a pass
  /// over the touching contacts, for samples, not for every step).
  EnergyBalance energy_balance() const;

 private:
  void make_contact_models();
  /// All forces on the present state (at set-up): the body loads, then
  /// add_interaction_forces().
  void compute_forces();
  /// Adds the bonds', contacts' and walls' forces, after rebuilding the neighbor list (and
  /// reordering, when due) if `rebuild`.
  void add_interaction_forces(bool rebuild);
  /// Power the walls deliver to the elements through the forces of the last wall pass, W.
  double wall_power() const;
  /// Adds one step's supply and dissipation to the ledger (after compute_forces()).
  void account_energy(double dt, double wall_power_before);
  using Clock = std::chrono::steady_clock;
  /// Adds the time since `since` to `slot` and returns now.
  static Clock::time_point lap(Clock::time_point since, double& slot) {
    const Clock::time_point now = Clock::now();
    slot += std::chrono::duration<double>(now - since).count();
    return now;
  }

  ExperimentConfig config_;
  ElementStore elements_;
  BondStore bonds_;
  std::vector<Wall> walls_;
  NeighborList neighbors_;
  ContactPass contacts_;
  WallContacts wall_contacts_;
  FiberContactModel element_model_;
  /// The contact model of each wall (contact.wall_friction_walls says which are frictional).
  std::vector<FiberContactModel> wall_models_;
  double skin_ = 0.0;
  double global_damping_ = 0.0;
  Vec3 gravity_ = Vec3::Zero();
  TimeStepChoice time_step_;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  PhaseTimes times_;
  std::uint64_t reorder_interval_ = 0, last_reorder_ = 0, reorders_ = 0;
  bool tracking_energy_ = false;
  EnergyLedger ledger_;
};

/// Verlet skin used by default: half the smallest element radius, m.
double default_neighbor_skin(const ElementStore& store);

/// Steps needed to cover `duration` with time step dt (at least 1 for duration > 0).
std::uint64_t steps_for(double duration, double dt);

}  // namespace fiberdem
