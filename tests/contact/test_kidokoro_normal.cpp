// Normal contact law: Hertz by contact pattern, the line branch, and the continuity of the
// force through the crossing angle, the cap seam and the end of a parallel overlap.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "contact/geometry/segment_segment.h"
#include "contact/laws/elliptic_hertz.h"
#include "contact/laws/kidokoro_normal.h"

using namespace fiberdem;

namespace {

constexpr double kE = 6.35e6, kNu = 0.45;  // the paper's silicone cords
const double kStar = kE / (2.0 * (1.0 - kNu * kNu));

KidokoroNormal law(KidokoroNormal::HertzForm form = KidokoroNormal::HertzForm::elliptical) {
  return KidokoroNormal(KidokoroNormal::Params(same_material(kE, kNu, 0.5, 0.5), form));
}

double hertz(double r_star, double delta) {
  return 4.0 / 3.0 * kStar * std::sqrt(r_star) * std::pow(delta, 1.5);
}

// Rod b crossing rod a (both along the x-y plane, a along x) at angle theta, their axes
// 2r - delta apart along z, crossing at axial positions (ua, ub) from their centres.
ContactGeometry crossing(double theta, double delta, double r, double h, double ua = 0.0,
                         double ub = 0.0, double rb = -1.0) {
  if (rb < 0.0) rb = r;
  const Capsule a{Vec3::Zero(), Vec3::UnitX(), h, r};
  const Vec3 axis(std::cos(theta), std::sin(theta), 0.0);
  const Capsule b{Vec3(ua, 0.0, r + rb - delta) - ub * axis, axis, h, rb};
  return segment_segment(a, b);
}

}  // namespace

TEST_CASE("kidokoro_normal: effective modulus combines both sides, a rigid wall adds no compliance",
          "[contact][kidokoro_normal]") {
  const KidokoroNormal::Params p(ContactMaterialPair{6e6, 0.45, 2e9, 0.3, 0.5, 0.5});
  CHECK(p.effective_modulus ==
        Approx(1.0 / ((1 - 0.45 * 0.45) / 6e6 + (1 - 0.3 * 0.3) / 2e9)).epsilon(1e-15));
  const KidokoroNormal::Params wall(against_rigid_wall(6e6, 0.45, 0.5, 0.0));
  CHECK(wall.effective_modulus == Approx(6e6 / (1 - 0.45 * 0.45)).epsilon(1e-15));
}

TEST_CASE("kidokoro_normal: sphere-sphere force-overlap is Hertz's to round-off",
          "[contact][kidokoro_normal]") {
  const double ra = 1.2e-3, rb = 0.7e-3;
  const double r_star = ra * rb / (ra + rb);
  for (const double delta : {1e-7, 1e-6, 1e-5, 1e-4}) {
    const Capsule a{Vec3::Zero(), Vec3::UnitZ(), 0.0, ra};
    const Capsule b{Vec3(0, 0, ra + rb - delta), Vec3::UnitZ(), 0.0, rb};
    const NormalForce f = law().force(segment_segment(a, b));
    // A circular contact (q = 1, c = 1 exactly): only the round-off of delta (coordinates
    // ~1e-3 m, so ~2e-19 m, i.e. 2e-12 of the smallest delta) and of the formula.
    CHECK(f.force == Approx(hertz(r_star, delta)).epsilon(1e-11));
    CHECK(f.effective_radius == Approx(r_star).epsilon(1e-12));
    CHECK(f.contact_radius == Approx(std::sqrt(r_star * delta)).epsilon(1e-11));
    CHECK(f.stiffness == Approx(1.5 * f.force / delta).epsilon(1e-11));
    CHECK_FALSE(f.line_contact);
  }
}

