// Contact geometry of two capsules (sphero-cylinders), docs/contact-physics.md, "Geometry of two
// capsules".
//
// 1. Closest points P (on the axis of i) and Q (on the axis of j) of the two axis
//    segments by the clamped-parameter method (Ericson, Real-Time Collision Detection
//    5.1.9), with the line parameter taken from cross products so that it stays
//    accurate for nearly parallel axes. Exactly parallel axes (sin^2 theta < 1e-24)
//    take the middle of the overlap of their projections. Zero-length segments
//    (spheres) need no special case: their parameter range is [0, 0] (but segment_segment
//    gives two spheres to the sphere kernel, sphere_sphere.h).
// 2. overlap delta = r_i + r_j - |Q - P|, normal n = (Q - P)/|Q - P|. When the axes
//    meet (|Q - P| < 1e-9 (r_i + r_j)) n is taken normal to both axes (for parallel
//    axes: normal to the axis by a fixed rule), with its sign fixed deterministically.
// 3. Provisional contact point x0 = P + (r_i - delta/2) n (physics.md's x_c). Through it,
//    along the direction m of weakest relative curvature (relative_curvature.h), the
//    chord {x0 + lambda m : depth in i + depth in j > 0} is found (depth = r - distance
//    to the axis segment; the sum is concave in lambda and largest, = delta, at x0). Its
//    length is line_length, the integral of the depth along it line_depth_integral, and
//    its depth-weighted centre is the contact point. For crossing cylinders the chord is
//    centred on x0 (the point does not move); for parallel ones it spans the overlap of
//    the axes, so the point is the middle of the contact line; for slightly tilted ones it
//    moves towards the deeper end. As the crossing angle passes through zero (where P jumps
//    from one end of the overlap to the other) the point moves continuously.
//    Cost: a chord whose feet on both axes keep their piece (inside a segment, or beyond
//    the touching end) has its half length in closed form; on a side where a foot leaves
//    its piece (an end sphere's foot crossing the end's plane, as at joints; a side's foot
//    leaving its segment) the line is cut where feet cross segment ends, both squared
//    distances are quadratics on each piece, and the end is the root on its piece by a few
//    quadratics solved in closed form (exact at the root, second order around it). The
//    depth is integrated by the 4-point rule on each half of an even chord, else on each
//    piece.
//    Near an isotropic relative curvature (K_max/K_min < 1.5, where m is ill-defined and
//    swaps by 90 degrees through isotropy) the chord is blended towards the isotropic
//    estimate (no shift of the point, parabolic chord of length 2 sqrt(2 delta/K)).
// 4. Cap weights and the relative curvature (Hertz R*) at the contact point.
// No state, no allocation.
#pragma once

#include <algorithm>
#include <cmath>

#include "contact/capsule_shape.h"
#include "contact/contact_geometry.h"
#include "contact/geometry/sphere_sphere.h"

namespace fiberdem {

/// Contact of capsule a (body i) with capsule b (body j). When they do not touch,
/// touching = false and only normal, overlap (minus the gap), s, t, pattern,
/// crossing_sine, point (= x0) and the levers are filled.
ContactGeometry segment_segment(const Capsule& a, const Capsule& b);

/// segment_segment without the sphere kernel for two spheres (sphere_sphere.h): the exact
/// general geometry, for the tests that bound the sphere kernel against it.
ContactGeometry segment_segment_general(const Capsule& a, const Capsule& b);

/// touching_geometry for capsules that are not both spheres (out of line).
bool touching_geometry_general(const Capsule& a, const Capsule& b, ContactGeometry& out);

/// Two spheres (half lengths 0): the sphere kernel, sphere_sphere.h (their axes play no
/// part). segment_segment and touching_geometry take it for every sphere pair.
inline bool touching_spheres(const Capsule& a, const Capsule& b, ContactGeometry& out) {
  return sphere_sphere(a.centre, a.radius, b.centre, b.radius, out);
}

/// When the capsules touch, sets out = segment_segment(a, b) and returns true; else returns
/// false and leaves out alone. Bit-identical to segment_segment, without computing (or
/// writing) a geometry for pairs that are apart.
inline bool touching_geometry(const Capsule& a, const Capsule& b, ContactGeometry& out) {
  if (a.half_length == 0.0 && b.half_length == 0.0) return touching_spheres(a, b, out);
  return touching_geometry_general(a, b, out);
}

/// Axial parameters (s on a, t on b, each in [-1, 1], 0 for a sphere) of the closest
/// points of the two axis segments. Step 1 above; exposed for tests and neighbor search.
struct AxisParameters {
  double s = 0.0, t = 0.0;
};
AxisParameters closest_axis_parameters(const Capsule& a, const Capsule& b);

/// Distance from a point to the axis segment of c, m (the point's depth in c is r - it).
double distance_to_axis(const Capsule& c, const Vec3& x);

namespace detail {
// Constants of segment_segment.cpp (see there).
using fiberdem::kMeetingFraction;
inline constexpr double kIsotropyBlend = 0.2;
inline constexpr double kNegligibleAnisotropy = 1e-12 * kIsotropyBlend;
/// The normal when the axes meet (|Q - P| below kMeetingFraction of the radius sum).
Vec3 normal_of_meeting_axes(const Capsule& a, const Capsule& b, const Vec3& axis_cross,
                            double sin2);
}  // namespace detail

}  // namespace fiberdem
