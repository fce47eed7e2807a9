// The exponential and logarithm maps (core/vec.h): their small-angle series against the
// sin/cos and atan2 forms they replace, and the round trip of the two.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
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

// Calls visit(k, angle, axis) for 100 000 random unit axes and angles 1e-13 .. 0.5 rad
// (log-uniform): below, across and above the series' ranges (|phi| <= 0.25 rad for the
// exponential, 0.249 rad for the logarithm).
template <class Visit>
void for_random_rotations(std::uint64_t seed, Visit&& visit) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 100000; ++k) {
    const Vec3 axis = Vec3(g(rng), g(rng), g(rng)).normalized();
    visit(k, std::pow(10.0, -13.0 + 12.7 * u(rng)), axis);
  }
}

}  // namespace

TEST_CASE("rotation_vector: the small-angle series agrees with atan2 to a few ulps",
          "[core][vec]") {
  double worst = 0.0, worst_roundtrip = 0.0;
  for_random_rotations(3, [&](int k, double angle, const Vec3& axis) {
    // A random sign of the quaternion.
    Quat q = quat_from_rotation_vector(angle * axis);
    if (k % 2) q.coeffs() = -q.coeffs();
    const Vec3 ours = rotation_vector(q), reference = rotation_vector_atan2(q);
    worst = std::max(worst, (ours - reference).norm() / reference.norm());
    worst_roundtrip = std::max(worst_roundtrip, (ours - angle * axis).norm() / angle);
  });
  INFO("worst relative difference " << worst << ", round trip " << worst_roundtrip);
  // Both are within a few ulps (2.2e-16 each) of the exact value: the series is truncated
  // at < 3e-18 and its Horner sum and the scaling round ~4 times; 1e-15 = ~4.5 ulps.
  CHECK(worst < 1e-15);
  // exp then log returns the rotation vector to the rounding of both maps (the quaternion's
  // vector part is computed relative to the angle, so this holds down to 1e-13 rad; 4.95e-16
  // measured): 2e-15 = ~9 ulps.
  CHECK(worst_roundtrip < 2e-15);
}

TEST_CASE("quat_from_rotation_vector: the small-angle series agrees with sin and cos to a few ulps",
          "[core][vec]") {
  double worst = 0.0, worst_norm = 0.0;
  for_random_rotations(5, [&](int k, double random_angle, const Vec3& axis) {
    const double angle = k == 0 ? 0.0 : random_angle;  // and exactly 0 once
    const Vec3 phi = angle * axis;
    const Quat ours = quat_from_rotation_vector(phi);
    // The sin/cos form (what the map computes above the series' range), in long double.
    const long double h = 0.5L * angle;
    const long double s = angle > 0.0 ? std::sin(h) / static_cast<long double>(angle) : 0.5L;
    const Eigen::Vector4d reference(
        static_cast<double>(s * phi.x()), static_cast<double>(s * phi.y()),
        static_cast<double>(s * phi.z()), static_cast<double>(std::cos(h)));
    worst = std::max(worst, (ours.coeffs() - reference).norm());
    worst_norm = std::max(worst_norm, std::abs(ours.norm() - 1.0));
  });
  INFO("worst difference " << worst << ", worst |q| - 1 " << worst_norm);
  // A unit quaternion: the series is truncated at < 3e-20 and its Horner sums and the
  // scaling round a few times each, 1e-15 = ~4.5 ulps of 1; the norm, which the drift
  // normalises away, is as close to 1.
  CHECK(worst < 1e-15);
  CHECK(worst_norm < 1e-15);
  // At zero the map is the identity, exactly.
  CHECK(quat_from_rotation_vector(Vec3::Zero()).coeffs() == Quat::Identity().coeffs());
}