TEST_CASE("kidokoro_normal: Hertz radius by contact pattern reproduces the table of physics.md",
          "[contact][kidokoro_normal]") {
  using Form = KidokoroNormal::HertzForm;
  const double r = 1.2e-3, h = 2.4 * r, delta = 1e-3 * r;
  // Each configuration keeps the contact > r/4 from any seam (cap weights exactly 0 or 1),
  // so only round-off separates the result from the closed form: 1e-12.
  SECTION("side-side, perpendicular, equal radii: R* = r (a circle)") {
    const ContactGeometry g = crossing(0.5 * std::numbers::pi, delta, r, h);
    CHECK(g.pattern == ContactPattern::side_side);
    CHECK(law().effective_radius(g) == Approx(r).epsilon(1e-12));
    CHECK(law().force(g).force == Approx(hertz(r, delta)).epsilon(1e-12));
  }
  SECTION("side-side, perpendicular, radii 2:1: R_e = sqrt(r_i r_j), ellipse q = 2") {
    const ContactGeometry g = crossing(0.5 * std::numbers::pi, delta, r, h, 0.0, 0.0, 0.5 * r);
    const double r_e = std::sqrt(0.5) * r;
    CHECK(law(Form::equivalent_sphere).effective_radius(g) == Approx(r_e).epsilon(1e-12));
    CHECK(g.curvature_max / g.curvature_min == Approx(2.0).epsilon(1e-12));
    // Elliptical: c(2) = 1.00999329567846 (30-digit reference), table error < 3e-7.
    CHECK(law().force(g).force == Approx(1.00999329567846 * hertz(r_e, delta)).epsilon(3e-7));
  }
  SECTION("side-side at 40 and 15 degrees: R_e = r/sin(theta)") {
    for (const double degrees : {40.0, 15.0}) {
      const double theta = degrees * std::numbers::pi / 180.0;
      const ContactGeometry g = crossing(theta, delta, r, h);
      CHECK(law(Form::equivalent_sphere).effective_radius(g) ==
            Approx(r / std::sin(theta)).epsilon(1e-12));
      // Principal curvatures of crossed equal cylinders: (1 -+ cos(theta))/r.
      CHECK(g.curvature_min == Approx((1 - std::cos(theta)) / r).epsilon(1e-12));
      CHECK(g.curvature_max == Approx((1 + std::cos(theta)) / r).epsilon(1e-12));
      const double q = (1 + std::cos(theta)) / (1 - std::cos(theta));
      CHECK(law().effective_radius(g) ==
            Approx(std::pow(elliptic_hertz_factor_direct(q), 2) * r / std::sin(theta))
                .epsilon(1e-6));  // 2 x the table's 3e-7
    }
  }
  SECTION("end-side: a sphere on a cylinder side, R_e = sqrt(R' r_cap)") {
    const double rs = 0.8e-3;
    const Capsule rod{Vec3::Zero(), Vec3::UnitX(), h, r};
    const Capsule ball{Vec3(0.2 * h, 0.0, r + rs - delta), Vec3::UnitZ(), 0.0, rs};
    const ContactGeometry g = segment_segment(rod, ball);
    CHECK(g.pattern == ContactPattern::end_side);
    const double r_prime = r * rs / (r + rs);
    CHECK(law(Form::equivalent_sphere).effective_radius(g) ==
          Approx(std::sqrt(r_prime * rs)).epsilon(1e-12));
    // The same from a capsule's end cap pressed end-on against the side.
    const Capsule post{Vec3(0.2 * h, 0.0, r + rs - delta + h), Vec3::UnitZ(), h, rs};
    CHECK(law(Form::equivalent_sphere).effective_radius(segment_segment(rod, post)) ==
          Approx(std::sqrt(r_prime * rs)).epsilon(1e-12));
  }
  SECTION("end-end: capsules tip to tip, R* = r_i r_j/(r_i + r_j)") {
    const double rb = 0.6e-3;
    const Capsule a{Vec3::Zero(), Vec3(1, 1, 0).normalized(), h, r};
    const Capsule b{a.centre + (h + r + rb - delta + h) * a.axis, a.axis, h, rb};
    const ContactGeometry g = segment_segment(a, b);
    CHECK(g.pattern == ContactPattern::end_end);
    CHECK(law().effective_radius(g) == Approx(r * rb / (r + rb)).epsilon(1e-12));
    CHECK(law().force(g).force == Approx(hertz(r * rb / (r + rb), delta)).epsilon(1e-10));
  }
}

