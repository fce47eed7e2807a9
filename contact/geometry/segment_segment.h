// Contact geometry of two capsules (sphero-cylinders), physics.md section 3.1.
//
// 1. Closest points P (on the axis of i) and Q (on the axis of j) of the two axis
//    segments by the clamped-parameter method (Ericson, Real-Time Collision Detection
//    5.1.9), with the line parameter taken from cross products so that it stays
//    accurate for nearly parallel axes. Exactly parallel axes (sin^2 theta < 1e-24)
//    take the middle of the overlap of their projections. Zero-length segments
//    (spheres) need no special case: their parameter range is [0, 0].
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
//    Cost: a crossing inside both cylinders (the common case) is solved in closed form
//    (a scalar Newton iteration); other contacts need a bracketed Newton search for each
//    chord end and a piecewise Gauss quadrature (a few tens of distance evaluations).
//    Near an isotropic relative curvature (K_max/K_min < 1.5, where m is ill-defined and
//    swaps by 90 degrees through isotropy) the chord is blended towards the isotropic
//    estimate (no shift of the point, parabolic chord of length 2 sqrt(2 delta/K)).
// 4. Cap weights and the relative curvature (Hertz R*) at the contact point.
// No state, no allocation.
#pragma once

#include "contact/capsule_shape.h"
#include "contact/contact_geometry.h"

namespace fiberdem {

/// Contact of capsule a (body i) with capsule b (body j). When they do not touch,
/// touching = false and only normal, overlap (minus the gap), s, t, pattern,
/// crossing_sine, point (= x0) and the levers are filled.
ContactGeometry segment_segment(const Capsule& a, const Capsule& b);

/// segment_segment without the shortcut for two spheres (which gives the same bits): for
/// tests of that shortcut.
ContactGeometry segment_segment_general(const Capsule& a, const Capsule& b);

/// When the capsules touch, sets out = segment_segment(a, b) and returns true; else returns
/// false and leaves out alone. Bit-identical to segment_segment, without computing (or
/// writing) a geometry for pairs that are apart: the contact pass's entry point.
bool touching_geometry(const Capsule& a, const Capsule& b, ContactGeometry& out);

/// Axial parameters (s on a, t on b, each in [-1, 1], 0 for a sphere) of the closest
/// points of the two axis segments. Step 1 above; exposed for tests and neighbor search.
struct AxisParameters {
  double s = 0.0, t = 0.0;
};
AxisParameters closest_axis_parameters(const Capsule& a, const Capsule& b);

/// Distance from a point to the axis segment of c, m (the point's depth in c is r - it).
double distance_to_axis(const Capsule& c, const Vec3& x);

}  // namespace fiberdem
