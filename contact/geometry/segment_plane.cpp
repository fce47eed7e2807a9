// Capsule-plane contact geometry: one sphere-plane contact (sphere_plane) per penetrating
// axis end.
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
    sphere_plane(end_centre, c.radius, overlap, plane, g);
    g.lever_i = g.point - c.centre;
    g.s = s;
  }
  return out;
}

}  // namespace fiberdem