TEST_CASE("kidokoro_normal: parallel rods take the line branch with its closed form",
          "[contact][kidokoro_normal]") {
  const double r = 1.2e-3, h = 2.4 * r, delta = 0.01 * r;
  const Capsule a{Vec3::Zero(), Vec3::UnitX(), h, r};
  const Capsule b{Vec3(0.7 * h, 0.0, 2.0 * r - delta), Vec3::UnitX(), h, r};
  const ContactGeometry g = segment_segment(a, b);
  const NormalForce f = law().force(g);
  REQUIRE(f.line_contact);
  CHECK(f.force == Approx(0.25 * std::numbers::pi * kStar * g.line_depth_integral).epsilon(1e-15));
  CHECK(f.stiffness == Approx(0.25 * std::numbers::pi * kStar * g.line_length).epsilon(1e-15));
  CHECK(f.contact_radius == Approx(3.0 * f.force / (4.0 * kStar * g.overlap)).epsilon(1e-14));
  // The depth integral is delta times the axial overlap (1.3 h) plus two cap ends of
  // ~(2/3) sqrt(2 r delta) delta each (closed form in test_segment_segment): within 1 %.
  CHECK(g.line_depth_integral ==
        Approx(delta * (1.3 * h + 4.0 / 3.0 * std::sqrt(2.0 * r * delta))).epsilon(1e-2));
  // S_n = dF/d(delta) by central differences along the normal: on the line branch the
  // chord's own growth adds O(sqrt(r delta)/l) relative corrections, ~1e-3 here.
  const double step = 1e-3 * delta;
  const auto force_at = [&](double d) {
    const Capsule bb{Vec3(0.7 * h, 0.0, 2.0 * r - d), Vec3::UnitX(), h, r};
    return law().force(segment_segment(a, bb)).force;
  };
  CHECK((force_at(delta + step) - force_at(delta - step)) / (2 * step) ==
        Approx(f.stiffness).epsilon(5e-3));
}

TEST_CASE("kidokoro_normal: normal stiffness is dF/d(delta) on the Hertz branch",
          "[contact][kidokoro_normal]") {
  const double r = 1.2e-3, h = 2.4 * r;
  for (const double theta : {1.2, 0.3}) {
    const double delta = 2e-3 * r, step = 1e-4 * delta;
    const NormalForce f = law().force(crossing(theta, delta, r, h, 0.1 * r, -0.2 * r));
    REQUIRE_FALSE(f.line_contact);
    const double slope =
        (law().force(crossing(theta, delta + step, r, h, 0.1 * r, -0.2 * r)).force -
         law().force(crossing(theta, delta - step, r, h, 0.1 * r, -0.2 * r)).force) /
        (2 * step);
    // F ~ delta^1.5 at fixed geometry: the central difference errs by (step/delta)^2/16.
    CHECK(slope == Approx(f.stiffness).epsilon(1e-7));
  }
}

TEST_CASE(
    "kidokoro_normal: the normal force is continuous as the crossing angle sweeps 90 degrees to 0",
    "[contact][kidokoro_normal]") {
  // Paper element (Lc = 2.4 d) rods crossing at their centres at fixed overlap, theta from
  // pi/2 down to 1e-7 rad in 8000 log-spaced steps, then exactly 0. On the Hertz branch
  // F ~ sin(theta)^(-1/2) c(q), q ~ 4/theta^2, and since c grows slower than q^(1/4),
  // |dlnF/dln theta| < 1; on the line branch F hardly changes. So a continuous F moves by
  // less than the log step per step; a jump at the branch switch would be a fixed size.
  const double r = 1.2e-3, h = 2.4 * r, delta = 0.01 * r;
  const int steps = 8000;
  const double log_step = std::log(0.5 * std::numbers::pi / 1e-7) / steps;
  double largest = 0.0, switch_angle = 0.0, previous = 0.0;
  bool was_line = false;
  for (int k = 0; k <= steps + 1; ++k) {
    const double theta = k <= steps ? 0.5 * std::numbers::pi * std::exp(-k * log_step) : 0.0;
    const NormalForce f = law().force(crossing(theta, delta, r, h));
    REQUIRE(f.force > 0.0);
    if (k > 0) largest = std::max(largest, std::abs(f.force / previous - 1.0));
    if (f.line_contact && !was_line) switch_angle = theta;
    was_line = f.line_contact;
    previous = f.force;
  }
  WARN("crossing sweep 90 deg -> 0: largest relative change between steps "
       << largest << " (log step " << log_step << "), line branch from theta = " << switch_angle
       << " rad");
  CHECK(was_line);  // it did reach the line branch
  CHECK(switch_angle > 1e-3);
  CHECK(switch_angle < 5e-2);
  CHECK(largest < 1.05 * log_step);  // 5 %: second-order terms of one log step
  // And at exactly zero the line force of two parallel rods crossing at their centres
  // (overlap 2h, caps of equal rods ending together add sqrt(r delta) each side).
  const ContactGeometry g = crossing(0.0, delta, r, h);
  CHECK(g.line_length == Approx(2.0 * h + 2.0 * std::sqrt(r * delta)).epsilon(1e-3));
}

