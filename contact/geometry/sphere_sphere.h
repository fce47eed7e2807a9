// Contact geometry of two spheres (elements of half length 0), docs/contact-physics.md,
// "Geometry of two capsules" (its sphere limit), written for spheres alone:
//   overlap delta = r_i + r_j - |c_j - c_i|,   normal n = (c_j - c_i)/|c_j - c_i|,
//   point   x_c = c_i + (r_i - delta/2) n      (on the line of centres, mid-overlap),
//   relative curvature isotropic: K_min = K_max = 1/r_i + 1/r_j (R* = r_i r_j/(r_i + r_j)),
//   a sphere is all cap: cap weights 1; s = t = 0, pattern end_end, crossing_sine 0 (a
//   sphere has no axis to cross); the chord is the isotropic one of the general path,
//   length l = 2 sqrt(2 delta/K) with depth integral (2/3) l delta (its line force is
//   1.11 times the Hertz force: the normal law stays on its Hertz branch).
// The general path (segment_segment_general) gives the same values up to round-off (it
// reaches K_max = K_min = K through the frame of relative_curvature.h and blends the chord
// by an anisotropy that is round-off); a test bounds the difference.
// Centres closer than kMeetingFraction of r_i + r_j have no line of centres: the normal is
// then +z by convention (the general path takes one from the axes, which a sphere does not
// have; no packing reaches such an overlap).
#pragma once

#include <cmath>

#include "contact/contact_geometry.h"
#include "core/vec.h"

namespace fiberdem {

/// Closest axis points (for spheres: centres) nearer than this fraction of the radius sum
/// meet: their difference has no direction worth trusting (its round-off is ~1e-16 of the
/// coordinates). Shared with the general path (segment_segment.cpp).
inline constexpr double kMeetingFraction = 1e-9;

/// Contact of sphere i (centre ci, radius ri) with sphere j. When they touch, writes every
/// field of out and returns true; else returns false and leaves out alone. Inline, so that
/// the contact pass writes the geometry straight into its local.
inline bool sphere_sphere(const Vec3& ci, double ri, const Vec3& cj, double rj,
                          ContactGeometry& out) {
  const Vec3 d = cj - ci;
  const double distance = d.norm();
  const double radius_sum = ri + rj;
  const double overlap = radius_sum - distance;
  if (!(overlap > 0.0)) return false;
  const double curvature = 1.0 / ri + 1.0 / rj;
  out.touching = true;
  out.normal = distance > kMeetingFraction * radius_sum ? Vec3(d / distance) : Vec3::UnitZ();
  out.overlap = overlap;
  out.point = ci + (ri - 0.5 * overlap) * out.normal;
  out.lever_i = out.point - ci;
  out.lever_j = out.point - cj;
  out.s = 0.0;
  out.t = 0.0;
  out.pattern = ContactPattern::end_end;
  out.crossing_sine = 0.0;
  out.line_length = 2.0 * std::sqrt(2.0 * overlap / curvature);
  out.line_depth_integral = (2.0 / 3.0) * out.line_length * overlap;
  out.cap_weight_i = 1.0;
  out.cap_weight_j = 1.0;
  out.curvature_min = curvature;
  out.curvature_max = curvature;
  return true;
}

}  // namespace fiberdem
