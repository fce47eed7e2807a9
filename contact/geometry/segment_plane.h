// Contact geometry of a capsule against a plane (a wall), docs/contact-physics.md, "Geometry
// against a wall".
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

#include <algorithm>
#include <array>
#include <cmath>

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

/// The contact of a sphere (centre, radius) with plane at overlap = radius - height > 0
/// (height = (centre - plane.point) . plane.normal): writes every field of out, with s = 0
/// and the levers from the sphere's centre. segment_plane makes each of its end contacts
/// with it; the wall pass calls it for spheres directly, with the height it has already.
/// Inline, so that the wall pass writes the geometry straight into its local.
inline void sphere_plane(const Vec3& centre, double radius, double overlap, const Plane& plane,
                         ContactGeometry& out) {
  out.touching = true;
  out.normal = -plane.normal;
  out.overlap = overlap;
  out.point = centre - (radius - 0.5 * overlap) * plane.normal;
  out.lever_i = out.point - centre;
  out.lever_j = out.point - plane.point;
  out.s = 0.0;
  out.t = 0.0;
  out.pattern = ContactPattern::end_wall;
  out.crossing_sine = 0.0;
  // The end is treated as a whole sphere (weight 1) on a flat (curvature 0): K = I/r.
  out.cap_weight_i = 1.0;
  out.cap_weight_j = 1.0;
  out.curvature_min = out.curvature_max = 1.0 / radius;
  // Chord of the sphere cut by the plane, 2 sqrt(delta (2r - delta)), kept growing as
  // 2 sqrt(delta r) once the centre is past the plane (delta > r), and chord x delta as the
  // depth integral (an upper bound of the true one). With them the line force
  // (pi/4) E* l delta is at least 1.18 times the Hertz force at every overlap, so the
  // normal law stays on its Hertz branch (R* = r) as physics.md prescribes.
  out.line_length = 2.0 * std::sqrt(overlap * std::max(2.0 * radius - overlap, radius));
  out.line_depth_integral = out.line_length * overlap;
}

}  // namespace fiberdem
