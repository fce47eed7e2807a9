// Segment-segment contact geometry: closest points against brute-force minimisation,
// the degenerate configurations (parallel, collinear, meeting axes, spheres), the contact
// chord of parallel rods against its closed form, and the continuity of the contact point
// as the crossing angle passes through zero.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "contact/geometry/segment_segment.h"

using namespace fiberdem;

namespace {

// Independent point-to-segment distance for the brute force (clamped projection).
double point_segment_distance(const Capsule& c, const Vec3& x) {
  const double u = std::clamp((x - c.centre).dot(c.axis), -c.half_length, c.half_length);
  return (x - c.centre - u * c.axis).norm();
}

// Brute force: phi(u) = distance from the point at u on a's axis to segment b is convex in
// u (distance to a convex set along a line). A dense scan of 65 points brackets the
// minimum to one spacing; golden-section search refines it to round-off.
double brute_force_distance(const Capsule& a, const Capsule& b) {
  const auto phi = [&](double u) { return point_segment_distance(b, a.centre + u * a.axis); };
  const double h = a.half_length;
  if (h == 0.0) return phi(0.0);
  constexpr int samples = 64;
  double best = std::numeric_limits<double>::infinity(), best_u = 0.0;
  for (int k = 0; k <= samples; ++k) {
    const double u = -h + 2.0 * h * k / samples;
    const double value = phi(u);
    if (value < best) best = value, best_u = u;
  }
  double lo = std::max(-h, best_u - 2.0 * h / samples),
         hi = std::min(h, best_u + 2.0 * h / samples);
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
  double f1 = phi(x1), f2 = phi(x2);
  for (int iteration = 0; iteration < 90; ++iteration) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - golden * (hi - lo), f1 = phi(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + golden * (hi - lo), f2 = phi(x2);
    }
    best = std::min({best, f1, f2});
  }
  return best;
}

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  return Vec3(normal(rng), normal(rng), normal(rng)).normalized();
}

// The unit vector at angle theta from d, turned about a random axis normal to d.
Vec3 tilted(const Vec3& d, double theta, std::mt19937_64& rng) {
  const Vec3 axis = d.cross(random_unit(rng)).normalized();
  return (Eigen::AngleAxisd(theta, axis) * d).normalized();
}

}  // namespace

