// The logarithm map rotation_vector (core/vec.h): its small-angle series against the
// atan2 form it replaces below 14.3 degrees, and the round trip with the exponential map.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/vec.h"

using namespace fiberdem;

namespace {

// The atan2 form (what rotation_vector computes above the series' range).
Vec3 rotation_vector_atan2(const Quat& q_in) {
  Quat q = q_in;
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;
  return (2.0 * std::atan2(s, q.w()) / s) * v;
}

}  // namespace

TEST_CASE("rotation_vector: the small-angle series agrees with atan2 to a few ulps",
          "[core][vec]") {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0, worst_roundtrip = 0.0;
  for (int k = 0; k < 100000; ++k) {
    const Vec3 axis = Vec3(g(rng), g(rng), g(rng)).normalized();
    // Angles 1e-13 .. 0.5 rad (log-uniform): below, across and above the series' range
    // (0.249 rad), and a random sign of the quaternion.
    const double angle = std::pow(10.0, -13.0 + 12.7 * u(rng));
    Quat q = quat_from_rotation_vector(angle * axis);
    if (k % 2) q.coeffs() = -q.coeffs();
    const Vec3 ours = rotation_vector(q), reference = rotation_vector_atan2(q);
    worst = std::max(worst, (ours - reference).norm() / reference.norm());
    worst_roundtrip = std::max(worst_roundtrip, (ours - angle * axis).norm() / angle);
  }
  INFO("worst relative difference " << worst << ", round trip " << worst_roundtrip);
  // Both are within a few ulps (2.2e-16 each) of the exact value: the series is truncated
  // at < 3e-18 and its Horner sum and the scaling round ~4 times; 1e-15 = ~4.5 ulps.
  CHECK(worst < 1e-15);
  // exp then log returns the rotation vector to the rounding of both maps (the quaternion's
  // vector part is computed relative to the angle, so this holds down to 1e-13 rad; 4.95e-16
  // measured): 2e-15 = ~9 ulps.
  CHECK(worst_roundtrip < 2e-15);
}
