// What a contact geometry function (segment_segment, segment_plane) hands to the laws.
//
// One ContactGeometry describes one contact between body i and body j (for walls,
// j is the wall). It is plain data, computed fresh every step; the laws read it and
// never write it. Sign conventions, used by every law:
//   - normal points from i towards j; the normal force on j is +F_n normal;
//   - overlap delta = r_i + r_j - |Q - P| > 0 when touching (P, Q the closest points
//     of the two axis segments); negative values are the gap;
//   - lever_i = point - centre_i, lever_j = point - centre_j (torque = lever x force).
// See docs/contact-physics.md for how each field is derived.
#pragma once

#include "core/vec.h"

namespace fiberdem {

/// Which parts of the two capsule surfaces meet. A label for analysis and tests: the
/// normal law does not switch on it, it uses the blended curvatures below, so that the
/// force is continuous when a contact slides from a cylinder side onto an end cap.
enum class ContactPattern {
  end_end,    ///< both closest axis points at a segment end (end caps; spheres count as ends)
  end_side,   ///< one at a segment end, the other inside its segment
  side_side,  ///< both inside their segments (cylinder against cylinder)
  end_wall,   ///< an end sphere of a capsule against a plane
};

struct ContactGeometry {
  bool touching = false;        ///< overlap > 0
  Vec3 normal = Vec3::UnitZ();  ///< unit, from i towards j
  double overlap = 0.0;         ///< delta, m; > 0 when touching, minus the gap otherwise
  Vec3 point = Vec3::Zero();    ///< contact point x_c, m (the centre of the line load, below)
  Vec3 lever_i = Vec3::Zero();  ///< point - centre of i, m
  Vec3 lever_j = Vec3::Zero();  ///< point - centre of j (walls: point - wall point), m

  /// Axial parameters of the closest axis points P (on i) and Q (on j), in [-1, 1]:
  /// P = centre_i + s * half_length_i * axis_i (0 for a sphere; for walls s = -1 or +1
  /// names the end, t = 0).
  double s = 0.0, t = 0.0;
  ContactPattern pattern = ContactPattern::side_side;

  /// |sin| of the angle between the two axes (0 = parallel; 0 for walls).
  double crossing_sine = 0.0;

  /// The chord through the contact region: the line through x0 = P + (r_i - delta/2) n
  /// along the direction of weakest relative curvature, and on it the interval where the
  /// two capsules interpenetrate (depth of the point in i plus depth in j > 0).
  /// line_length is its length l (m): for parallel cylinders the overlap of the axes plus
  /// what the end caps add, for crossing ones the length of the Hertz interpenetration
  /// ellipse. line_depth_integral (m^2) is the integral of the depth along it: l delta for
  /// a uniform depth, less where the depth varies. The line-contact branch of the normal
  /// law uses both; the contact point is the depth-weighted centre of the chord.
  double line_length = 0.0;
  double line_depth_integral = 0.0;

  /// How much of the contact patch lies on an end cap of i (resp. j): 0 = cylinder side,
  /// 1 = end cap (always 1 for a sphere); blended over an axial window of +-radius/4
  /// around the contact point, so it changes continuously across the cap seam.
  double cap_weight_i = 0.0, cap_weight_j = 0.0;

  /// Principal curvatures of the relative surface at the contact point (the gap between
  /// the surfaces is (curvature_min x^2 + curvature_max y^2)/2 near it), 1/m. The Hertz
  /// effective radius is R* = 1/sqrt(curvature_min * curvature_max); curvature_min = 0
  /// for parallel cylinders (R* unbounded: line contact).
  double curvature_min = 0.0, curvature_max = 0.0;
};

}  // namespace fiberdem