TEST_CASE(
    "segment_segment: closest axis points agree with brute-force minimisation on 1.2e5 random "
    "pairs",
    "[contact][segment_segment]") {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), length(0.0, 1.0), uniform(0.0, 1.0);
  const char* names[] = {"general",   "exactly parallel", "nearly parallel (1e-9..1e-3 rad)",
                         "collinear", "touching/meeting", "zero-length"};
  constexpr int kinds = 6, per_kind = 20000;
  double worst_excess[kinds] = {}, worst_abs[kinds] = {};
  int checked = 0;
  for (int kind = 0; kind < kinds; ++kind) {
    for (int n = 0; n < per_kind; ++n) {
      Capsule a{Vec3(unit(rng), unit(rng), unit(rng)), random_unit(rng), length(rng), 0.05};
      Capsule b{Vec3(unit(rng), unit(rng), unit(rng)), random_unit(rng), length(rng), 0.03};
      const double sign = uniform(rng) < 0.5 ? -1.0 : 1.0;
      switch (kind) {
        case 0:
          if (n % 20 == 0) a.half_length = 0.0;  // a few spheres mixed in
          break;
        case 1:
          b.axis = sign * a.axis;
          break;
        case 2:
          b.axis = sign * tilted(a.axis, std::pow(10.0, -9.0 + 6.0 * uniform(rng)), rng);
          break;
        case 3:
          b.axis = sign * a.axis;
          b.centre = a.centre + 3.0 * unit(rng) * a.axis;
          break;
        case 4: {
          // b passes through a point of a (at an end one time in four, and b's end on a
          // one time in four): distance zero up to round-off.
          const double u = n % 4 == 0 ? sign * a.half_length : a.half_length * unit(rng);
          const double t = n % 4 == 1 ? sign * b.half_length : b.half_length * unit(rng);
          b.centre = a.centre + u * a.axis - t * b.axis;
          break;
        }
        case 5:
          if (n % 3 != 1) a.half_length = 0.0;
          if (n % 3 != 0) b.half_length = 0.0;
          break;
      }
      const AxisParameters p = closest_axis_parameters(a, b);
      REQUIRE(std::abs(p.s) <= 1.0);  // the points lie on the segments
      REQUIRE(std::abs(p.t) <= 1.0);
      const double ours = (axis_point(b, p.t) - axis_point(a, p.s)).norm();
      const double brute = brute_force_distance(a, b);
      // Coordinates are O(1): both distances carry round-off of a few 1e-16; the
      // golden-section value is an upper bound of the true minimum, found to round-off.
      // 1e-12 leaves four orders of margin. (Near-parallel: the cross-product form of the
      // line parameter errs by ~eps/sin(theta) in u, which moves the distance by
      // (du sin(theta))^2/d or du sin(theta) at most: ~1e-16.)
      REQUIRE(ours <= brute + 1e-12);
      worst_excess[kind] = std::max(worst_excess[kind], ours - brute);
      worst_abs[kind] = std::max(worst_abs[kind], std::abs(ours - brute));
      // segment_segment reports the same points and overlap = r_a + r_b - distance.
      const ContactGeometry g = segment_segment(a, b);
      REQUIRE(g.s == p.s);
      REQUIRE(g.t == p.t);
      REQUIRE(g.overlap == Approx(a.radius + b.radius - ours).margin(1e-15));
      ++checked;
    }
  }
  for (int kind = 0; kind < kinds; ++kind) {
    WARN("segment_segment vs brute force, " << names[kind]
                                            << ": max(ours - brute) = " << worst_excess[kind]
                                            << ", max |ours - brute| = " << worst_abs[kind]);
  }
  CHECK(checked == kinds * per_kind);
}

TEST_CASE(
    "segment_segment: touching capsules: normal, overlap, chord and point are consistent and "
    "symmetric",
    "[contact][segment_segment]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), uniform(0.0, 1.0);
  const double r = 1.2e-3;
  int touching = 0;
  while (touching < 5000) {
    const double ha = uniform(rng) < 0.1 ? 0.0 : 2.4 * r * uniform(rng);
    const double hb = uniform(rng) < 0.1 ? 0.0 : 2.4 * r * uniform(rng);
    Capsule a{Vec3::Zero(), random_unit(rng), ha, r};
    Capsule b{Vec3(unit(rng), unit(rng), unit(rng)) * 4.0 * r, random_unit(rng), hb,
              r * (0.5 + uniform(rng))};
    if (touching % 10 == 0) b.axis = (a.axis + 1e-6 * random_unit(rng)).normalized();
    const ContactGeometry g = segment_segment(a, b);
    if (!g.touching || g.overlap > 0.2 * r) continue;
    ++touching;
    const Vec3 p = axis_point(a, g.s), q = axis_point(b, g.t);
    // Unit normal along Q - P, to round-off of the O(r) coordinates (~1e-16 relative).
    REQUIRE(g.normal.norm() == Approx(1.0).margin(1e-14));
    REQUIRE(g.normal.dot(q - p) == Approx((q - p).norm()).margin(1e-15));
    REQUIRE(g.overlap == Approx(a.radius + b.radius - (q - p).norm()).margin(1e-16));
    // The chord: the depth can nowhere exceed the overlap (triangle inequality), so its
    // integral is at most l delta (1e-12 relative: the quadrature's round-off).
    REQUIRE(g.line_length > 0.0);
    REQUIRE(g.line_depth_integral > 0.0);
    REQUIRE(g.line_depth_integral <= g.line_length * g.overlap * (1.0 + 1e-12));
    // The contact point lies inside both capsules (depth sum > 0 at the load centre).
    const double depth =
        a.radius + b.radius - distance_to_axis(a, g.point) - distance_to_axis(b, g.point);
    REQUIRE(depth > 0.0);
    REQUIRE(g.cap_weight_i >= 0.0);
    REQUIRE(g.cap_weight_i <= 1.0);
    REQUIRE(g.cap_weight_j >= 0.0);
    REQUIRE(g.cap_weight_j <= 1.0);
    REQUIRE(g.curvature_min >= 0.0);
    REQUIRE(g.curvature_min <= g.curvature_max);
    REQUIRE((g.lever_i - (g.point - a.centre)).norm() == 0.0);
    REQUIRE((g.lever_j - (g.point - b.centre)).norm() == 0.0);

    // Swapping the bodies gives the same contact seen from the other side. The chord is
    // found by iterations stopped at 1e-12 of the radii, hence the tolerances.
    const ContactGeometry s = segment_segment(b, a);
    REQUIRE(s.overlap == Approx(g.overlap).margin(1e-16));
    REQUIRE((s.normal + g.normal).norm() <= 1e-12);
    REQUIRE((s.point - g.point).norm() <= 1e-9 * r);
    REQUIRE(s.line_length == Approx(g.line_length).epsilon(1e-9));
    REQUIRE(s.line_depth_integral == Approx(g.line_depth_integral).epsilon(1e-9));
    REQUIRE(s.curvature_min == Approx(g.curvature_min).epsilon(1e-9).margin(1e-9 / r));
    REQUIRE(s.curvature_max == Approx(g.curvature_max).epsilon(1e-9));
  }
}

