// The material constants of one kind of contact (element-element or element-wall),
// in SI units. io/ builds these from the config; the laws derive their own constants
// (E*, G*, damping ratio) from them once, in their Params constructors.
#pragma once

#include <limits>

namespace fiberdem {

struct ContactMaterialPair {
  double youngs_modulus_i = 0.0;  ///< E of body i, Pa (> 0)
  double poisson_ratio_i = 0.0;   ///< nu of body i, in (-1, 0.5)
  double youngs_modulus_j = 0.0;  ///< E of body j, Pa; +infinity = rigid (a wall)
  double poisson_ratio_j = 0.0;   ///< nu of body j
  double restitution = 1.0;       ///< normal coefficient of restitution e, in (0, 1]
  double friction = 0.0;          ///< Coulomb coefficient mu, >= 0
};

/// Two bodies of the same material.
inline ContactMaterialPair same_material(double youngs_modulus, double poisson_ratio,
                                         double restitution, double friction) {
  return {youngs_modulus, poisson_ratio, youngs_modulus, poisson_ratio, restitution, friction};
}

/// A body against a rigid wall (the wall's compliance terms vanish).
inline ContactMaterialPair against_rigid_wall(double youngs_modulus, double poisson_ratio,
                                              double restitution, double friction) {
  return {youngs_modulus, poisson_ratio, std::numeric_limits<double>::infinity(), 0.0,
          restitution,    friction};
}

}  // namespace fiberdem
