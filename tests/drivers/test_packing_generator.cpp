// The random initial packing of the triaxial test (drivers/packing_generator.h): counts and
// element geometry, no overlap (brute force with an independent segment distance), inside
// the cube, the solid fraction, reproducibility, isotropy and the errors.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/capsule.h"
#include "drivers/packing_generator.h"
#include "fiber/fiber_builder.h"

using namespace fiberdem;
using Catch::Matchers::Contains;

namespace {

// Relative round-off of a few products, a cube root and a cube (each a few ulp).
constexpr double kRoundOff = 1e-14;

struct Segment {
  Vec3 p, q;
};

Segment axis_segment(const ElementStore& s, std::size_t i) {
  const Vec3 half = s.half_length[i] * body_axis(s.orientation[i]);
  return {s.position[i] - half, s.position[i] + half};
}

double point_segment_distance(const Vec3& x, const Segment& g) {
  const Vec3 u = g.q - g.p;
  const double uu = u.squaredNorm();
  const double t = uu > 0.0 ? std::clamp((x - g.p).dot(u) / uu, 0.0, 1.0) : 0.0;
  return (x - (g.p + t * u)).norm();
}

// Exact segment distance, by a different route than the generator's clamped-parameter
// method: the minimum of the convex distance over the parameter square is either the
// stationary point of the two infinite lines (when both parameters fall inside) or on an
// edge of the square, i.e. an end point of one segment against the other segment.
double segment_distance(const Segment& a, const Segment& b) {
  double best = std::min({point_segment_distance(a.p, b), point_segment_distance(a.q, b),
                          point_segment_distance(b.p, a), point_segment_distance(b.q, a)});
  const Vec3 u = a.q - a.p, v = b.q - b.p, w = a.p - b.p;
  const Vec3 n = u.cross(v);
  const double nn = n.squaredNorm();
  if (nn > 1e-20 * u.squaredNorm() * v.squaredNorm()) {
    // Cramer's rule on the normal equations of min |w + s u - t v|^2.
    const double s = (v.cross(w)).dot(n) / nn;
    const double t = (u.cross(w)).dot(n) / nn;
    if (s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0)
      best = std::min(best, (w + s * u - t * v).norm());
  }
  return best;
}

PackingSpec spec_for(double aspect_ratio, int count, double fraction, std::uint64_t seed) {
  PackingSpec s;
  s.diameter = 2.4e-3;
  s.aspect_ratio = aspect_ratio;
  s.elements_per_fiber = auto_element_count(aspect_ratio);
  s.fiber_count = count;
  s.solid_fraction = fraction;
  s.density = 1261.0;
  s.seed = seed;
  return s;
}

double fiber_volume(const PackingSpec& s) {
  const double lc = (s.aspect_ratio - 1.0) * s.diameter / s.elements_per_fiber;
  return fiber_solid_volume(0.5 * s.diameter, lc, s.elements_per_fiber);
}

}  // namespace

TEST_CASE("test helper: segment distance on hand-computed cases", "[drivers][packing]") {
  // Exact up to round-off of unit-size coordinates.
  const double tol = 1e-15;
  const Segment x{{0, 0, 0}, {1, 0, 0}};
  CHECK(std::abs(segment_distance(x, {{0.5, -1, 0.3}, {0.5, 1, 0.3}}) - 0.3) < tol);    // crossing
  CHECK(std::abs(segment_distance(x, {{0.2, 0.4, 0}, {0.9, 0.4, 0}}) - 0.4) < tol);     // parallel
  CHECK(std::abs(segment_distance(x, {{3, 0, 0}, {4, 0, 0}}) - 2.0) < tol);             // collinear
  CHECK(std::abs(segment_distance(x, {{2, 1, 0}, {2, 1, 0}}) - std::sqrt(2.0)) < tol);  // point
  // Skew, closest points at an end of one segment: (1,0,0) to the line x = 2 - z, y = 0.5.
  CHECK(std::abs(segment_distance(x, {{2, 0.5, 0}, {1.5, 0.5, 0.5}}) - std::sqrt(0.75)) < tol);
}

