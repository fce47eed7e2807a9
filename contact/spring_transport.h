// Carries a tangential spring from the previous tangent plane into the current one.
//
// The contact frame turns between steps (the bodies roll and rotate), so the spring
// stored last step has a small component along the new normal. Dropping that
// component would shorten the spring a little every step (a slow, spurious loss of
// friction in rolling contacts); keeping it would leave a force out of the tangent
// plane. The standard cure (LAMMPS's rotate-rescale, Yade's rotate()) is used: project
// onto the new tangent plane, then rescale to the old length. If the old spring lay
// along the new normal (a 90 degree turn in one step) it has no tangential meaning and
// is dropped. Every tangential or rolling law uses this one helper.
#pragma once

#include <cmath>

#include "core/vec.h"

namespace fiberdem {

/// The spring xi rotated into the plane normal to the unit vector normal, same length.
/// Always inlined: called out of line from a contact kernel, it takes the contact normal by
/// address, which keeps the kernel's whole geometry in memory instead of in registers.
[[gnu::always_inline]] inline Vec3 transport_spring(const Vec3& spring, const Vec3& normal) {
  const double length2 = spring.squaredNorm();
  if (length2 == 0.0) return Vec3::Zero();
  const Vec3 projected = spring - spring.dot(normal) * normal;
  const double projected2 = projected.squaredNorm();
  // Below 1e-24 of the old length squared the direction is round-off: drop the spring.
  if (projected2 <= 1e-24 * length2) return Vec3::Zero();
  return std::sqrt(length2 / projected2) * projected;
}

}  // namespace fiberdem
