// The energy balance of a run (docs/physics.md, "Energy balance"): what the boundaries and
// loads supplied and what damping and friction took, summed step by step, and the
// energies stored at one instant. Between two instants
//     supplied = change of stored + dissipated
// holds up to the integration error and what the contact laws' configuration-dependent
// stiffness leaves over; energy_residual() measures the difference.
#pragma once

namespace fiberdem {

/// Running totals since the tracking started, J.
struct EnergyLedger {
  double boundary_work = 0.0;    ///< work the moving walls did on the elements
  double load_work = 0.0;        ///< work of the constant external forces and torques
  double contact_damping = 0.0;  ///< normal and tangential damping, element and wall contacts
  double friction = 0.0;         ///< Coulomb slip, element and wall contacts
  double bond_damping = 0.0;     ///< the four bond dampers
  double global_damping = 0.0;   ///< the global viscous damping (preparation)
  bool operator==(const EnergyLedger&) const = default;
};

/// The ledger and the energies stored at one instant, J.
struct EnergyBalance {
  EnergyLedger ledger;
  double kinetic = 0.0;            ///< translational and rotational
  double bond_elastic = 0.0;       ///< the four bond springs
  double contact_elastic = 0.0;    ///< normal potentials and tangential springs of all contacts
  double gravity_potential = 0.0;  ///< -sum m g.x

  double supplied() const { return ledger.boundary_work + ledger.load_work; }
  double stored() const { return kinetic + bond_elastic + contact_elastic + gravity_potential; }
  double dissipated() const {
    return ledger.contact_damping + ledger.friction + ledger.bond_damping + ledger.global_damping;
  }
};

/// Supplied minus (change of stored + dissipated) between `from` and `to`, J: zero for an
/// exact balance.
inline double energy_residual(const EnergyBalance& from, const EnergyBalance& to) {
  return (to.supplied() - from.supplied()) -
         ((to.stored() - from.stored()) + (to.dissipated() - from.dissipated()));
}

}  // namespace fiberdem
