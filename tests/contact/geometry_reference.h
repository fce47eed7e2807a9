// The segment-segment contact geometry of session 3, kept as a test oracle (see
// geometry_reference.cpp): the production geometry must agree with it to round-off.
#pragma once

#include "contact/capsule_shape.h"
#include "contact/contact_geometry.h"
#include "contact/geometry/segment_segment.h"

namespace fiberdem::reference {

/// segment_segment as of session 3 (vector evaluation of the chord depth).
ContactGeometry segment_segment(const Capsule& a, const Capsule& b);
/// The same without the sphere-sphere shortcut.
ContactGeometry segment_segment_general(const Capsule& a, const Capsule& b);

}  // namespace fiberdem::reference
