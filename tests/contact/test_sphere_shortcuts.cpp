// The sphere paths of the contact kernels against the general ones: the sphere kernel
// (sphere_sphere.h) against segment_segment_general within a stated round-off bound, and
// the isotropic branch of KidokoroNormal::effective_radius against the general expression
// c(q)^2 / sqrt(K_min K_max) bit for bit (an exact rewriting).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "contact/contact_material.h"
#include "contact/geometry/segment_segment.h"
#include "contact/geometry/sphere_sphere.h"
#include "contact/laws/elliptic_hertz.h"
#include "contact/laws/kidokoro_normal.h"

#include "tests/contact/same_geometry.h"

using namespace fiberdem;

using test::random_unit;
using test::same_bits;
using test::same_geometry;

// The sphere kernel (sphere_sphere.h) computes the sphere limit of the general geometry in
// closed form; segment_segment_general reaches the same values by another route: the same
// centre difference and overlap, but K through the frame of relative_curvature.h (K_max
// and K_min = det K / K_max each within a few ulps of 1/r_i + 1/r_j) and the chord blended
// by the weight 1 - anisotropy / 0.2, whose anisotropy is that round-off (below 1e-15).
// So every value differs by round-off only: a few ulps of its operands, times at most 5
// (1/0.2) where the blend enters. The bounds below are 1e-13 relative for the curvatures and
// the chord (a hundred times that; the largest difference seen is under 1e-15) and, for
// points and lengths, 1e-13 of the radius sum plus 4 ulps of the coordinates (the points
// differ by the rounding of the coordinates: the largest seen is 0.14 of the bound); both
// far below anything the force resolves (F ~ delta^1.5: a relative 1e-13). crossing_sine, and the
// normal where the centres meet, come from the axes in the general path; a sphere's axis is
// arbitrary, so they are not compared (the kernel gives 0 and +z).
TEST_CASE("sphere_sphere: the general segment-segment geometry within round-off",
          "[contact][segment_segment][sphere]") {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int touching = 0, apart = 0;
  double worst_relative = 0.0, worst_length = 0.0;  // the latter as a fraction of its bound
  for (int k = 0; k < 40000; ++k) {
    Capsule a, b;
    // Radii over two decades, every third pair of equal radii (the packings' case).
    a.radius = 1e-4 * std::pow(10.0, 2.0 * u(rng));
    b.radius = k % 3 == 0 ? a.radius : 1e-4 * std::pow(10.0, 2.0 * u(rng));
    a.axis = random_unit(rng);
    b.axis = k % 5 == 0 ? a.axis : random_unit(rng);  // parallel axes: sin^2 = 0
    a.centre = (Vec3(u(rng), u(rng), u(rng)) - Vec3::Constant(0.5)) * 0.2;
    // From deep overlap to just apart; every tenth pair within 1e-14 of first touch.
    const double sum = a.radius + b.radius;
    const double gap =
        k % 10 == 0 ? sum * (1.0 + 1e-14 * (2.0 * u(rng) - 1.0)) : sum * (0.5 + 0.55 * u(rng));
    b.centre = a.centre + gap * random_unit(rng);
    const bool meeting = k % 101 == 0;
    if (meeting) b.centre = a.centre;  // coincident centres
    const ContactGeometry general = segment_segment_general(a, b);
    ContactGeometry fast;
    fast.overlap = 123.0;  // a marker: left alone when apart
    INFO("pair " << k);
    const bool touches = sphere_sphere(a.centre, a.radius, b.centre, b.radius, fast);
    // The same overlap decides both (the same centre difference and root).
    REQUIRE(touches == general.touching);
    if (!touches) {
      REQUIRE(fast.overlap == 123.0);
      ++apart;
      continue;
    }
    ++touching;
    // segment_segment and touching_geometry take the kernel for spheres.
    ContactGeometry entry;
    REQUIRE(touching_geometry(a, b, entry));
    REQUIRE(same_geometry(entry, fast));
    REQUIRE(same_geometry(segment_segment(a, b), fast));

    const double coordinate =
        4.0 * std::numeric_limits<double>::epsilon() *
        std::max(a.centre.cwiseAbs().maxCoeff(), b.centre.cwiseAbs().maxCoeff());
    const double length_bound = 1e-13 * sum + coordinate;
    const auto length_error = [&](const Vec3& x, const Vec3& y) {
      const double e = (x - y).norm();
      worst_length = std::max(worst_length, e / length_bound);
      return e;
    };
    const auto relative_error = [&](double x, double y) {
      const double e = std::abs(x - y) / std::abs(y);
      worst_relative = std::max(worst_relative, e);
      return e;
    };
    CHECK(fast.touching);
    CHECK(std::abs(fast.overlap - general.overlap) <= length_bound);
    if (!meeting) {
      CHECK((fast.normal - general.normal).norm() <= 1e-13);
      CHECK(length_error(fast.point, general.point) <= length_bound);
      CHECK(length_error(fast.lever_i, general.lever_i) <= length_bound);
      CHECK(length_error(fast.lever_j, general.lever_j) <= length_bound);
    }
    CHECK(std::abs(fast.normal.norm() - 1.0) <= 1e-15);
    CHECK(fast.s == general.s);
    CHECK(fast.t == general.t);
    CHECK(fast.pattern == general.pattern);
    CHECK(fast.cap_weight_i == general.cap_weight_i);
    CHECK(fast.cap_weight_j == general.cap_weight_j);
    CHECK(relative_error(fast.curvature_min, general.curvature_min) <= 1e-13);
    CHECK(relative_error(fast.curvature_max, general.curvature_max) <= 1e-13);
    CHECK(relative_error(fast.line_length, general.line_length) <= 1e-13);
    CHECK(relative_error(fast.line_depth_integral, general.line_depth_integral) <= 1e-13);
    // The kernel's own closed form: isotropic K = 1/r_i + 1/r_j, the point on the line of
    // centres at r_i - delta/2 from centre i.
    CHECK(fast.curvature_min == fast.curvature_max);
    CHECK(fast.curvature_min == 1.0 / a.radius + 1.0 / b.radius);
    CHECK(length_error(fast.lever_i, (a.radius - 0.5 * fast.overlap) * fast.normal) <=
          length_bound);
  }
  // Both branches exercised (about 9 in 11 touch).
  CHECK(touching > 20000);
  CHECK(apart > 2000);
  // The differences are round-off, as argued above (far inside the bounds).
  CHECK(worst_relative < 1e-14);
  CHECK(worst_length < 0.5);
}