TEST_CASE("packing: fiber count, elements, radius and half lengths", "[drivers][packing]") {
  // The paper's case: 550 fibers of AR 25, d = 2.4 mm, 10 elements, initial fraction 0.05.
  PackingSpec spec = spec_for(25.0, 550, 0.05, 1);
  REQUIRE(spec.elements_per_fiber == 10);
  const Packing p = generate_packing(spec);
  const ElementStore& s = p.elements;
  REQUIRE(s.fiber_count() == 550);
  REQUIRE(s.size() == 5500);
  CHECK(p.attempts >= 550);
  const double r = 1.2e-3, half = 0.5 * 24.0 * 2.4e-3 / 10.0;
  for (std::size_t f = 0; f < s.fiber_count(); ++f) {
    INFO("fiber " << f);
    REQUIRE(s.first[f] == 10 * f);
    const Vec3 a0 = body_axis(s.orientation[s.first[f]]);
    for (std::size_t i = s.first[f]; i < s.first[f + 1]; ++i) {
      CHECK(s.fiber[i] == static_cast<std::int32_t>(f));
      CHECK(s.radius[i] == r);
      CHECK(s.half_length[i] == Approx(half).epsilon(kRoundOff));
      CHECK(s.velocity[i] == Vec3::Zero());
      CHECK(s.angular_velocity[i] == Vec3::Zero());
      CHECK(s.fixed[i] == 0);
      // Straight: one axis, and each element's end is the next one's start (a joint).
      CHECK((body_axis(s.orientation[i]) - a0).norm() < 1e-14);  // a few ulp of a unit vector
      if (i + 1 < s.first[f + 1])
        CHECK((axis_segment(s, i).q - axis_segment(s, i + 1).p).norm() < 1e-15);  // ulps of 0.1 m
    }
  }
}

TEST_CASE("packing: fiber count from total_mass, and the spec of a config", "[drivers][packing]") {
  FibersConfig f;
  f.diameter = 2.4e-3;
  f.aspect_ratio = 25.0;
  f.elements_per_fiber = 0;  // auto -> 10
  const double rho = 1261.0;
  const double one = rho * fiber_solid_volume(1.2e-3, 24.0 * 2.4e-3 / 10.0, 10);
  f.count = 17;
  CHECK(fiber_count_for(f, rho) == 17);
  f.count.reset();
  f.total_mass = 123.4 * one;
  CHECK(fiber_count_for(f, rho) == 123);  // rounded to nearest
  f.total_mass = 123.6 * one;
  CHECK(fiber_count_for(f, rho) == 124);
  f.total_mass = 0.3 * one;
  CHECK(fiber_count_for(f, rho) == 1);  // never fewer than one fiber
  // elements_per_fiber changes Lc but not the fiber volume (joints shared), so not the count.
  f.elements_per_fiber = 3;
  f.total_mass = 550.3 * one;
  CHECK(fiber_count_for(f, rho) == 550);

  ExperimentConfig c;
  c.experiment = ExperimentKind::triaxial;
  c.seed = 42;
  c.material.density = rho;
  c.fibers = f;
  c.fibers.elements_per_fiber = 0;
  c.triaxial.initial_solid_fraction = 0.04;
  const PackingSpec s = packing_spec(c);
  CHECK(s.diameter == 2.4e-3);
  CHECK(s.aspect_ratio == 25.0);
  CHECK(s.elements_per_fiber == 10);
  CHECK(s.fiber_count == 550);
  CHECK(s.solid_fraction == 0.04);
  CHECK(s.density == rho);
  CHECK(s.seed == 42);
  const Packing p = generate_packing(s);
  double mass = 0.0;
  for (double m : p.elements.mass)
    mass += m;
  // The builder gives each fiber the mass rho * fiber_solid_volume (joint spheres counted
  // once), so the packing weighs count fiber masses (to summation round-off), which is
  // total_mass to within half a fiber.
  CHECK(mass == Approx(550.0 * one).epsilon(1e-12));
  CHECK(std::abs(mass - *c.fibers.total_mass) <= 0.5 * one);
}

TEST_CASE("packing: no overlap and inside the cube, several seeds and aspect ratios",
          "[drivers][packing]") {
  struct Case {
    double aspect_ratio, fraction;
    int count;
  };
  // Up to 3/4 of the jamming fractions of docs/packing.md, so that fibers crowd.
  const Case cases[] = {{1.0, 0.25, 300}, {2.0, 0.22, 300}, {10.0, 0.1, 200}, {25.0, 0.05, 200}};
  for (const Case& k : cases)
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      INFO("AR " << k.aspect_ratio << " fraction " << k.fraction << " seed " << seed);
      const PackingSpec spec = spec_for(k.aspect_ratio, k.count, k.fraction, seed);
      const Packing p = generate_packing(spec);
      const ElementStore& s = p.elements;
      REQUIRE(s.fiber_count() == static_cast<std::size_t>(k.count));
      const double d = spec.diameter, r = 0.5 * d, L = p.box_side;
      const double gap = kPackingClearance * d;
      std::vector<Segment> seg(s.size());
      for (std::size_t i = 0; i < s.size(); ++i)
        seg[i] = axis_segment(s, i);
      // Inside: every axis end at least r (plus the clearance, less round-off of the
      // builder's positions, ~1e-17 m) from each face.
      double wall = 1e300;
      for (const Segment& g : seg)
        for (const Vec3& x : {g.p, g.q})
          wall = std::min({wall, x.minCoeff(), L - x.maxCoeff()});
      CHECK(wall >= r);
      CHECK(wall >= r + gap * (1.0 - 1e-6));
      double closest = 1e300;
      for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = i + 1; j < s.size(); ++j)
          if (s.fiber[i] != s.fiber[j])
            closest = std::min(closest, segment_distance(seg[i], seg[j]));
      CHECK(closest >= d);
      // The clearance holds too (1e-6 of it: round-off of the builder and of both distances).
      CHECK(closest >= d + gap * (1.0 - 1e-6));
    }
}

