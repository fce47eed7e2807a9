// What a checkpoint of the triaxial test adds to the simulation's state (group /triaxial
// of the checkpoint file): the phase and its counters, the box's controls and servo
// integrals, and the quantities fixed at the start that a restart must not compute again
// (sums over the store depend on its order, which reorderings have changed since).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "boundary/triaxial_box.h"
#include "drivers/crossing_monitor.h"
#include "drivers/triaxial_deposition.h"
#include "drivers/triaxial_experiment.h"
#include "io/h5_file.h"
#include "io/xdmf_writer.h"

namespace fiberdem {

struct TriaxialProgress {
  // Fixed at the start.
  double box_side = 0.0;         ///< m
  double servo_max_speed = 0.0;  ///< m/s
  double fiber_volume = 0.0;     ///< m^3
  double element_mass = 0.0;     ///< kg
  // The phase.
  bool depositing = false;     ///< in the deposition (triaxial.preparation: deposition)
  DepositionCheck deposition;  ///< the last deposition check (its counters)
  bool compressing = false;
  PreparationCheck check;               ///< the last preparation check (its counters)
  double h0 = 0.0;                      ///< m, height at the end of preparation
  double prep_time = 0.0;               ///< s, simulated time at the end of preparation
  std::uint64_t compression_steps = 0;  ///< steps of compression done
  std::uint64_t next_bond_sample = 0;   ///< bond-force samples written
  std::vector<XdmfSnapshot> snapshots;  ///< snapshots written
  CrossingMonitor::State crossings;     ///< the interpenetration monitor's count
  // The box.
  std::array<int, 6> control{};  ///< WallControl of each BoxWall
  std::array<double, 6> prescribed{}, integral{};
};

/// The box's controls, prescribed speeds and servo integrals into `p`, or back into `box`.
void save_box(const TriaxialBox& box, TriaxialProgress& p);
void restore_box(const TriaxialProgress& p, TriaxialBox& box);

void write_triaxial_progress(h5::File& file, const TriaxialProgress& p);
/// Throws h5::H5Error when the group is missing or incomplete.
TriaxialProgress read_triaxial_progress(const h5::File& file);

}  // namespace fiberdem
