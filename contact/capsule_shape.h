// The shape the contact geometry sees: one sphero-cylinder (capsule) element.
//
// A capsule is the set of points within `radius` of its axis segment
// [centre - half_length * axis, centre + half_length * axis]. half_length = 0 is a
// sphere. The segment end at -half_length is end 0, the one at +half_length is end 1
// (segment_plane keys wall contacts by this index).
#pragma once

#include "core/vec.h"

namespace fiberdem {

struct Capsule {
  Vec3 centre = Vec3::Zero();  ///< m, lab frame
  Vec3 axis = Vec3::UnitZ();   ///< unit vector along the axis segment
  double half_length = 0.0;    ///< m, half of the axis segment Lc; 0 = sphere
  double radius = 0.0;         ///< m
};

/// The capsule of an element with orientation q (its body z axis is the element axis).
inline Capsule make_capsule(const Vec3& centre, const Quat& orientation, double half_length,
                            double radius) {
  return Capsule{centre, body_axis(orientation), half_length, radius};
}

/// Point of the axis segment at axial parameter s in [-1, 1] (the centre for a sphere).
inline Vec3 axis_point(const Capsule& c, double s) {
  return c.centre + (s * c.half_length) * c.axis;
}

}  // namespace fiberdem
