// The contact chord (segment_segment steps 3-4) against an independent oracle written from
// its definition (chord_oracle.h: bisection for the ends, a fine composite Gauss rule for
// the integrals, the curvature tensor diagonalised). Random touching pairs of element-like
// capsules (half length 0-2.4 r, as the paper's elements: 1.5 r), with every contact
// pattern, joints (an end of b at an end of a), spheres on cylinder sides, near-parallel
// pairs and deep and shallow overlaps.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>
#include <vector>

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

// Round-off floor of a quantity made from the depth at overlap x = delta/r (see the bounds).
double round_off(double x) {
  return std::max(1e-12, 1e-15 / x);
}

// g with its chord's results (steps 3-4) replaced by the oracle's.
ContactGeometry with_oracle_chord(const ContactGeometry& g, const oracle::Chord& o) {
  ContactGeometry exact = g;
  exact.line_length = o.line_length;
  exact.line_depth_integral = o.line_depth_integral;
  exact.point = o.point;
  exact.cap_weight_i = o.cap_weight_i;
  exact.cap_weight_j = o.cap_weight_j;
  exact.curvature_min = o.curvature_min;
  exact.curvature_max = o.curvature_max;
  return exact;
}

// The bounds on g's chord against the oracle's: each is C (delta/r)^3 plus round_off(delta/r),
// with C as below (the reasons are in "the chord agrees with its definition").
struct ChordBound {
  const char* name;
  double c;  // C of C (delta/r)^3
};
constexpr ChordBound kChordBounds[] = {{"depth integral", 0.15}, {"point/r", 0.02},
                                       {"force", 0.006},         {"stiffness", 0.006},
                                       {"cap weight", 0.03},     {"curvature*r", 0.04}};
constexpr std::size_t kChordQuantities = std::size(kChordBounds);

// g's differences from the oracle's chord, in the order of kChordBounds (relative, or in
// units of r), the force law evaluated on g and on g with the oracle's chord.
std::array<double, kChordQuantities> chord_errors(const ContactGeometry& g, const oracle::Chord& o,
                                                  const KidokoroNormal& law, double r) {
  const NormalForce f = law.force(g), fo = law.force(with_oracle_chord(g, o));
  return {relative(g.line_depth_integral, o.line_depth_integral),
          (g.point - o.point).norm() / r,
          relative(f.force, fo.force),
          relative(f.stiffness, fo.stiffness),
          std::max(std::abs(g.cap_weight_i - o.cap_weight_i),
                   std::abs(g.cap_weight_j - o.cap_weight_j)),
          std::max(std::abs(g.curvature_min - o.curvature_min) * r,
                   std::abs(g.curvature_max - o.curvature_max) * r)};
}

// The power law C x^p through the largest error per bin of x (a quarter decade wide),
// by least squares in log-log over the bins whose largest error is above round-off
// (1e-11), then C as the smallest constant that covers every sample's error above its
// round-off floor (see the bounds below): printed with the bounds, which it justifies.
struct PowerFit {
  double p = 0.0, c = 0.0;
};

