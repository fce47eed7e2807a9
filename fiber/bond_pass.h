// The bond force pass: every element sums its two bond contributions in a fixed order
// (the bond below it, then the bond above it), each bond evaluated once as the walk over
// a thread's range of elements reaches it. The result is bit-identical on any number of
// threads and needs no atomics. Only the axial force of each bond is kept (it is written
// to the result file); anything else of a bond is evaluated again when asked for.
#pragma once

#include "core/element_store.h"
#include "core/time_step.h"
#include "fiber/bond_store.h"

namespace fiberdem {

/// Evaluates all bonds and adds their forces and torques to store.force / store.torque.
void compute_bonds(ElementStore& store, BondStore& bonds);

/// Bond b (joining elements b and b+1, b.active[b] = 1) evaluated on the store's present
/// state: bit for bit what compute_bonds() used if the store has not moved since.
BondResult bond_result(const ElementStore& store, const BondStore& bonds, std::size_t b);

/// Elastic energy stored in all bonds in the store's present configuration, J.
double bond_energy(const ElementStore& store, const BondStore& bonds);
/// Damping power of all bonds in the last compute_bonds(), W, in bond order (0 unless
/// bonds.damping_power is sized).
double bond_damping_power(const BondStore& bonds);

/// Stability limits of the bond springs (the smallest over all bonds, per mode),
/// sqrt(m_eff/k)/(1 + 2.93 beta): stretch, shear, bending, twist and the rocking mode of
/// the shear spring acting on the lever arm l_b/2.
std::vector<TimeStepLimit> bond_time_step_limits(const ElementStore& store, const BondStore& bonds,
                                                 double damping_ratio);

}  // namespace fiberdem