TEST_CASE("segment_segment: axes that meet get a deterministic normal perpendicular to both",
          "[contact][segment_segment]") {
  const double r = 1.0e-3, h = 3.0e-3;
  // Crossing through one point: distance 0, overlap r_a + r_b.
  const Capsule a{Vec3(0.1, 0.2, 0.3), Vec3(1, 1, 0).normalized(), h, r};
  const Capsule b{Vec3(0.1, 0.2, 0.3), Vec3(0, 1, 1).normalized(), h, 0.5 * r};
  const ContactGeometry g = segment_segment(a, b);
  CHECK(g.touching);
  CHECK(g.overlap == Approx(1.5 * r).epsilon(1e-15));
  CHECK(std::abs(g.normal.dot(a.axis)) < 1e-15);  // exact construction from a x b
  CHECK(std::abs(g.normal.dot(b.axis)) < 1e-15);
  CHECK(g.normal.norm() == Approx(1.0).epsilon(1e-15));
  const ContactGeometry again = segment_segment(a, b);
  CHECK((again.normal - g.normal).norm() == 0.0);
  // Coincident parallel axes: any direction normal to the axis, always the same one.
  const Capsule c{Vec3(0.1, 0.2, 0.3) + 0.5 * h * a.axis, a.axis, h, r};
  const ContactGeometry p = segment_segment(a, c);
  CHECK(std::abs(p.normal.dot(a.axis)) < 1e-15);
  // Coordinates ~0.3 m: the two axes coincide only to ~1e-16 m.
  CHECK(p.overlap == Approx(2.0 * r).margin(1e-15));
  CHECK(p.s == Approx(0.25).margin(1e-12));  // the middle of the overlap [-h/2, h] of a
}