TEST_CASE("kidokoro_normal: the isotropic effective radius is the general expression's bits",
          "[contact][kidokoro][sphere]") {
  // The general expression of effective_radius for K_min = K_max = K: c(1)^2 / sqrt(K K),
  // with c from the elliptic factor (1 at q = 1). The shortcut returns 1/K; they agree bit
  // for bit because sqrt(fl(K^2)) = K in binary floating point (K^2 in the normal range).
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-12.0, 12.0);
  const KidokoroNormal law(KidokoroNormal::Params(same_material(1e7, 0.4, 0.5, 0.5)));
  for (int k = 0; k < 200000; ++k) {
    const double curvature = std::pow(10.0, u(rng));  // radii from 1e-12 m to 1e12 m
    ContactGeometry g;
    g.curvature_min = g.curvature_max = curvature;
    const double c = elliptic_hertz_factor(g.curvature_max / g.curvature_min);
    const double general = c * c / std::sqrt(g.curvature_min * g.curvature_max);
    INFO("K = " << curvature);
    REQUIRE(same_bits(law.effective_radius(g), general));
  }
  // An anisotropic K keeps the general path (here c > 1).
  ContactGeometry g;
  g.curvature_min = 100.0;
  g.curvature_max = 400.0;
  const double c = elliptic_hertz_factor(4.0);
  CHECK(c > 1.0);
  CHECK(same_bits(law.effective_radius(g), c * c / std::sqrt(4e4)));
}
