// Normal damping: the restitution it produces in Hertz impacts, its independence of the
// impact speed, and the no-attraction clip.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "contact/contact_model.h"
#include "contact/geometry/segment_segment.h"

using namespace fiberdem;

namespace {

// Head-on impact of two spheres (radii ra, rb, masses ma, mb) at relative speed v0,
// integrated by RK4 in the gap coordinate with the full chain: segment_segment geometry,
// relative_motion, FiberContactModel. Returns the measured restitution.
double head_on_restitution(const FiberContactModel& model, double ra, double rb, double ma,
                           double mb, double v0) {
  const double mass_eff = ma * mb / (ma + mb);
  // Hertz contact duration 2.87 (m^2/(R E*^2 v))^(1/5): 5000 steps per impact.
  const double e_star = model.normal.params.effective_modulus, r_star = ra * rb / (ra + rb);
  const double duration =
      2.87 * std::pow(mass_eff * mass_eff / (r_star * e_star * e_star * v0), 0.2);
  const double dt = duration / 5000.0;
  const Capsule a{Vec3::Zero(), Vec3::UnitZ(), 0.0, ra};
  // Relative acceleration of b (centre distance z, rate v), force from the law.
  const auto acceleration = [&](double z, double v) {
    const Capsule b{Vec3(0, 0, z), Vec3::UnitZ(), 0.0, rb};
    const ContactGeometry g = segment_segment(a, b);
    if (!g.touching) return 0.0;
    const RelativeMotion motion =
        relative_motion(g, Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, v), Vec3::Zero());
    const ContactResult r = model.force(g, motion, PairState{}, mass_eff, dt);
    return -r.force_on_i.z() / mass_eff;  // force on b over the reduced mass
  };
  double z = ra + rb, v = -v0;
  for (int step = 0; step < 100000; ++step) {
    const double a1 = acceleration(z, v);
    const double a2 = acceleration(z + 0.5 * dt * v, v + 0.5 * dt * a1);
    const double a3 = acceleration(z + 0.5 * dt * (v + 0.5 * dt * a1), v + 0.5 * dt * a2);
    const double a4 = acceleration(z + dt * (v + 0.5 * dt * a2), v + dt * a3);
    z += dt * v + dt * dt / 6.0 * (a1 + a2 + a3);
    v += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    if (z > ra + rb && v > 0.0) return v / v0;
  }
  return -1.0;
}

}  // namespace

TEST_CASE("tsuji_damping: closed-form Tsuji coefficient", "[contact][tsuji_damping]") {
  for (const double e : {0.1, 0.5, 0.9}) {
    const double l = std::log(e);
    CHECK(tsuji_beta_closed_form(e) ==
          Approx(l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi)).epsilon(1e-15));
  }
  CHECK(tsuji_beta_closed_form(1.0) == 0.0);
  CHECK(tsuji_beta_calibrated(1.0) == 0.0);
}

TEST_CASE(
    "tsuji_damping: Tsuji's closed form is exact for the unclipped Hertz impact, not for the "
    "clipped one",
    "[contact][tsuji_damping]") {
  // hertz_restitution integrates the universal impact ODE by RK4 with step 5e-4 of the
  // impact's time scale; its error is ~1e-6 (first order at the X^(1/4) singularity).
  for (const double e : {0.3, 0.5, 0.9}) {
    const double closed = tsuji_beta_closed_form(e);
    // Unclipped: the sqrt(5/6) fit is exact to the integration error; 1e-5 allows 10x.
    CHECK(hertz_restitution(closed, false) == Approx(e).margin(1e-5));
    // Clipped: the bodies leave faster (documented: 0.397, 0.550, 0.902).
    const double clipped = hertz_restitution(closed, true);
    WARN("closed-form beta with the no-attraction clip: e = " << e << " gives " << clipped);
    CHECK(clipped > e + 1e-3);
    // The calibrated beta hits e with the clip, to the secant tolerance 1e-9.
    CHECK(hertz_restitution(tsuji_beta_calibrated(e), true) == Approx(e).margin(1e-8));
    CHECK(tsuji_beta_calibrated(e) < closed);  // more damping than the closed form
  }
}

TEST_CASE(
    "tsuji_damping: measured restitution equals the configured one over two decades of impact "
    "speed",
    "[contact][tsuji_damping]") {
  // The full law in SI units (paper material, unequal spheres and masses). Tsuji's damping
  // scales as delta^(1/4), so the impact is the same ODE at every speed: e must not depend
  // on v0. The calibration is good to ~1e-6 (its integration), this test's RK4 with 5000
  // steps per impact to ~1e-6 as well (both first order at the start and end of contact,
  // where the force goes as delta^(1/4) v): 1e-5 leaves a factor of 10.
  const double ra = 1.2e-3, rb = 0.9e-3, rho = 1261.0;
  const double ma = rho * 4.0 / 3.0 * std::numbers::pi * ra * ra * ra;
  const double mb = 2.0 * rho * 4.0 / 3.0 * std::numbers::pi * rb * rb * rb;
  for (const double e : {0.3, 0.5, 0.9}) {
    const FiberContactModel model(same_material(6.35e6, 0.45, e, 0.0));
    double worst = 0.0, lowest = 1.0, highest = 0.0;
    for (const double v0 : {0.01, 0.1, 1.0}) {
      const double measured = head_on_restitution(model, ra, rb, ma, mb, v0);
      CHECK(measured == Approx(e).margin(1e-5));
      worst = std::max(worst, std::abs(measured - e));
      lowest = std::min(lowest, measured);
      highest = std::max(highest, measured);
    }
    WARN("restitution target " << e << ": largest |measured - target| " << worst
                               << " over v0 = 0.01 .. 1 m/s; spread over speeds "
                               << highest - lowest);
  }
  // Without damping (e = 1) the impact is elastic: energy comes back to the RK4 error.
  const FiberContactModel elastic(same_material(6.35e6, 0.45, 1.0, 0.0));
  CHECK(head_on_restitution(elastic, ra, rb, ma, mb, 0.1) == Approx(1.0).margin(1e-6));
}

TEST_CASE("tsuji_damping: the total normal force never pulls", "[contact][tsuji_damping]") {
  const TsujiDamping damping(TsujiDamping::Params(0.3));
  NormalForce elastic;
  elastic.force = 1e-3;
  elastic.stiffness = 50.0;
  const double mass_eff = 1e-5;
  // Approaching (v_n < 0): damping adds to the repulsion.
  const DampedNormal in = damping.force(elastic, -0.1, mass_eff);
  CHECK(in.damping > 0.0);
  CHECK(in.total == Approx(in.elastic + in.damping).epsilon(1e-15));
  CHECK(in.damping == Approx(2.0 * std::sqrt(5.0 / 6.0) * -damping.params.beta *
                             std::sqrt(elastic.stiffness * mass_eff) * 0.1)
                          .epsilon(1e-14));
  // Separating fast: elastic + damping < 0 is clipped to exactly zero.
  const DampedNormal out = damping.force(elastic, 10.0, mass_eff);
  CHECK(out.elastic + out.damping < 0.0);
  CHECK(out.total == 0.0);
}