TEST_CASE("kidokoro_normal: the normal force is continuous when the contact slides over a cap seam",
          "[contact][kidokoro_normal]") {
  // A perpendicular rod at fixed height slides along rod a from its middle over a's end
  // cap until the contact opens: side-side -> (seam) -> end-side. Also a parallel rod
  // sliding off the end of another (line -> caps side by side -> end-end). The largest
  // step of F must shrink in proportion to the position step (4x finer sampling, < 0.3x).
  const double r = 1.2e-3, h = 2.4 * r, delta = 0.01 * r;
  const Capsule a{Vec3::Zero(), Vec3::UnitX(), h, r};
  const auto sweep = [&](int steps, bool parallel) {
    double largest = 0.0, previous = -1.0, peak = 0.0;
    for (int k = 0; k <= steps; ++k) {
      const double x =
          parallel ? (2.0 * h) * (1.0 + 0.12 * k / steps) - 0.05 * h : (h + 0.2 * r) * k / steps;
      const Capsule b = parallel ? Capsule{Vec3(x, 0, 2 * r - delta), Vec3::UnitX(), h, r}
                                 : Capsule{Vec3(x, 0, 2 * r - delta), Vec3::UnitY(), h, r};
      const NormalForce f = law().force(segment_segment(a, b));
      peak = std::max(peak, f.force);
      if (previous >= 0.0) largest = std::max(largest, std::abs(f.force - previous));
      previous = f.force;
    }
    return largest / peak;
  };
  for (const bool parallel : {false, true}) {
    const double coarse = sweep(1000, parallel), fine = sweep(4000, parallel);
    WARN((parallel ? "parallel rod sliding off the end" : "crossing rod sliding over the cap")
         << ": largest force step / peak force " << coarse << " (1000 steps), " << fine
         << " (4000 steps)");
    CHECK(fine < 0.3 * coarse);
    // Over the cap the force falls from its peak to zero within the ~sqrt(4 r delta) = 0.2 r
    // the cap takes to recede, i.e. within ~80 of the 1000 steps, and its steepest part is a
    // few times the mean slope: steps of a few percent of the peak, never a jump.
    CHECK(coarse < 5e-2);
  }
}

TEST_CASE("kidokoro_normal: no jump where the chord direction swaps, at right angles",
          "[contact][kidokoro_normal]") {
  // At 90 degrees between equal rods the relative curvature is isotropic and the chord
  // direction (weakest curvature) swaps between the two bisectors. The force must not
  // notice: F_L stays above F_H on both sides (the line branch is far). Swept through
  // 80..100 degrees with the crossing in the middle of both rods, at the end seam of one
  // (T) and of both (L corner); 4x finer sampling must give 4x smaller steps.
  const double r = 1.2e-3, h = 2.4 * r, delta = 0.01 * r;
  for (const double end : {0.0, 1.0, 2.0}) {
    const auto sweep = [&](int steps) {
      double largest = 0.0, previous = -1.0;
      for (int k = 0; k <= steps; ++k) {
        const double theta = (80.0 + 20.0 * k / steps) * std::numbers::pi / 180.0;
        const NormalForce f =
            law().force(crossing(theta, delta, r, h, end >= 1.0 ? h : 0.0, end >= 2.0 ? h : 0.0));
        REQUIRE_FALSE(f.line_contact);
        if (previous > 0.0) largest = std::max(largest, std::abs(f.force / previous - 1.0));
        previous = f.force;
      }
      return largest;
    };
    const double coarse = sweep(500), fine = sweep(2000);
    WARN("crossing through 90 degrees (" << (end == 0.0   ? "mid"
                                             : end == 1.0 ? "T"
                                                          : "L")
                                         << "): largest relative step " << coarse
                                         << " (500 steps), " << fine << " (2000 steps)");
    CHECK(fine < 0.3 * coarse + 1e-12);  // + round-off where F is flat in theta
  }
}