TEST_CASE("segment_segment: zero-length segments are spheres", "[contact][segment_segment]") {
  const double ra = 1.2e-3, rb = 0.8e-3, delta = 3.0e-5;
  const Vec3 direction = Vec3(1, -2, 2).normalized();
  const Capsule a{Vec3(0.01, 0.02, 0.03), Vec3::UnitX(), 0.0, ra};
  const Capsule b{a.centre + (ra + rb - delta) * direction, Vec3::UnitY(), 0.0, rb};
  const ContactGeometry g = segment_segment(a, b);
  CHECK(g.touching);
  CHECK(g.pattern == ContactPattern::end_end);
  // Closed forms; coordinates ~0.03 m carry ~1e-17 m of round-off, i.e. 1e-12 of delta.
  CHECK(g.overlap == Approx(delta).epsilon(1e-10));
  CHECK((g.normal - direction).norm() < 1e-12);
  CHECK((g.point - (a.centre + (ra - 0.5 * g.overlap) * direction)).norm() < 1e-15);
  CHECK(g.cap_weight_i == 1.0);
  CHECK(g.cap_weight_j == 1.0);
  // Two spheres: relative curvature 1/ra + 1/rb in every direction (1e-12: round-off of the
  // tangent-plane eigenvalue formulas).
  CHECK(g.curvature_min == Approx(1 / ra + 1 / rb).epsilon(1e-12));
  CHECK(g.curvature_max == Approx(1 / ra + 1 / rb).epsilon(1e-12));

  // A sphere on a cylinder side: pattern end-side, the sphere's closest point is its centre.
  const Capsule rod{Vec3::Zero(), Vec3::UnitX(), 5.0 * ra, ra};
  const Capsule ball{Vec3(0.3 * ra, 0.0, ra + rb - delta), Vec3::UnitZ(), 0.0, rb};
  const ContactGeometry e = segment_segment(rod, ball);
  CHECK(e.pattern == ContactPattern::end_side);
  CHECK(e.s == Approx(0.3 / 5.0).epsilon(1e-14));
  CHECK(e.t == 0.0);
  CHECK(e.overlap == Approx(delta).epsilon(1e-10));
  CHECK((e.normal - Vec3::UnitZ()).norm() < 1e-14);
}

TEST_CASE(
    "segment_segment: parallel rods: the chord is the axis overlap plus the cap ends, centred on "
    "it",
    "[contact][segment_segment]") {
  // Two parallel rods staggered along x, a's right end over b's middle part. Beyond a's end
  // only a's cap recedes: depth r_a + delta/2 - sqrt((r_a - delta/2)^2 + e^2) vanishes at
  // e = sqrt(2 r_a delta) exactly; likewise beyond b's left end. Between, the depth is delta.
  const double ra = 1.2e-3, rb = 0.9e-3, h = 2.4 * ra, delta = 0.01 * ra;
  const double overlap_length = 1.3 * h;  // axial overlap of the two axes
  const Capsule a{Vec3::Zero(), Vec3::UnitX(), h, ra};
  const Capsule b{Vec3(2.0 * h - overlap_length, 0.0, ra + rb - delta), -Vec3::UnitX(), h, rb};
  const ContactGeometry g = segment_segment(a, b);
  REQUIRE(g.touching);
  CHECK(g.pattern == ContactPattern::side_side);
  CHECK(g.crossing_sine == 0.0);
  const double ext_a = std::sqrt(2.0 * ra * delta), ext_b = std::sqrt(2.0 * rb * delta);
  // Newton's method stops at 1e-12 of the radii: 1e-9 relative is far above that.
  CHECK(g.line_length == Approx(overlap_length + ext_a + ext_b).epsilon(1e-9));
  // Depth integral: delta on the overlap plus, over each cap end, the integral of
  // c - sqrt(rho^2 + e^2) (c = r + delta/2, rho = r - delta/2) from 0 to E = sqrt(2 r delta),
  // i.e. c E/2 - (rho^2/2) ln((E + c)/rho). The 4-point Gauss rule on these smooth pieces is
  // exact to ~(E/r)^8; 1e-9 covers the chord tolerance.
  const auto cap_integral = [&](double radius) {
    const double c = radius + 0.5 * delta, rho = radius - 0.5 * delta;
    const double e = std::sqrt(2.0 * radius * delta);
    return 0.5 * c * e - 0.5 * rho * rho * std::log((e + c) / rho);
  };
  CHECK(g.line_depth_integral ==
        Approx(overlap_length * delta + cap_integral(ra) + cap_integral(rb)).epsilon(1e-9));
  // The normal is the common perpendicular, the weights are those at the load centre.
  CHECK((g.normal - Vec3::UnitZ()).norm() < 1e-15);

  // Equal radii: the depth profile is symmetric about the middle of the axial overlap,
  // [h - overlap_length, h], so the contact point is there (to the chord tolerance).
  const Capsule c{Vec3(2.0 * h - overlap_length, 0.0, 2.0 * ra - delta), Vec3::UnitX(), h, ra};
  const ContactGeometry e = segment_segment(a, c);
  CHECK(e.point.x() == Approx(h - 0.5 * overlap_length).margin(1e-12 * ra));
  CHECK(e.point.z() == Approx(0.5 * (2.0 * ra - delta)).margin(1e-15));
}

