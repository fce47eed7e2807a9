// The contact chord (segment_segment steps 3-4) against an independent oracle written from
// its definition (chord_oracle.h: bisection for the ends, a fine composite Gauss rule for
// the integrals, the curvature tensor diagonalised). Random touching pairs of element-like
// capsules (half length 0-2.4 r, as the paper's elements: 1.5 r), with every contact
// pattern, joints (an end of b at an end of a), spheres on cylinder sides, near-parallel
// pairs and deep and shallow overlaps.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "contact/geometry/segment_segment.h"
#include "contact/laws/kidokoro_normal.h"
#include "tests/contact/chord_oracle.h"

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

TEST_CASE("segment_segment: the chord agrees with its definition",
          "[contact][segment_segment][chord]") {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), uniform(0.0, 1.0);
  const double r = 1.2e-3;
  ContactMaterialPair material;
  material.youngs_modulus_i = material.youngs_modulus_j = 1e7;
  material.poisson_ratio_i = material.poisson_ratio_j = 0.3;
  const KidokoroNormal law{KidokoroNormal::Params(material)};
  int touching = 0, line_branch = 0, side_side = 0, end_side = 0, end_end = 0, sphere_side = 0;
  double worst_length = 0.0, worst_integral = 0.0, worst_point = 0.0, worst_force = 0.0,
         worst_stiffness = 0.0, worst_curvature = 0.0, worst_weight = 0.0, oracle_error = 0.0;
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
    if (!g.touching || g.overlap > 0.2 * r) continue;
    ++touching;
    side_side += g.pattern == ContactPattern::side_side;
    end_side += g.pattern == ContactPattern::end_side;
    end_end += g.pattern == ContactPattern::end_end;
    sphere_side += (a.half_length == 0.0 && std::abs(g.t) < 1.0) ||
                   (b.half_length == 0.0 && std::abs(g.s) < 1.0);
    const Vec3 p = axis_point(a, g.s);
    const oracle::Chord o = oracle::contact_chord(a, b, p, g.normal, g.overlap);
    if (touching % 10 == 0) {
      // The oracle's own error: the same with twice as many sub-intervals.
      const oracle::Chord fine = oracle::contact_chord(a, b, p, g.normal, g.overlap, 32);
      oracle_error =
          std::max({oracle_error, relative(o.line_depth_integral, fine.line_depth_integral),
                    (o.point - fine.point).norm() / r});
    }
    worst_length = std::max(worst_length, relative(g.line_length, o.line_length));
    worst_integral =
        std::max(worst_integral, relative(g.line_depth_integral, o.line_depth_integral));
    worst_point = std::max(worst_point, (g.point - o.point).norm() / r);
    worst_weight = std::max({worst_weight, std::abs(g.cap_weight_i - o.cap_weight_i),
                             std::abs(g.cap_weight_j - o.cap_weight_j)});
    worst_curvature = std::max({worst_curvature, std::abs(g.curvature_min - o.curvature_min) * r,
                                std::abs(g.curvature_max - o.curvature_max) * r});
    ContactGeometry exact = g;
    exact.line_length = o.line_length;
    exact.line_depth_integral = o.line_depth_integral;
    exact.point = o.point;
    exact.cap_weight_i = o.cap_weight_i;
    exact.cap_weight_j = o.cap_weight_j;
    exact.curvature_min = o.curvature_min;
    exact.curvature_max = o.curvature_max;
    const NormalForce f = law.force(g), fo = law.force(exact);
    line_branch += fo.line_contact;
    worst_force = std::max(worst_force, relative(f.force, fo.force));
    worst_stiffness = std::max(worst_stiffness, relative(f.stiffness, fo.stiffness));
  }
  INFO("worst relative differences: line_length "
       << worst_length << ", depth integral " << worst_integral << ", point/r " << worst_point
       << ", cap weight " << worst_weight << ", curvature*r " << worst_curvature << ", force "
       << worst_force << ", stiffness " << worst_stiffness << "; oracle error " << oracle_error
       << "; side_side " << side_side << ", end_side " << end_side << ", end_end " << end_end
       << ", sphere_side " << sphere_side << ", line branch " << line_branch);
  // Every pattern and both branches of the normal law are exercised.
  CHECK(side_side > 1000);
  CHECK(end_side > 1000);
  CHECK(end_end > 200);
  CHECK(sphere_side > 200);
  CHECK(line_branch > 200);
  // The oracle's own error, from the same rule on twice as many sub-intervals: round-off
  // (the integrand is analytic on each sub-interval and 10-point Gauss converges as
  // rho^-20), measured 1.9e-14.
  CHECK(oracle_error < 1e-12);
  // segment_segment's chord ends are Newton roots stopped at 1e-12 (r_i + r_j), its
  // integrals closed forms or Gauss rules chosen for a relative error below ~1e-12
  // (root_integrals), so it should agree with the definition to ~1e-11 after the
  // round-off of the depth (a difference of terms ~r against overlaps down to ~1e-5 r
  // here). Measured: line_length 9.8e-13, depth integral 9.9e-12, point 5.9e-12 r, cap
  // weight 1.2e-11, curvature 1.2e-11/r, force and stiffness 1.0e-10 (through the
  // elliptic factor's sensitivity to K_min/K_max). Bounds: 1e-9, the brief's "far below
  // the model's error" (session 4's 4-point rule was 3e-4 off in the depth integral and
  // 5e-6 in the force on this sample): a systematic change would show at 1e-6 or more.
  CHECK(worst_length < 1e-9);
  CHECK(worst_integral < 1e-9);
  CHECK(worst_point < 1e-9);
  CHECK(worst_weight < 1e-9);
  CHECK(worst_curvature < 1e-9);
  CHECK(worst_force < 1e-9);
  CHECK(worst_stiffness < 1e-9);
}

// A sphere (radius r_s) against the side of a cylinder (radius r_c) at overlap delta: the
// chord runs along the cylinder's axis through x0, where the depth sum is
//   g(lambda) = r_s + r_c - sqrt(rho_s^2 + lambda^2) - rho_c,  rho = r - delta/2,
// so its ends are +-L, L = sqrt((r_s + r_c - rho_c)^2 - rho_s^2), and its depth integral is
//   2 [(r_s + r_c - rho_c) L - (L sqrt(rho_s^2 + L^2) + rho_s^2 asinh(L/rho_s))/2],
// symmetric about x0 (the contact point). segment_segment integrates it in closed form too
// (root_integrals), so they agree to round-off: the integral, ~L delta, is a difference of
// terms ~L r, each exact to a few ulps, so its relative round-off is ~1e-16 r/delta times
// the ~10 terms; measured 1.2e-12 at delta = 0.001 r, 6e-13 at 0.01 r, below 1e-13 beyond
// 0.05 r; bound 1e-14 r/delta. (Session 4's 4-point Gauss rule was 1.2e-5 off at 0.2 r.)
// L and the point are exact to round-off.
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
        const double bound = 1e-14 / depth;
        CHECK(std::abs(g.line_depth_integral / exact - 1.0) < bound);
        // x0: on the line of centres, r_s - delta/2 from the sphere's centre.
        const Vec3 x0 = sphere.centre - rho_s * Vec3::UnitZ();
        CHECK((g.point - x0).norm() < 1e-12 * r);
      }
    }
  }
}
