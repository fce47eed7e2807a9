// What a normal (elastic) law hands to the damping and tangential laws.
#pragma once

namespace fiberdem {

struct NormalForce {
  double force = 0.0;             ///< elastic normal force F_n >= 0, N (repulsive)
  double stiffness = 0.0;         ///< S_n = dF_n/d(delta) of the active branch, N/m
  double contact_radius = 0.0;    ///< a, m: sqrt(R* delta) (Hertz); 3 F_n/(4 E* delta) in general
  double effective_radius = 0.0;  ///< R* = a^2/delta, m: the Hertz radius giving this force
  bool line_contact = false;      ///< true when the line-contact branch is active
};

}  // namespace fiberdem
