// The complete state of a running simulation between two steps, as a checkpoint keeps it,
// and its layout in an HDF5 group. Continuing from it gives the same bits as never having
// stopped: every array is kept in store order (the order sums run in), the neighbor list
// as it was built (its pairs and the axis ends of its rebuild test), and everything a
// step reads from the one before it: forces and torques (the first half kick), the walls'
// last-pass results (the servo), the bonds' axial forces, and the contact histories.
//
// Histories are kept by stable ids: element pairs by the ids of their two elements, joint
// terms by the keys of contact/joint_contacts.h, wall contacts by (element id, wall, end).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "boundary/wall.h"
#include "boundary/wall_contacts.h"
#include "contact/pair_history.h"
#include "core/element_store.h"
#include "core/energy_ledger.h"
#include "core/neighbor_list.h"
#include "core/time_step.h"
#include "fiber/bond_store.h"
#include "io/h5_file.h"

namespace fiberdem {

struct SimulationState {
  ElementStore elements;
  BondStore bonds;
  std::vector<Wall> walls;
  NeighborListState neighbors;
  std::vector<SavedStates::Record> pair_history;   ///< touching element pairs
  std::vector<SavedStates::Record> joint_history;  ///< touching joint terms
  std::vector<WallContact> wall_contacts;          ///< element = store index here
  TimeStepChoice time_step;
  double time = 0.0;
  std::uint64_t steps = 0;
  double global_damping = 0.0;  ///< 1/s
  Vec3 gravity = Vec3::Zero();  ///< m/s^2, the gravity in force (Simulation::set_gravity)
  double skin = 0.0;            ///< m
  std::uint64_t reorder_interval = 0, last_reorder = 0, reorders = 0;
  bool track_energy = false;  ///< the energy ledger is kept (Simulation::track_energy)
  EnergyLedger energy;        ///< its totals
};

/// Writes the state under `group` (e.g. "/simulation").
void write_simulation_state(h5::File& file, const std::string& group, const SimulationState& s);
/// Reads what write_simulation_state wrote. Throws h5::H5Error when a dataset is missing or
/// its size does not fit the rest.
SimulationState read_simulation_state(const h5::File& file, const std::string& group);

}  // namespace fiberdem
