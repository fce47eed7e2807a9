// A running simulation: the element store, the bonds, the contacts and the walls, built
// from an ExperimentConfig and advanced by the step loop of physics.md section 4:
//   kick(dt/2) -> drift(dt), walls move -> neighbor list (rebuilt when needed)
//   -> forces (body loads, bonds, element contacts, wall contacts) -> kick(dt/2)
// Element indexing: the fibers of a scene in the order they are listed; element e of
// scene fiber k is store index elements().first[k] + e.
#pragma once

#include <cstdint>
#include <memory>

#include "boundary/wall.h"
#include "boundary/wall_contacts.h"
#include "contact/contact_model.h"
#include "contact/contact_pass.h"
#include "core/element_store.h"
#include "core/neighbor_list.h"
#include "core/time_step.h"
#include "fiber/bond_store.h"
#include "io/config.h"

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

class Simulation {
 public:
  /// Builds the scene of a scene experiment and chooses the time step. Throws ConfigError
  /// when the time step is above the stability limit and numerics.force_time_step is off.
  explicit Simulation(const ExperimentConfig& config);
  /// Starts from a prepared set-up (e.g. a generated packing in a triaxial box).
  Simulation(const ExperimentConfig& config, SimulationSetup setup);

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

  /// Kinetic energy now, J.
  double kinetic_energy() const;
  /// Elastic energy of the bonds at the last force evaluation, J.
  double bond_energy() const;
  /// Work done so far by the constant external forces/torques and gravity is not tracked;
  /// potential energy of gravity, -sum m g.x, J.
  double gravity_energy() const;

 private:
  void compute_forces();

  ExperimentConfig config_;
  ElementStore elements_;
  BondStore bonds_;
  std::vector<Wall> walls_;
  NeighborList neighbors_;
  ContactPass contacts_;
  WallContacts wall_contacts_;
  FiberContactModel element_model_, wall_model_;
  double skin_ = 0.0;
  double global_damping_ = 0.0;
  TimeStepChoice time_step_;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
};

/// Verlet skin used by default: half the smallest element radius, m.
double default_neighbor_skin(const ElementStore& store);

/// Steps needed to cover `duration` with time step dt (at least 1 for duration > 0).
std::uint64_t steps_for(double duration, double dt);

}  // namespace fiberdem