TEST_CASE("packing: the box side gives the requested solid fraction", "[drivers][packing]") {
  for (const PackingSpec& spec :
       {spec_for(25.0, 550, 0.05, 1), spec_for(1.0, 100, 0.2, 1), spec_for(4.0, 300, 0.2, 1)}) {
    INFO("AR " << spec.aspect_ratio);
    const Packing p = generate_packing(spec);
    const double L = p.box_side;
    CHECK(L == packing_box_side(spec));
    CHECK(spec.fiber_count * fiber_volume(spec) / (L * L * L) ==
          Approx(spec.solid_fraction).epsilon(kRoundOff));
    CHECK(p.solid_fraction == Approx(spec.solid_fraction).epsilon(kRoundOff));
    // The same formula from the built elements: their Lc differ from the spec's by
    // round-off, and the sum runs over up to 5500 terms (bound n eps = 6e-13; measured 6e-15).
    CHECK(packing_solid_fraction(p.elements, L) == Approx(spec.solid_fraction).epsilon(1e-12));
  }

  // Eight fibers placed by hand in the unit cube, one in each octant (centres at 1/4 and 3/4,
  // axes along x, y, z in turn): d = 0.1, tip-to-tip 0.4 (AR 4), 2 elements.
  // One fiber: cylinder pi (0.05)^2 0.3 = 9 pi/12000, one sphere (4/3) pi (0.05)^3 =
  // 2 pi/12000, total 11 pi/12000; eight of them in a volume of 1: 11 pi/1500.
  ElementStore s;
  for (int k = 0; k < 8; ++k) {
    const Vec3 centre(0.25 + 0.5 * (k & 1), 0.25 + 0.5 * ((k >> 1) & 1), 0.25 + 0.5 * (k >> 2));
    const Vec3 dir = (k % 3 == 0) ? Vec3::UnitX() : (k % 3 == 1) ? Vec3::UnitY() : Vec3::UnitZ();
    add_straight_fiber(s, centre - 0.2 * dir, centre + 0.2 * dir, 0.1, 2, 1000.0);
  }
  REQUIRE(s.fiber_count() == 8);
  // The builder's Lc = (|end - start| - d)/2 carries a few ulp of round-off.
  CHECK(packing_solid_fraction(s, 1.0) ==
        Approx(11.0 * std::numbers::pi / 1500.0).epsilon(kRoundOff));
  // In a cube of side 2 the fraction is one eighth of that.
  CHECK(packing_solid_fraction(s, 2.0) ==
        Approx(11.0 * std::numbers::pi / 12000.0).epsilon(kRoundOff));
}

TEST_CASE("packing: reproducible for a seed, different for another", "[drivers][packing]") {
  const Packing a = generate_packing(spec_for(10.0, 300, 0.08, 7));
  const Packing b = generate_packing(spec_for(10.0, 300, 0.08, 7));
  const Packing c = generate_packing(spec_for(10.0, 300, 0.08, 8));
  REQUIRE(a.elements.size() == b.elements.size());
  CHECK(a.attempts == b.attempts);
  bool identical = true;
  for (std::size_t i = 0; i < a.elements.size(); ++i)
    identical = identical && a.elements.position[i] == b.elements.position[i] &&
                a.elements.orientation[i].coeffs() == b.elements.orientation[i].coeffs();
  CHECK(identical);  // bit for bit
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.elements.size(); ++i)
    same += a.elements.position[i] == c.elements.position[i] ? 1 : 0;
  CHECK(same == 0);  // another seed moves every element
}

namespace {

// Sums of the orientation moments of the fibers of several packings.
struct DirectionMoments {
  double n = 0.0;
  double abs_mean[3] = {}, second[3][3] = {}, fourth[3] = {}, mixed[3] = {};

  void add(const ElementStore& s) {
    for (std::size_t f = 0; f < s.fiber_count(); ++f) {
      const Vec3 a = body_axis(s.orientation[s.first[f]]);
      n += 1.0;
      for (int k = 0; k < 3; ++k) {
        const int j = (k + 1) % 3;
        abs_mean[k] += std::abs(a[k]);
        second[k][k] += a[k] * a[k];
        second[k][j] += a[k] * a[j];
        fourth[k] += std::pow(a[k], 4);
        mixed[k] += a[k] * a[k] * a[j] * a[j];
      }
    }
  }

