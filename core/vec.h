// Vector and quaternion types and the few rotation helpers every layer uses.
//
// Conventions: a quaternion q maps body-frame vectors to the lab frame
// (v_lab = q * v_body). An element's symmetry axis is the body z axis, so its
// lab-frame axis is q * e_z. Rotation vectors are axis * angle (radians).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace fiberdem {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

inline const Vec3 kBodyAxis = Vec3::UnitZ();

/// Lab-frame unit axis of an element with orientation q.
inline Vec3 body_axis(const Quat& q) {
  return q * kBodyAxis;
}

/// Quaternion of a rotation by the rotation vector phi (exact exponential map).
inline Quat quat_from_rotation_vector(const Vec3& phi) {
  const double angle = phi.norm();
  if (angle < 1e-12) {
    // Second-order series keeps the map smooth and the result unit to round-off.
    Quat q(1.0 - angle * angle / 8.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z());
    return q.normalized();
  }
  const double s = std::sin(0.5 * angle) / angle;
  return Quat(std::cos(0.5 * angle), s * phi.x(), s * phi.y(), s * phi.z());
}

/// Rotation vector of q (logarithm map), angle in [0, pi]; q and -q give the same result.
inline Vec3 rotation_vector(const Quat& q_in) {
  Quat q = q_in;
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s2 = v.squaredNorm(), w2 = q.w() * q.w();
  // Rotations below 2 atan(1/8) = 14.3 degrees (every bond of a packing, nearly): the angle
  // over s is (2/w) atan(x)/x with x = s/w, and atan(x)/x = sum_n (-1)^n x^(2n)/(2n+1);
  // for x^2 <= 1/64 the terms after x^16 add less than x^18/19 < 3e-18 (round-off), so nine
  // terms give the atan2 result to a few ulps without the atan2 and the square root.
  if (s2 <= w2 * (1.0 / 64.0) && s2 >= 1e-24) {
    const double x2 = s2 / w2;
    double series = 1.0 / 17.0;
    for (const double c :
         {-1.0 / 15.0, 1.0 / 13.0, -1.0 / 11.0, 1.0 / 9.0, -1.0 / 7.0, 1.0 / 5.0, -1.0 / 3.0, 1.0})
      series = c + x2 * series;
    return ((2.0 / q.w()) * series) * v;
  }
  const double s = std::sqrt(s2);
  if (s < 1e-12) return 2.0 * v;  // angle ~ 2 s, exact to O(s^3)
  const double angle = 2.0 * std::atan2(s, q.w());
  return (angle / s) * v;
}

/// Shortest rotation taking unit vector from onto unit vector to (defined for antiparallel too).
inline Quat rotation_between(const Vec3& from, const Vec3& to) {
  return Quat::FromTwoVectors(from, to).normalized();
}

}  // namespace fiberdem
