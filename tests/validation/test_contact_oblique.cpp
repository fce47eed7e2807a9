// Oblique impact of a sphere (d = 1 mm, silicone) on a wall, through a scene: gross sliding
// and sticking.
//
// Rigid-body mechanics of any impact on a fixed plane: the wall acts at the contact point
// only, below the centre at the lever l = r - delta/2 (the middle of the overlap), so with
// F the tangential force on the sphere (along x, the sliding direction) and the spin w
// about y,
//   m dv_t/dt = F,   I dw/dt = -l F   (I = (2/5) m r^2 for a sphere),
// hence w' = -(m/I) int l F dt. With l = r this is w' = (5/2) (v_t - v_t')/r, i.e. the angular
// momentum about the contact point, I w + m r v_t, is conserved; the shortened lever
// changes it by (delta/2) int F dt at most.
//
// Gross sliding (mu = 0.1, v_t = 10 v_n): |F| = mu f_n at every step, so the tangential
// impulse is mu times the normal one, m dv_t = mu m (1 + e) v_n (a sphere keeps sliding
// throughout when v_t > (7/2) mu (1 + e) v_n = 0.53 v_n).
//
// Sticking (mu = 1, v_t = 0.1 v_n): the Mindlin spring holds the contact point, whose
// velocity c = v_t - w r oscillates (the tangential spring on the reduced mass 2m/7 is
// ~1.6 times faster than the normal one) and is damped by the sticking damping. No closed
// form exists for v_t' (Maw, Barber and Fawcett solved the undamped case numerically). Its
// limit when the contact point ends at rest is the rolling result v_t' = (5/7) v_t, and from
// the invariant above v_t' = (5/7) v_t + (2/7) c' in general. So we compare with what the
// Mindlin sticking contact gives: the contact law's own equations for a rigid sphere on a
// rigid plane, integrated by a reference integrator written here (1 normal + 1 tangential
// + 1 rotational degree of freedom, the engine's velocity Verlet). At the engine's time
// step it must reproduce the scene to round-off (this checks the assembly: levers, wall
// history, mass and inertia, the integrator); at 1/256 of it, it gives the converged value,
// which we report next to 5/7.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/laws/tsuji_damping.h"
#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

constexpr double kDiameter = 1e-3;
constexpr double kRadius = 0.5 * kDiameter;
constexpr double kGap = 1e-3 * kDiameter;  // initial gap; free flight is exact
constexpr double kRestitution = 0.5;

struct Outcome {
  Vec3 velocity, angular_velocity;      ///< after the impact
  double max_overlap = 0.0;             ///< m
  double abs_tangential_impulse = 0.0;  ///< int |F_x| dt, N s
  int contact_steps = 0;
  double time_step = 0.0;
  double mass = 0.0, inertia = 0.0;
};

Outcome oblique_impact(double mu, double v_t, double v_n) {
  SceneMaterial m;
  ContactSceneSettings c;
  c.restitution = kRestitution;
  c.wall_friction = mu;
  const Vec3 centre(0, 0, kRadius + kGap), half(0.5 * kDiameter, 0, 0);
  const std::string text =
      contact_scene_header(m, c) + "  walls:\n" + wall_entry(Vec3::Zero(), Vec3::UnitZ()) +
      "  fibers:\n" + fiber_entry(centre - half, centre + half, kDiameter, 1, Vec3(v_t, 0, -v_n));
  Simulation sim(parse_experiment(text, "oblique.yaml"));
  Outcome o;
  o.time_step = sim.time_step();
  o.mass = sim.elements().mass[0];
  o.inertia = sim.elements().inertia_transverse[0];
  for (int k = 0; k < 100000 && !(o.contact_steps > 0 && sim.wall_contacts().active_count() == 0);
       ++k) {
    sim.step();
    if (sim.wall_contacts().active_count() == 0) continue;
    ++o.contact_steps;
    o.max_overlap = std::max(o.max_overlap, kRadius - sim.elements().position[0].z());
    o.abs_tangential_impulse += std::abs(sim.elements().force[0].x()) * o.time_step;
  }
  REQUIRE(o.contact_steps > 0);
  REQUIRE(sim.wall_contacts().active_count() == 0);
  o.velocity = sim.elements().velocity[0];
  o.angular_velocity = sim.elements().angular_velocity[0];
  return o;
}

// The contact law (Hertz R* = r, calibrated Tsuji normal damping, Mindlin spring with the
// closed-form sticking damping and the Coulomb cap; docs/contact-physics.md 3-5) for a rigid
// sphere of mass m, inertia I on a rigid plane, advanced by velocity Verlet with forces
// evaluated after the drift at the half-step velocities, as the engine does. Scalars: z
// height of the centre, x/v along the sliding direction, w spin about y, xi the spring
// (wall relative to sphere, along x).
struct ReferenceImpact {
  double youngs, poisson, mu, mass, inertia;