  // Moments of a uniform direction a, and the variance of each sampled quantity:
  //   |a_k|        mean 1/2,  variance 1/12 (|a_k| is uniform on [0, 1])
  //   a_k^2        mean 1/3,  variance 1/5 - 1/9 = 4/45
  //   a_j a_k      mean 0,    variance 1/15
  //   a_k^4        mean 1/5,  variance 1/9 - 1/25 = 16/225
  //   a_j^2 a_k^2  mean 1/15, variance 1/105 - 1/225 = 8/1575
  // A bias with the symmetry of the cube (towards the faces or the diagonals: what walls or
  // a bad sampler give) leaves the second moments at I/3, so the first and fourth moments
  // are the ones that catch it. Tolerance: 4 standard errors of the mean over n fibers,
  // which a correct generator exceeds with probability 6e-5 per check.
  void check_isotropic() const {
    auto tol = [this](double variance) { return 4.0 * std::sqrt(variance / n); };
    for (int k = 0; k < 3; ++k) {
      INFO("axis " << k << ", " << n << " fibers");
      const int j = (k + 1) % 3;
      CHECK(std::abs(abs_mean[k] / n - 0.5) < tol(1.0 / 12.0));
      CHECK(std::abs(second[k][k] / n - 1.0 / 3.0) < tol(4.0 / 45.0));
      CHECK(std::abs(second[k][j] / n) < tol(1.0 / 15.0));
      CHECK(std::abs(fourth[k] / n - 0.2) < tol(16.0 / 225.0));
      CHECK(std::abs(mixed[k] / n - 1.0 / 15.0) < tol(8.0 / 1575.0));
    }
  }
};

}  // namespace

TEST_CASE("packing: orientations are isotropic", "[drivers][packing]") {
  SECTION("dilute, box 25 fiber lengths wide") {
    // Every direction fits and rejections are rare. Normalising a point of the cube without
    // rejecting its corners would give E|a_k| = 0.516 and E[a_j^2 a_k^2] = 0.076 here,
    // 8 and 19 standard errors off.
    PackingSpec spec = spec_for(10.0, 20000, 0.01, 3);
    spec.elements_per_fiber = 1;
    DirectionMoments m;
    m.add(generate_packing(spec).elements);
    m.check_isotropic();
  }
  SECTION("the paper's case, box 2.4 fiber lengths wide, 20 seeds") {
    // Rejections are frequent (12 attempts per fiber) and the walls are near. Drawing a new
    // direction at every attempt gave E[a_j^2 a_k^2] 9 standard errors below 1/15 here
    // (fibers parallel to a face find room more easily).
    DirectionMoments m;
    for (std::uint64_t seed = 1; seed <= 20; ++seed)
      m.add(generate_packing(spec_for(25.0, 550, 0.05, seed)).elements);
    m.check_isotropic();
  }
}

TEST_CASE("packing: impossible requests throw PackingError", "[drivers][packing]") {
  // AR 25 at 0.5: far above the jamming fraction. 1500 fibers make the cube 1.6 fiber
  // lengths wide, so the fiber itself fits; placement must stop when it jams.
  PackingSpec jam = spec_for(25.0, 1500, 0.5, 1);
  jam.max_attempts_per_fiber = 20000;  // enough to jam, keeps the test short
  CHECK_THROWS_AS(generate_packing(jam), PackingError);
  CHECK_THROWS_WITH(generate_packing(jam), Contains("initial_solid_fraction") &&
                                               Contains("of 1500 fibers") &&
                                               Contains("aspect ratio 25") && Contains("jams"));

  // One fiber of AR 25 at 0.05: the cube (7.3 d) is shorter than the fiber even diagonally.
  CHECK_THROWS_WITH(
      generate_packing(spec_for(25.0, 1, 0.05, 1)),
      Contains("does not fit") && Contains("initial_solid_fraction") && Contains("fibers.count"));

  // Twelve fibers: the cube (0.67 fiber lengths) takes a fiber only near its diagonals, and
  // a few fill those; the message says the cube is the problem.
  CHECK_THROWS_WITH(generate_packing(spec_for(25.0, 12, 0.05, 1)),
                    Contains("longer than the cube side") && Contains("fibers.count"));

  // A sphere of several elements.
  PackingSpec sphere = spec_for(1.0, 10, 0.1, 1);
  sphere.elements_per_fiber = 2;
  CHECK_THROWS_WITH(generate_packing(sphere), Contains("elements_per_fiber"));
}
