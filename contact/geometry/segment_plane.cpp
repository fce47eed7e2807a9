// Capsule-plane contact geometry: one sphere-plane contact per penetrating axis end.
#include "contact/geometry/segment_plane.h"

#include <algorithm>
#include <cmath>

namespace fiberdem {

PlaneContacts segment_plane(const Capsule& c, const Plane& plane) {
  PlaneContacts out;
  const int ends = c.half_length > 0.0 ? 2 : 1;
  for (int e = 0; e < ends; ++e) {
    const double s = ends == 1 ? 0.0 : (e == 0 ? -1.0 : 1.0);
    const Vec3 end_centre = axis_point(c, s);
    const double overlap = c.radius - (end_centre - plane.point).dot(plane.normal);
    if (!(overlap > 0.0)) continue;

    ContactGeometry& g = out.contact[out.count];
    out.end[out.count] = e;
    ++out.count;
    g.touching = true;
    g.normal = -plane.normal;
    g.overlap = overlap;
    g.point = end_centre - (c.radius - 0.5 * overlap) * plane.normal;
    g.lever_i = g.point - c.centre;
    g.lever_j = g.point - plane.point;
    g.s = s;
    g.t = 0.0;
    g.pattern = ContactPattern::end_wall;
    g.crossing_sine = 0.0;
    // The end is treated as a whole sphere (weight 1) on a flat (curvature 0): K = I/r.
    g.cap_weight_i = 1.0;
    g.cap_weight_j = 1.0;
    g.curvature_min = g.curvature_max = 1.0 / c.radius;
    // Chord of the sphere cut by the plane, 2 sqrt(delta (2r - delta)), kept growing as
    // 2 sqrt(delta r) once the end centre is past the plane (delta > r), and chord x delta
    // as the depth integral (an upper bound of the true one). With them the line force
    // (pi/4) E* l delta is at least 1.18 times the Hertz force at every overlap, so the
    // normal law stays on its Hertz branch (R* = r) as physics.md prescribes.
    g.line_length = 2.0 * std::sqrt(overlap * std::max(2.0 * c.radius - overlap, c.radius));
    g.line_depth_integral = g.line_length * overlap;
  }
  return out;
}

}  // namespace fiberdem