PowerFit fit_power(const std::vector<double>& x, const std::vector<double>& error) {
  std::map<int, double> worst;  // bin index floor(4 log10 x) -> largest error in it
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int bin = static_cast<int>(std::floor(4.0 * std::log10(x[i])));
    worst[bin] = std::max(worst[bin], error[i]);
  }
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (const auto& [bin, e] : worst) {
    if (e < 1e-11) continue;
    const double lx = (bin + 0.5) / 4.0, ly = std::log10(e);
    n += 1.0;
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  PowerFit fit;
  if (n < 2.0) return fit;
  fit.p = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  for (std::size_t i = 0; i < x.size(); ++i)
    fit.c = std::max(fit.c, (error[i] - round_off(x[i])) / std::pow(x[i], fit.p));
  return fit;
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
  double worst_length = 0.0, oracle_error = 0.0;
  // Per sample: delta/r and the differences from the oracle (relative, or in units of r).
  std::vector<double> depth;
  std::vector<std::array<double, kChordQuantities>> errors;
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
    line_branch += law.force(with_oracle_chord(g, o)).line_contact;
    depth.push_back(g.overlap / r);
    errors.push_back(chord_errors(g, o, law, r));
  }
  // Bounds from the 4-point rule's error. Inside a piece the depth is a sum of square roots
  // of quadratics in lambda whose scale is ~r, over a chord of length ~sqrt(delta r): the
  // rule's error grows as a power of delta/r. The fit printed below (through the largest
  // error per quarter decade of delta/r) gave, when the bound was set (every chord not a
  // crossing by the 4-point rule over each piece), p = 3.16 (depth integral), 3.79 (point),
  // 3.09 (force), 3.16 (stiffness), 3.57 (cap weight), 3.47 (curvature), the worst values
  // at delta <= 0.2 r being 3.3e-4, 4.3e-5 r, 5.3e-6, 5.3e-6, 3.4e-5, 3.6e-5/r. Each bound
  // is C (delta/r)^3 (p = 3 is below every fitted exponent: the bound is tightest where the
  // errors are largest) with C three times the smallest constant covering all 20 000
  // samples then (0.048, 0.0056, 0.0021, 0.0021, 0.0086, 0.014), plus round-off: the depth
  // is a difference of terms ~r, so a quantity made from it has a relative round-off of
  // ~1e-16 r/delta per term, taken as max(1e-12, 1e-15 r/delta) (measured at most 5.7e-12
  // at delta = 7.5e-5 r, below that floor). The end-sphere closed form (4-point rule on
  // each half of the chord, not over the whole) lowered the worst depth integral to 1.8e-4
  // (p 3.05); the largest error/bound is 0.36 (curvature). The chord ends are solved to
  // round-off on every path: line_length 1.1e-12 (bound 1e-9).
  std::ostringstream fits;
  double worst_ratio = 0.0;  // of (error - round-off) to the bound's C (delta/r)^3
  for (std::size_t q = 0; q < kChordQuantities; ++q) {
    const ChordBound& b = kChordBounds[q];
    std::vector<double> error(errors.size());
    for (std::size_t i = 0; i < errors.size(); ++i)
      error[i] = errors[i][q];
    const PowerFit fit = fit_power(depth, error);
    double ratio = 0.0;
    for (std::size_t i = 0; i < depth.size(); ++i)
      ratio = std::max(ratio, (error[i] - round_off(depth[i])) / (b.c * std::pow(depth[i], 3.0)));
    worst_ratio = std::max(worst_ratio, ratio);
    fits << b.name << ": worst " << *std::max_element(error.begin(), error.end()) << ", fit "
         << fit.c << " (delta/r)^" << fit.p << ", worst/bound " << ratio << "; ";
  }
  std::printf("chord vs oracle: line_length worst %g; %soracle error %g\n", worst_length,
              fits.str().c_str(), oracle_error);
  INFO("line_length worst " << worst_length << "; " << fits.str() << "oracle error " << oracle_error
                            << "; side_side " << side_side << ", end_side " << end_side
                            << ", end_end " << end_end << ", sphere_side " << sphere_side
                            << ", line branch " << line_branch);
  // Every pattern and both branches of the normal law are exercised.
  CHECK(side_side > 1000);
  CHECK(end_side > 1000);
  CHECK(end_end > 200);
  CHECK(sphere_side > 200);
  CHECK(line_branch > 200);
  // The oracle's own error, from the same rule on twice as many sub-intervals: round-off
  // (the integrand is analytic on each sub-interval and 10-point Gauss converges as
  // rho^-20), measured 1.9e-14, far below every bound here.
  CHECK(oracle_error < 1e-12);
  // The chord ends are Newton roots stopped at 1e-12 (r_i + r_j), so line_length agrees
  // with the bisected ends to ~1e-12 (measured 1.1e-12); 1e-9 leaves room for round-off
  // in the isotropic blend only.
  CHECK(worst_length < 1e-9);
  CHECK(worst_ratio < 1.0);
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
// The same sphere as the end sphere of a capsule (half length 1.5 r, its axis tilted from
// the normal by 0 or 0.5 rad, towards the cylinder's axis or across it), whose foot stays
// at that end along the whole chord: the depth in it is the sphere's, and so is the chord
// (the end-sphere closed form), to round-off of the axial coordinates (1e-12).
TEST_CASE("segment_segment: a sphere against a cylinder side has the exact chord",
          "[contact][segment_segment][chord]") {
  const double r = 1.2e-3;
  for (const double rc_ratio : {0.5, 1.0, 2.0}) {
    for (const double depth : {0.001, 0.01, 0.05, 0.2}) {
      const double rc = rc_ratio * r, delta = depth * r;
      const Capsule sphere{Vec3(0.3 * r, 0.0, r + rc - delta), Vec3::UnitZ(), 0.0, r};
      const Capsule cylinder{Vec3::Zero(), Vec3::UnitX(), 4.0 * r, rc};
      const ContactGeometry of_sphere = segment_segment(sphere, cylinder);
      for (const int shape : {0, 1, 2, 3}) {
        // 0: the sphere; 1-3: an end sphere, axis tilted by 0, 0.5 rad along x, 0.5 along y.
        const double tilt = shape <= 1 ? 0.0 : 0.5;
        const Vec3 axis = shape == 3 ? Vec3(0.0, std::sin(tilt), std::cos(tilt))
                                     : Vec3(std::sin(tilt), 0.0, std::cos(tilt));
        const double h = shape == 0 ? 0.0 : 1.5 * r;
        const Capsule end{sphere.centre + h * axis, axis, h, r};
        for (const bool sphere_first : {true, false}) {
          const ContactGeometry g =
              sphere_first ? segment_segment(end, cylinder) : segment_segment(cylinder, end);
          INFO("shape " << shape);
          CHECK(std::abs(g.line_depth_integral / of_sphere.line_depth_integral - 1.0) < 1e-12);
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
}

// The chords that cross the plane of a touching end (segment_segment.h, "Cost"): an end sphere
// of a (centre E, axis z) touched by the side of b, or by a sphere (a joint sphere), with
// x0 beyond the end plane by rho sin(phi) and b's axis tilted by theta out of that plane,
// so that the foot of the chord on a's axis crosses the plane at lambda_c = rho sin(phi) /
// |m.axis_a| inside the chord on one side. There the depth of a is to its axis line, and
// the chord end is found by a few Newton steps of the scalar depth started at the even
// chord's reach; on the other side it is the even reach itself. Each is compared with the
// oracle (bisection on vector distances, 16 x 10-point Gauss per piece) under the bounds of
// "the chord agrees with its definition" above, which come from the 4-point rule's error
// (C (delta/r)^3 plus round-off; here measured below a fifth of each C) and from the Newton
// stop at 1e-12 of the radii (line_length). Both argument orders, rotated and moved at
// random. A crossing chord is asymmetric, so its point leaves x0: such samples are counted.
TEST_CASE("segment_segment: chords crossing an end plane agree with their definition",
          "[contact][segment_segment][chord]") {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double r = 1.2e-3;
  ContactMaterialPair material;
  material.youngs_modulus_i = material.youngs_modulus_j = 1e7;
  material.poisson_ratio_i = material.poisson_ratio_j = 0.3;
  const KidokoroNormal law{KidokoroNormal::Params(material)};
  int samples = 0, shifted = 0;
  double worst_length = 0.0, worst_ratio = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const double r_b = k % 3 == 0 ? r : r * (0.5 + uniform(rng));
    const double delta = r * std::pow(10.0, -3.0 + 2.3 * uniform(rng));  // 1e-3 r to 0.2 r
    const double phi = 0.3 * uniform(rng), theta = 0.2 + 1.2 * uniform(rng);
    const Vec3 n(0.0, std::cos(phi), std::sin(phi));
    const Vec3 b_axis = std::cos(theta) * Vec3::UnitX() +
                        std::sin(theta) * Vec3(0.0, std::sin(phi), -std::cos(phi));
    const double h_a = 1.5 * r, h_b = k % 4 == 3 ? 0.0 : 1.5 * r;  // every fourth b a sphere
    const Vec3 end = Vec3(0.0, 0.0, h_a);
    // Q inside b's segment: b's centre moved along its axis by up to half its half length.
    const Vec3 b_centre = end + (r + r_b - delta) * n + (uniform(rng) - 0.5) * h_b * b_axis;
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(6.3 * uniform(rng), random_unit(rng)));
    const Vec3 shift = Vec3(uniform(rng), uniform(rng), uniform(rng)) * 0.01;
    const Capsule a{shift, turn * Vec3::UnitZ(), h_a, r};
    const Capsule b{shift + turn * b_centre, turn * b_axis, h_b, r_b};
    const bool a_first = k % 2 == 0;
    const ContactGeometry g = a_first ? segment_segment(a, b) : segment_segment(b, a);
    REQUIRE(g.touching);
    const Capsule& first = a_first ? a : b;
    const Capsule& second = a_first ? b : a;
    const oracle::Chord o =
        oracle::contact_chord(first, second, axis_point(first, g.s), g.normal, g.overlap);
    ++samples;
    const Vec3 x0 = axis_point(first, g.s) + (first.radius - 0.5 * g.overlap) * g.normal;
    shifted += (o.point - x0).norm() > 1e-6 * r;
    worst_length = std::max(worst_length, relative(g.line_length, o.line_length));
    const double x = g.overlap / r, cube = x * x * x;
    const auto errors = chord_errors(g, o, law, r);
    for (std::size_t q = 0; q < kChordQuantities; ++q)
      worst_ratio = std::max(worst_ratio, (errors[q] - round_off(x)) / (kChordBounds[q].c * cube));
  }
  std::printf(
      "end-plane chords vs oracle: %d samples, %d shifted, line_length worst %g, "
      "worst error/bound %g\n",
      samples, shifted, worst_length, worst_ratio);
  INFO("samples " << samples << ", shifted " << shifted << ", line_length worst " << worst_length
                  << ", worst error/bound " << worst_ratio);
  CHECK(shifted > samples / 3);  // most of the draw crosses the plane inside the chord
  CHECK(worst_length < 1e-9);
  CHECK(worst_ratio < 1.0);
}

// The chord ends that leave x0's piece (segment_segment.cpp, piece_root: a quadratic solved in
// closed form per step, stopped by a bound on its error) against the oracle's bisected ends,
// on pairs whose chord is asymmetric (one end at least off x0's piece: an end sphere's foot
// crossing its end plane, a side's foot leaving its segment). Draws: the end-plane crossings
// of the test above, joints (b's end near a's end) and random element-like pairs, overlaps
// 1e-4 r to 0.2 r. Only clearly anisotropic contacts ((K_max - K_min)/(K_max + K_min) > 0.3 at
// the point) count: there the chord direction is well conditioned, so the oracle's (from its
// own diagonalisation) agrees with segment_segment's to round-off, and the chord is not
// blended. Bound on |l - l_oracle|, per end: the stop of piece_root (error bounded by 1e-12
// (r_a + r_b)), the oracle's bisection (1e-15 (r_a + r_b)) and the round-off of the root,
// whose quadratic's constant term cancels to ~delta/R of its terms: ~1e-16 (R/delta) l,
// taken as 1e-15 (R/delta) l. So 2.2e-12 R + 1e-15 (R/delta) l in all.
TEST_CASE("segment_segment: chord ends off x0's piece are exact to the stop tolerance",
          "[contact][segment_segment][chord]") {
  std::mt19937_64 rng(515);
  std::uniform_real_distribution<double> uniform(0.0, 1.0), unit(-1.0, 1.0);
  const double r = 1.2e-3;
  int samples = 0, drawn = 0;
  double worst = 0.0;  // of the error over the bound
  while (samples < 4000 && drawn < 400000) {
    ++drawn;
    const int kind = drawn % 3;
    const double r_b = r * (0.5 + uniform(rng));
    const double h_a = 1.5 * r, h_b = uniform(rng) < 0.2 ? 0.0 : 2.4 * r * uniform(rng);
    Capsule a{Vec3::Zero(), random_unit(rng), h_a, r};
    Capsule b{Vec3::Zero(), random_unit(rng), h_b, r_b};
    if (kind == 0) {
      // An end sphere of a against b, x0 just beyond a's end plane, b tilted out of it.
      const double delta = r * std::pow(10.0, -4.0 + 3.3 * uniform(rng));
      const double phi = 0.3 * uniform(rng), theta = 0.2 + 1.2 * uniform(rng);
      const Vec3 n(0.0, std::cos(phi), std::sin(phi));
      const Vec3 b_axis = std::cos(theta) * Vec3::UnitX() +
                          std::sin(theta) * Vec3(0.0, std::sin(phi), -std::cos(phi));
      a.axis = Vec3::UnitZ();
      b.axis = b_axis;
      b.centre = Vec3(0.0, 0.0, h_a) + (r + r_b - delta) * n + (uniform(rng) - 0.5) * h_b * b_axis;
    } else if (kind == 1) {
      // A joint: b's end near a's end.
      b.centre = a.centre + h_a * a.axis + h_b * b.axis + 0.5 * r * random_unit(rng) +
                 (a.radius + b.radius) * 0.9 * random_unit(rng);
    } else {
      b.centre = Vec3(unit(rng), unit(rng), unit(rng)) * 3.0 * r;
    }
    const ContactGeometry g = segment_segment(a, b);
    if (!g.touching || g.overlap > 0.2 * r || g.overlap < 1e-4 * r) continue;
    const double anisotropy =
        (g.curvature_max - g.curvature_min) / (g.curvature_max + g.curvature_min);
    if (anisotropy < 0.3) continue;
    const Vec3 p = axis_point(a, g.s);
    const Vec3 x0 = p + (a.radius - 0.5 * g.overlap) * g.normal;
    if ((g.point - x0).norm() < 1e-9 * r) continue;  // symmetric: both ends even
    const oracle::Chord o = oracle::contact_chord(a, b, p, g.normal, g.overlap);
    ++samples;
    const double radius_sum = a.radius + b.radius;
    const double bound = 2.2e-12 * radius_sum + 1e-15 * (radius_sum / g.overlap) * o.line_length;
    worst = std::max(worst, std::abs(g.line_length - o.line_length) / bound);
  }
  std::printf("chord ends off x0's piece: %d samples, worst error/bound %g\n", samples, worst);
  INFO(samples << " samples of " << drawn << " draws, worst error/bound " << worst);
  CHECK(samples == 4000);
  CHECK(worst < 1.0);
}