  Outcome run(double v_t, double v_n, double dt) const {
    const double e_star = youngs / (1.0 - poisson * poisson);
    const double g_star = youngs / (2.0 * (2.0 - poisson) * (1.0 + poisson));
    const double beta_n = tsuji_beta_calibrated(kRestitution);
    const double beta_t = tsuji_beta_closed_form(kRestitution);
    const double r = kRadius, c = 2.0 * std::sqrt(5.0 / 6.0);
    double z = kRadius + kGap, vz = -v_n, vx = v_t, w = 0.0, xi = 0.0;
    double fz = 0.0, fx = 0.0, ty = 0.0;
    Outcome o;
    auto forces = [&] {
      const double delta = r - z;
      fz = fx = ty = 0.0;
      if (!(delta > 0.0)) {
        xi = 0.0;
        return false;
      }
      const double elastic = 4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(delta, 1.5);
      const double stiffness = 2.0 * e_star * std::sqrt(r * delta);
      const double fn =
          std::max(0.0, elastic + c * beta_n * std::sqrt(stiffness * mass) * vz);  // v_n = v_z
      const double lever = r - 0.5 * delta;
      const double slip = -(vx - w * lever);  // wall relative to the contact point
      const double kt = 8.0 * g_star * std::sqrt(r * delta), limit = mu * fn;
      double spring = xi + slip * dt, on_wall = -kt * spring;
      if (std::abs(on_wall) > limit) {
        on_wall = std::copysign(limit, on_wall);
        spring = -on_wall / kt;
      } else {
        on_wall -= -c * beta_t * std::sqrt(kt * mass) * slip;
        if (std::abs(on_wall) > limit) on_wall = std::copysign(limit, on_wall);
      }
      xi = spring;
      fz = fn;
      fx = -on_wall;
      ty = -lever * fx;
      return true;
    };
    forces();
    for (int k = 0; k < 100000000 && !(o.contact_steps > 0 && !(r - z > 0.0)); ++k) {
      vz += 0.5 * dt * fz / mass;
      vx += 0.5 * dt * fx / mass;
      w += 0.5 * dt * ty / inertia;
      z += dt * vz;
      if (forces()) {
        ++o.contact_steps;
        o.max_overlap = std::max(o.max_overlap, r - z);
      }
      vz += 0.5 * dt * fz / mass;
      vx += 0.5 * dt * fx / mass;
      w += 0.5 * dt * ty / inertia;
    }
    o.velocity = Vec3(vx, 0.0, vz);
    o.angular_velocity = Vec3(0.0, w, 0.0);
    o.time_step = dt;
    return o;
  }
};

}  // namespace

TEST_CASE("oblique impact on a wall in gross sliding: impulse mu (1+e) v_n, spin (5/2) dv/r",
          "[validation][contact][oblique][wall]") {
  SingleThread one_thread;
  const double mu = 0.1;
  for (const double v_n : {0.01, 0.1, 1.0}) {
    const double v_t = 10.0 * v_n;
    const Outcome o = oblique_impact(mu, v_t, v_n);
    const double dv_t = v_t - o.velocity.x(), dv_n = o.velocity.z() + v_n;
    const std::string tag = "oblique sliding, v_n = " + label(v_n);
    INFO(tag << ": v' = " << yaml(o.velocity) << ", w' = " << yaml(o.angular_velocity));
    // Every contact step slides (the first one too: the spring k_t v_t dt already exceeds
    // mu f_n), so dv_t = mu dv_n step by step; the sums agree to round-off (~n eps).
    report(tag + ": dv_t/(mu dv_n) - 1", dv_t / (mu * dv_n) - 1.0);
    CHECK(dv_t / (mu * dv_n) == Approx(1.0).epsilon(1e-12));
    // Against mu (1+e) v_n: the normal impulse carries the restitution's time-step error,
    // bounded by 1.1 C_e/n as in test_contact_restitution.cpp (C = 0.5 for e = 0.5), which
    // enters dv_n = (1 + e) v_n with the weight e/(1 + e).
    const double closed = mu * (1.0 + kRestitution) * v_n;
    report(tag + ": dv_t/(mu (1+e) v_n) - 1", dv_t / closed - 1.0);
    CHECK(std::abs(dv_t / closed - 1.0) <=
          kRestitution / (1.0 + kRestitution) * 1.1 * 0.5 / o.contact_steps);
    // Still sliding at the end, so the gross-sliding formula applies throughout.
    CHECK(o.velocity.x() - o.angular_velocity.y() * kRadius > 0.0);
    // Spin: (5/2) dv_t/r with the lever r - delta/2 in [r - delta_max/2, r].
    const double spin_ratio = o.angular_velocity.y() * kRadius / (2.5 * dv_t);
    report(tag + ": w' r/((5/2) dv_t) - 1", spin_ratio - 1.0);
    report(tag + ": -delta_max/(2r)", -0.5 * o.max_overlap / kRadius);
    CHECK(spin_ratio <= 1.0 + 1e-12);
    CHECK(spin_ratio >= 1.0 - 0.5 * o.max_overlap / kRadius - 1e-12);
    // About the right axis only: everything is in the x-z plane, exactly.
    CHECK(std::abs(o.angular_velocity.x()) + std::abs(o.angular_velocity.z()) <=
          1e-12 * std::abs(o.angular_velocity.y()));
    CHECK(std::abs(o.velocity.y()) <= 1e-12 * v_t);
  }
}

