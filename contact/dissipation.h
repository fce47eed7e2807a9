// Energy that contacts take out of the bodies' motion (docs/physics.md, "Energy balance").
#pragma once

namespace fiberdem {

/// Energy dissipated by contacts, J.
struct Dissipation {
  double damping = 0.0;   ///< normal and tangential damping
  double friction = 0.0;  ///< Coulomb slip
  Dissipation& operator+=(const Dissipation& o) {
    damping += o.damping;
    friction += o.friction;
    return *this;
  }
};

}  // namespace fiberdem
