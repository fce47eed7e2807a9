// Distance between two line segments, for the broad phase (the contact geometry has its
// own, more careful closest-point code in contact/geometry/segment_segment.h).
//
// Clamped-parameter method (Ericson, Real-Time Collision Detection 5.1.9). For nearly
// parallel segments the unclamped parameter loses accuracy, but any parameter inside the
// overlap of the two segments gives a distance within L sin(theta) of the minimum, and
// one outside it is clamped and re-solved exactly; the broad phase adds a relative
// margin far above that error.
#pragma once

#include <algorithm>

#include "core/vec.h"

namespace fiberdem {

/// Squared distance between segments [p0, p1] and [q0, q1] (either may have zero length).
inline double segment_distance_squared(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                       const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a > 0.0 || e > 0.0) {
    if (!(a > 0.0)) {
      t = std::clamp(f / e, 0.0, 1.0);
    } else {
      const double c = d1.dot(r);
      if (!(e > 0.0)) {
        s = std::clamp(-c / a, 0.0, 1.0);
      } else {
        const double b = d1.dot(d2), denom = a * e - b * b;
        s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
        t = (b * s + f) / e;
        if (t < 0.0) {
          t = 0.0;
          s = std::clamp(-c / a, 0.0, 1.0);
        } else if (t > 1.0) {
          t = 1.0;
          s = std::clamp((b - c) / a, 0.0, 1.0);
        }
      }
    }
  }
  return (r + s * d1 - t * d2).squaredNorm();
}

}  // namespace fiberdem
