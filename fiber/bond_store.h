// Per-bond constants and per-step results. Bond b joins elements b and b+1 of one fiber,
// so bonds are indexed by their lower element: entries of the last element of each fiber
// are unused (active = 0). This keeps fibers free of a bond list and lets a reordering of
// whole fibers permute bonds with the same permutation as elements.
#pragma once

#include <cstdint>
#include <vector>

#include "core/element_store.h"
#include "fiber/bond_law.h"

namespace fiberdem {

struct BondStore {
  std::vector<std::uint8_t> active;  ///< 1 where element b bonds to b+1
  /// Constants of bond b: param_table[param_index[b]]. Bonds between equal elements share
  /// one entry (a packing of equal fibers has one), 4 bytes a bond instead of 72.
  std::vector<std::uint32_t> param_index;
  std::vector<BondParams> param_table;
  std::vector<Quat> rest_rotation;  ///< q0 = q_b^-1 q_{b+1} in the rest state
  /// Axial force f_b of the last bond pass, N, positive in tension (the result file's
  /// bond forces; it has the damping of that step's velocities, so it is kept, 8 bytes a
  /// bond, while forces, torques and energy are evaluated again when asked for:
  /// bond_pass.h's bond_result()).
  std::vector<double> axial_force;
  /// Damping power of each active bond in the last bond pass, W; empty unless the energy
  /// is tracked (Simulation::track_energy). Entries of inactive bonds are never read.
  std::vector<double> damping_power;

  std::size_t size() const { return active.size(); }
  const BondParams& params(std::size_t b) const { return param_table[param_index[b]]; }
  std::size_t bond_count() const;
  /// Bytes held (capacities), for the memory audit.
  std::size_t memory_bytes() const;
};

/// Bonds of every fiber of the store, with the rest state taken from the current one:
/// rest_straight[f] = 1 makes fiber f stress-free when straight (q0 = identity,
/// l_b = h_i + h_j), 0 makes its present shape stress-free (q0 = q_i^-1 q_j,
/// l_b = |x_j - x_i|). An empty rest_straight means straight for every fiber.
BondStore make_bonds(const ElementStore& store, const BondMaterial& material,
                     const std::vector<std::uint8_t>& rest_straight = {});

}  // namespace fiberdem
