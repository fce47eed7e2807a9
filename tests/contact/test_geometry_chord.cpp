// The contact chord (segment_segment steps 3-4) against the session-3 implementation kept
// in geometry_reference.cpp: the production code evaluates the depth along the chord from
// precomputed scalar quadratics and takes other shortcuts that must not change the
// physics beyond round-off. Random touching pairs of element-like capsules (half length
// 0-2.4 r, as the paper's elements: 1.5 r), with every contact pattern, joints
// (an end of b at an end of a), near-parallel pairs and deep and shallow overlaps.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "contact/geometry/segment_segment.h"
#include "contact/laws/kidokoro_normal.h"
#include "tests/contact/geometry_reference.h"

using namespace fiberdem;

namespace {

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

double relative(double a, double b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale > 0.0 ? std::abs(a - b) / scale : 0.0;
}

}  // namespace

TEST_CASE("segment_segment: the chord agrees with the session-3 evaluation to round-off",
          "[contact][segment_segment][chord]") {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), uniform(0.0, 1.0);
  const double r = 1.2e-3;
  ContactMaterialPair material;
  material.youngs_modulus_i = material.youngs_modulus_j = 1e7;
  material.poisson_ratio_i = material.poisson_ratio_j = 0.3;
  const KidokoroNormal law{KidokoroNormal::Params(material)};
  int touching = 0, line_branch = 0, side_side = 0, end_side = 0, end_end = 0;
  double worst_length = 0.0, worst_integral = 0.0, worst_point = 0.0, worst_force = 0.0,
         worst_stiffness = 0.0, worst_curvature = 0.0;
  while (touching < 20000) {
    const int kind = touching % 4;
    const double ha = uniform(rng) < 0.05 ? 0.0 : (kind == 0 ? 1.5 * r : 2.4 * r * uniform(rng));
    const double hb = uniform(rng) < 0.05 ? 0.0 : (kind == 0 ? 1.5 * r : 2.4 * r * uniform(rng));
    Capsule a{Vec3::Zero(), random_unit(rng), ha, r};
    Capsule b{Vec3(unit(rng), unit(rng), unit(rng)) * 3.0 * r, random_unit(rng), hb,
              r * (kind == 0 ? 1.0 : 0.5 + uniform(rng))};
    if (kind == 1) {
      // Near a joint: b's end placed close to a's end, as the neighbours of a fiber joint.
      b.centre = a.centre + ha * a.axis + hb * b.axis + 0.5 * r * random_unit(rng) +
                 (a.radius + b.radius) * 0.9 * random_unit(rng);
    }
    if (kind == 2) {
      // Near-parallel, tilts 1e-9 to 1e-1 rad: the line branch and long chords.
      b.axis = (a.axis + std::pow(10.0, -9.0 + 8.0 * uniform(rng)) * random_unit(rng)).normalized();
    }
    const ContactGeometry g = segment_segment(a, b);
    const ContactGeometry o = reference::segment_segment(a, b);
    REQUIRE(g.touching == o.touching);
    if (!g.touching || g.overlap > 0.2 * r) continue;
    // A sphere against a cylinder side takes the closed-form chord since session 4, which
    // the session-3 code did not have (its general path differs from it by its own
    // quadrature error): tested against the exact integral below.
    const bool sphere_side = (a.half_length == 0.0 && std::abs(g.t) < 1.0) ||
                             (b.half_length == 0.0 && std::abs(g.s) < 1.0);
    if (sphere_side) continue;
    ++touching;
    side_side += g.pattern == ContactPattern::side_side;
    end_side += g.pattern == ContactPattern::end_side;
    end_end += g.pattern == ContactPattern::end_end;
    // Step 1 (closest points, normal, overlap) is unchanged: the same bits.
    REQUIRE(g.overlap == o.overlap);
    REQUIRE(g.normal == o.normal);
    REQUIRE(g.pattern == o.pattern);
    worst_length = std::max(worst_length, relative(g.line_length, o.line_length));
    worst_integral =
        std::max(worst_integral, relative(g.line_depth_integral, o.line_depth_integral));
    worst_point = std::max(worst_point, (g.point - o.point).norm() / r);
    worst_curvature = std::max({worst_curvature, std::abs(g.curvature_min - o.curvature_min) * r,
                                std::abs(g.curvature_max - o.curvature_max) * r});
    const NormalForce f = law.force(g), fo = law.force(o);
    line_branch += fo.line_contact;
    worst_force = std::max(worst_force, relative(f.force, fo.force));
    worst_stiffness = std::max(worst_stiffness, relative(f.stiffness, fo.stiffness));
  }
  INFO("worst relative differences: line_length "
       << worst_length << ", depth integral " << worst_integral << ", point/r " << worst_point
       << ", curvature*r " << worst_curvature << ", force " << worst_force << ", stiffness "
       << worst_stiffness);
  // Every pattern and both branches of the normal law are exercised.
  CHECK(side_side > 1000);
  CHECK(end_side > 1000);
  CHECK(end_end > 200);
  CHECK(line_branch > 200);
  // The chord ends are Newton roots stopped at 1e-12 (r_i + r_j); the depth is evaluated
  // from the same dot products in another order (a few ulps of r, ~1e-19 m, against
  // overlaps down to ~1e-9 r). The ends are then equal to ~1e-12 r, and the integral,
  // whose sensitivity to an end is the depth there (0), to round-off of its terms.
  // Bounds: 1e-9 relative, the brief's "far below the model's error" (the model's own
  // discretisation, the 4-point quadrature, is ~1e-7): a systematic change of the chord
  // would show at 1e-3 or more.
  CHECK(worst_length < 1e-9);
  CHECK(worst_integral < 1e-9);
  CHECK(worst_point < 1e-9);
  CHECK(worst_curvature < 1e-9);
  CHECK(worst_force < 1e-9);
  CHECK(worst_stiffness < 1e-9);
}

