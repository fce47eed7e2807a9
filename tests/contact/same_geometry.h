// Bit-for-bit comparison of contact geometries, for the tests of the exact shortcuts
// (each must give the general path's every bit).
#pragma once

#include <cstring>
#include <random>

#include "contact/contact_geometry.h"
#include "core/vec.h"

namespace fiberdem::test {

// Bitwise equality of two doubles (0.0 and -0.0 differ; no NaN is expected here).
inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

inline bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

inline bool same_geometry(const ContactGeometry& a, const ContactGeometry& b) {
  return a.touching == b.touching && same_bits(a.normal, b.normal) &&
         same_bits(a.overlap, b.overlap) && same_bits(a.point, b.point) &&
         same_bits(a.lever_i, b.lever_i) && same_bits(a.lever_j, b.lever_j) &&
         same_bits(a.s, b.s) && same_bits(a.t, b.t) && a.pattern == b.pattern &&
         same_bits(a.crossing_sine, b.crossing_sine) && same_bits(a.line_length, b.line_length) &&
         same_bits(a.line_depth_integral, b.line_depth_integral) &&
         same_bits(a.cap_weight_i, b.cap_weight_i) && same_bits(a.cap_weight_j, b.cap_weight_j) &&
         same_bits(a.curvature_min, b.curvature_min) && same_bits(a.curvature_max, b.curvature_max);
}

inline Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

}  // namespace fiberdem::test
