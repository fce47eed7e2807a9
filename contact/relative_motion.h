// Relative velocity of the two bodies at the contact point, split along the normal.
//
//   v_rel = (v_j + w_j x lever_j) - (v_i + w_i x lever_i)      (j relative to i)
//   v_n   = v_rel . n       (< 0 while the bodies approach, n from i towards j)
//   v_t   = v_rel - v_n n   (in the tangent plane)
// For a wall as body j, pass the wall's velocity and zero angular velocity.
#pragma once

#include "contact/contact_geometry.h"
#include "core/vec.h"

namespace fiberdem {

struct RelativeMotion {
  Vec3 velocity = Vec3::Zero();             ///< v_rel, m/s
  double normal_velocity = 0.0;             ///< v_n, m/s, negative when approaching
  Vec3 tangential_velocity = Vec3::Zero();  ///< v_t, m/s
};

/// Always inlined (as the laws): out of line, the geometry and velocities it reads must be
/// in memory, and the contact kernels keep them in registers.
[[gnu::always_inline]] inline RelativeMotion relative_motion(const ContactGeometry& g,
                                                             const Vec3& velocity_i,
                                                             const Vec3& angular_velocity_i,
                                                             const Vec3& velocity_j,
                                                             const Vec3& angular_velocity_j) {
  RelativeMotion m;
  m.velocity = (velocity_j + angular_velocity_j.cross(g.lever_j)) -
               (velocity_i + angular_velocity_i.cross(g.lever_i));
  m.normal_velocity = m.velocity.dot(g.normal);
  m.tangential_velocity = m.velocity - m.normal_velocity * g.normal;
  return m;
}

}  // namespace fiberdem
