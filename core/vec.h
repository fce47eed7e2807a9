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
  // q = (cos h, (sin h / h) phi/2) with h = |phi|/2. Half angles h <= 1/8 (every drift of a
  // time step, nearly): cos h and sin h / h by their Taylor series in t = h^2; for t <= 1/64
  // the terms after t^5 add less than t^6/12! < 3e-20 (round-off), so six terms each give
  // sin and cos to an ulp or two without sincos and the square root, down to phi = 0.
  const double t = 0.25 * phi.squaredNorm();
  if (t <= 1.0 / 64.0) {
    double c = -1.0 / 3628800.0, sinc = -1.0 / 39916800.0;
    for (const double k : {1.0 / 40320.0, -1.0 / 720.0, 1.0 / 24.0, -1.0 / 2.0, 1.0})
      c = k + t * c;
    for (const double k : {1.0 / 362880.0, -1.0 / 5040.0, 1.0 / 120.0, -1.0 / 6.0, 1.0})
      sinc = k + t * sinc;
    const double s = 0.5 * sinc;
    return Quat(c, s * phi.x(), s * phi.y(), s * phi.z());
  }
  const double angle = std::sqrt(4.0 * t);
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