TEST_CASE(
    "segment_segment: the contact point moves continuously as the crossing angle passes through "
    "zero",
    "[contact][segment_segment]") {
  // Rod b lies above rod a, offset sideways by y0 and along the axis by 0.3 r, and turns
  // about the common normal from theta = -1e-2 to +1e-2 rad. Its projection crosses a's axis
  // at x = -y0 cot(theta), far outside the rods, so the exact closest point P sits at one
  // end of a and jumps to the other end as theta passes through 0. The contact point (the
  // depth-weighted centre of the chord) must move continuously: halving the angle step must
  // halve the largest step of the point (a jump would not shrink), and the largest step must
  // stay close to the mean one.
  const double r = 1.2e-3, h = 2.4 * r, y0 = 0.5 * r, delta0 = 0.01 * r;
  const double height = std::sqrt((2.0 * r - delta0) * (2.0 * r - delta0) - y0 * y0);
  const Capsule a{Vec3::Zero(), Vec3::UnitX(), h, r};
  double largest[2] = {}, mean[2] = {}, closest_jump = 0.0;
  const int steps[2] = {2000, 8000};
  for (int run = 0; run < 2; ++run) {
    Vec3 previous = Vec3::Zero(), previous_closest = Vec3::Zero();
    double path = 0.0;
    for (int k = 0; k <= steps[run]; ++k) {
      const double theta = -1e-2 + 2e-2 * k / steps[run];  // k = steps/2 is exactly 0
      const Capsule b{Vec3(0.3 * r, y0, height), Vec3(std::cos(theta), std::sin(theta), 0.0), h, r};
      const ContactGeometry g = segment_segment(a, b);
      REQUIRE(g.touching);
      const Vec3 closest = axis_point(a, g.s);
      if (k > 0) {
        const double step = (g.point - previous).norm();
        largest[run] = std::max(largest[run], step);
        path += step;
        closest_jump = std::max(closest_jump, (closest - previous_closest).norm());
      }
      previous = g.point;
      previous_closest = closest;
    }
    mean[run] = path / steps[run];
  }
  WARN("contact point through theta = 0: largest step "
       << largest[0] / r << " r (2000 steps), " << largest[1] / r << " r (8000 steps); mean step "
       << mean[0] / r << " r; the closest "
       << "axis point jumps by " << closest_jump / r << " r");
  // Lipschitz motion: 4x finer sampling gives 4x smaller steps (0.3 allows for the
  // curvature of the path); a jump would keep the largest step at ~closest_jump.
  CHECK(largest[1] < 0.3 * largest[0]);
  CHECK(largest[0] < 1.5 * mean[0]);  // no step stands out of the smooth motion
  CHECK(closest_jump > 2.0 * r);      // the configuration does make P jump
  CHECK(largest[0] < 1e-3 * closest_jump);
}