TEST_CASE("oblique impact on a wall while sticking: Mindlin result and the rolling limit 5/7",
          "[validation][contact][oblique][wall]") {
  SingleThread one_thread;
  const double mu = 1.0;
  const SceneMaterial m;
  for (const double v_n : {0.01, 0.1, 1.0}) {
    const double v_t = 0.1 * v_n;
    const Outcome o = oblique_impact(mu, v_t, v_n);
    const std::string tag = "oblique sticking, v_n = " + label(v_n);
    INFO(tag << ": v' = " << yaml(o.velocity) << ", w' = " << yaml(o.angular_velocity));
    // Angular momentum about the contact point: changed only through the shortened lever,
    // by at most (delta_max/2) int |F| dt (both measured in the run).
    const double invariant = o.inertia * o.angular_velocity.y() + o.mass * kRadius * o.velocity.x();
    const double change = invariant / (o.mass * kRadius * v_t) - 1.0;
    const double bound = 0.5 * o.max_overlap * o.abs_tangential_impulse / (o.mass * kRadius * v_t);
    report(tag + ": (I w' + m r v')/(m r v) - 1", change);
    report(tag + ": its bound (delta_max/2) int|F|dt/(m r v)", bound);
    CHECK(std::abs(change) <= bound * (1.0 + 1e-9) + 1e-12);

    // The reference integrator at the scene's time step: the same arithmetic in another
    // order, so agreement to round-off amplified by the impact (1e-9 of v_t leaves room for
    // ~1e5 ulps).
    const ReferenceImpact ref{m.youngs_modulus, m.poisson_ratio, mu, o.mass, o.inertia};
    const Outcome same = ref.run(v_t, v_n, o.time_step);
    report(tag + ": v'/v (scene)", o.velocity.x() / v_t);
    report(tag + ": scene - reference at the same dt, v'/v",
           (o.velocity.x() - same.velocity.x()) / v_t);
    CHECK(same.contact_steps == o.contact_steps);
    CHECK(std::abs(o.velocity.x() - same.velocity.x()) <= 1e-9 * v_t);
    CHECK(std::abs(o.angular_velocity.y() - same.angular_velocity.y()) * kRadius <= 1e-9 * v_t);
    CHECK(std::abs(o.velocity.z() - same.velocity.z()) <= 1e-9 * v_n);

    // Converged Mindlin result (dt/256; its difference from dt/64 shows the convergence) and
    // the rolling limit.
    const Outcome fine = ref.run(v_t, v_n, o.time_step / 64.0);
    const Outcome finest = ref.run(v_t, v_n, o.time_step / 256.0);
    const double v_conv = finest.velocity.x() / v_t;
    const double c_conv = (finest.velocity.x() - finest.angular_velocity.y() * kRadius) / v_t;
    report(tag + ": converged Mindlin v'/v", v_conv);
    report(tag + ": converged Mindlin c'/v (contact-point velocity)", c_conv);
    report(tag + ": converged v'/v - 5/7", v_conv - 5.0 / 7.0);
    report(tag + ": reference dt/64 - dt/256, v'/v",
           (fine.velocity.x() - finest.velocity.x()) / v_t);
    report(tag + ": scene (default dt) - converged, v'/v", o.velocity.x() / v_t - v_conv);
    // The Mindlin contact ends close to rolling: the sticking damping removes most of the
    // tangential oscillation. 5/7 + (2/7) c' holds (the invariant) to delta/r, and the
    // contact point's residual velocity stays below 5 % of v_t (measured 2e-2 or less).
    CHECK(std::abs(v_conv - (5.0 / 7.0 + 2.0 / 7.0 * c_conv)) <= finest.max_overlap / kRadius);
    CHECK(std::abs(c_conv) < 0.05);
  }
}
