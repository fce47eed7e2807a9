// An independent test oracle for the contact chord of segment_segment (steps 3-4), written
// from its definition in docs/contact-physics.md rather than from the production code:
// plain vector distances, a bisection for each chord end, a fine composite Gauss rule for
// the integrals, the curvature tensor assembled and diagonalised as a 2x2 matrix. Slow and
// simple on purpose; it shares no code with contact/geometry/.
#pragma once

#include "contact/capsule_shape.h"
#include "core/vec.h"

namespace fiberdem::oracle {

/// What steps 3-4 of segment_segment produce from step 1 (the closest point p on the axis
/// of a, the unit normal from a towards b and the overlap delta > 0).
struct Chord {
  double line_length = 0.0;          ///< m
  double line_depth_integral = 0.0;  ///< m^2
  Vec3 point = Vec3::Zero();         ///< the contact point, m
  double cap_weight_i = 0.0, cap_weight_j = 0.0;
  double curvature_min = 0.0, curvature_max = 0.0;  ///< at the point, 1/m
};

/// The chord by the definition, its integrals on `pieces` sub-intervals of each piece
/// between foot crossings (10-point Gauss-Legendre on each).
Chord contact_chord(const Capsule& a, const Capsule& b, const Vec3& p, const Vec3& normal,
                    double overlap, int pieces = 16);

}  // namespace fiberdem::oracle
