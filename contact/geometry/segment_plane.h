// Contact geometry of a capsule against a plane (a wall), physics.md section 3.4.
//
// The deepest points of a capsule relative to a plane are always at the ends of its axis,
// so each axis end whose sphere crosses the plane is one sphere-plane contact:
//   height  h_e = (end_e - plane.point) . plane.normal
//   overlap delta_e = r - h_e,   normal (element i towards the wall j) = -plane.normal,
//   point   x_c = end_e - (r - delta_e/2) plane.normal,   R* = r (curvatures 1/r, 1/r).
// A capsule lying flat gets two contacts, a tilted one one; a sphere (h = 0) has one end.
// Each contact carries its end index (0 at -half_length, 1 at +half_length) so that its
// history can be keyed by (element, wall, end) and survives the other end lifting off.
#pragma once

#include <array>

#include "contact/capsule_shape.h"
#include "contact/contact_geometry.h"

namespace fiberdem {

struct Plane {
  Vec3 point = Vec3::Zero();    ///< any point of the plane, m
  Vec3 normal = Vec3::UnitZ();  ///< unit, pointing into the domain
};

struct PlaneContacts {
  int count = 0;                             ///< 0, 1 or 2 touching ends
  std::array<ContactGeometry, 2> contact{};  ///< the first count entries are valid
  std::array<int, 2> end{0, 0};              ///< end index (0 or 1) of each contact
};

/// Touching end contacts of capsule c (body i) against plane (body j), in end order.
/// lever_j is measured from plane.point (walls do not rotate; it is not used for torque).
PlaneContacts segment_plane(const Capsule& c, const Plane& plane);

}  // namespace fiberdem
