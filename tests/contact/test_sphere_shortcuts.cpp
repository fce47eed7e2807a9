// The sphere shortcuts of the contact kernels give the same bits as the general paths they
// replace: touching_spheres (the contact pass's sphere-sphere geometry) against
// segment_segment_general, touching_sphere_plane (the wall pass's sphere geometry) against
// segment_plane, and the isotropic branch of KidokoroNormal::effective_radius against the
// general expression c(q)^2 / sqrt(K_min K_max). Every comparison is bitwise: these are
// exact rewritings, not approximations, so no tolerance applies.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include "contact/contact_material.h"
#include "contact/geometry/segment_plane.h"
#include "contact/geometry/segment_segment.h"
#include "contact/laws/elliptic_hertz.h"
#include "contact/laws/kidokoro_normal.h"

#include "tests/contact/same_geometry.h"

using namespace fiberdem;

using test::random_unit;
using test::same_bits;
using test::same_geometry;

TEST_CASE("touching_spheres: bit-identical to the general segment-segment path",
          "[contact][segment_segment][sphere]") {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int touching = 0, apart = 0;
  for (int k = 0; k < 40000; ++k) {
    Capsule a, b;
    // Radii over two decades, every third pair of equal radii (the packings' case, where
    // K_min = K_sum^2 / K_sum may or may not round back to K_sum).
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
    if (k % 101 == 0) b.centre = a.centre;  // coincident centres: the meeting-axes normal
    const ContactGeometry general = segment_segment_general(a, b);
    ContactGeometry fast;
    fast.overlap = 123.0;  // a marker: left alone when apart
    INFO("pair " << k);
    REQUIRE(touching_spheres(a, b, fast) == general.touching);
    REQUIRE(touching_geometry(a, b, fast) == general.touching);
    if (general.touching) {
      REQUIRE(same_geometry(fast, general));
      ++touching;
    } else {
      REQUIRE(fast.overlap == 123.0);
      ++apart;
    }
  }
  // Both branches exercised (about 9 in 11 touch).
  CHECK(touching > 20000);
  CHECK(apart > 2000);
}

TEST_CASE("touching_sphere_plane: bit-identical to segment_plane for a sphere",
          "[contact][segment_plane][sphere]") {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int touching = 0;
  for (int k = 0; k < 40000; ++k) {
    // Axis-aligned planes (the box walls) and tilted ones.
    Plane plane;
    plane.normal =
        k % 2 == 0 ? Vec3(Vec3::Unit(k % 3) * (k % 4 == 0 ? 1.0 : -1.0)) : random_unit(rng);
    plane.point = (Vec3(u(rng), u(rng), u(rng)) - Vec3::Constant(0.5)) * 0.1;
    Capsule c;
    c.radius = 1e-4 * std::pow(10.0, 2.0 * u(rng));
    c.axis = random_unit(rng);
    // Heights from 0.5 r into the plane to 0.1 r above touching, along the normal, plus an
    // offset in the plane.
    const double height = c.radius * (0.5 + 0.6 * u(rng));
    c.centre = plane.point + height * plane.normal + 0.05 * random_unit(rng).cross(plane.normal);
    const PlaneContacts pc = segment_plane(c, plane);
    ContactGeometry fast;
    fast.overlap = 123.0;
    INFO("case " << k);
    REQUIRE(touching_sphere_plane(c.centre, c.radius, plane, fast) == (pc.count == 1));
    if (pc.count == 1) {
      REQUIRE(pc.end[0] == 0);
      REQUIRE(same_geometry(fast, pc.contact[0]));
      ++touching;
    } else {
      REQUIRE(fast.overlap == 123.0);
    }
  }
  CHECK(touching > 20000);
  CHECK(touching < 40000);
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
