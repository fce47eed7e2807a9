// The bond force pass: every bond is evaluated once (in parallel, each writing only its
// own slot), then every element sums its two bond contributions in a fixed order
// (the bond below it, then the bond above it). The result is bit-identical on any
// number of threads and needs no atomics.
#pragma once

#include "core/element_store.h"
#include "core/time_step.h"
#include "fiber/bond_store.h"

namespace fiberdem {

/// Evaluates all bonds and adds their forces and torques to store.force / store.torque.
void compute_bonds(ElementStore& store, BondStore& bonds);

/// Elastic energy stored in all bonds at the last compute_bonds(), J.
double bond_energy(const BondStore& bonds);

/// Stability limits of the bond springs (the smallest over all bonds, per mode),
/// sqrt(m_eff/k)/(1 + 2.93 beta): stretch, shear, bending, twist and the rocking mode of
/// the shear spring acting on the lever arm l_b/2.
std::vector<TimeStepLimit> bond_time_step_limits(const ElementStore& store, const BondStore& bonds,
                                                 double damping_ratio);

}  // namespace fiberdem