// A sphere (radius r_s) against the side of a cylinder (radius r_c) at overlap delta: the
// chord runs along the cylinder's axis through x0, where the depth sum is
//   g(lambda) = r_s + r_c - sqrt(rho_s^2 + lambda^2) - rho_c,  rho = r - delta/2,
// so its ends are +-L, L = sqrt((r_s + r_c - rho_c)^2 - rho_s^2), and its depth integral is
//   2 [(r_s + r_c - rho_c) L - (L sqrt(rho_s^2 + L^2) + rho_s^2 asinh(L/rho_s))/2],
// symmetric about x0 (the contact point). The closed form of segment_segment integrates it
// by 4-point Gauss-Legendre on each half: its error grows as (L/rho_s)^8 ~ (2 delta/r)^4,
// measured 1.2e-5 relative at delta = 0.2 r (the largest overlap tested) and 2e-10 at
// delta = 0.01 r; bounds 2e-5 and 1e-9. L and the point are exact to round-off.
TEST_CASE("segment_segment: a sphere against a cylinder side has the exact chord",
          "[contact][segment_segment][chord]") {
  const double r = 1.2e-3;
  for (const double rc_ratio : {0.5, 1.0, 2.0}) {
    for (const double depth : {0.001, 0.01, 0.05, 0.2}) {
      const double rc = rc_ratio * r, delta = depth * r;
      const Capsule sphere{Vec3(0.3 * r, 0.0, r + rc - delta), Vec3::UnitZ(), 0.0, r};
      const Capsule cylinder{Vec3::Zero(), Vec3::UnitX(), 4.0 * r, rc};
      for (const bool sphere_first : {true, false}) {
        const ContactGeometry g =
            sphere_first ? segment_segment(sphere, cylinder) : segment_segment(cylinder, sphere);
        REQUIRE(g.touching);
        const double rho_s = r - 0.5 * delta, rho_c = rc - 0.5 * delta;
        const double reach = r + rc - rho_c;
        const double half = std::sqrt(reach * reach - rho_s * rho_s);
        const double exact =
            2.0 * (reach * half - 0.5 * (half * std::sqrt(rho_s * rho_s + half * half) +
                                         rho_s * rho_s * std::asinh(half / rho_s)));
        INFO("r_c/r = " << rc_ratio << ", delta/r = " << depth << ", sphere first "
                        << sphere_first);
        CHECK(std::abs(g.line_length - 2.0 * half) < 1e-12 * half);
        const double bound = std::max(1e-12, 2e-5 * std::pow(depth, 2.5));
        CHECK(std::abs(g.line_depth_integral / exact - 1.0) < bound);
        // x0: on the line of centres, r_s - delta/2 from the sphere's centre.
        const Vec3 x0 = sphere.centre - rho_s * Vec3::UnitZ();
        CHECK((g.point - x0).norm() < 1e-12 * r);
      }
    }
  }
}
