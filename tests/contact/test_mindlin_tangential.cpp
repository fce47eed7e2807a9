// Tangential law: Mindlin stiffness, the load-unload path of the spring, slip exactly at
// mu f_n with the spring shrunk so that a reversal starts elastic, damping while sticking.
#include <catch2/catch.hpp>

#include <cmath>

#include "contact/geometry/segment_segment.h"
#include "contact/laws/kidokoro_normal.h"
#include "contact/laws/mindlin_tangential.h"

using namespace fiberdem;

namespace {

struct Setup {
  ContactGeometry geometry;
  NormalForce elastic;
  MindlinTangential law;
};

// Two spheres pressed together along z; tangential motion along x.
Setup sphere_contact(double restitution, double friction) {
  const double r = 1.2e-3, delta = 2e-5;
  const ContactMaterialPair m = same_material(6.35e6, 0.45, restitution, friction);
  const Capsule a{Vec3::Zero(), Vec3::UnitZ(), 0.0, r};
  const Capsule b{Vec3(0, 0, 2 * r - delta), Vec3::UnitZ(), 0.0, r};
  Setup s{segment_segment(a, b), {}, MindlinTangential(MindlinTangential::Params(m))};
  s.elastic = KidokoroNormal(KidokoroNormal::Params(m)).force(s.geometry);
  return s;
}

RelativeMotion sliding_along(const Vec3& velocity) {
  RelativeMotion m;
  m.velocity = velocity;
  m.normal_velocity = 0.0;
  m.tangential_velocity = velocity;
  return m;
}

}  // namespace

TEST_CASE("mindlin_tangential: effective shear modulus and Mindlin stiffness",
          "[contact][mindlin_tangential]") {
  const MindlinTangential::Params p(ContactMaterialPair{6e6, 0.45, 2e9, 0.3, 0.5, 0.7});
  CHECK(p.effective_shear_modulus ==
        Approx(1.0 / (2 * (2 - 0.45) * (1 + 0.45) / 6e6 + 2 * (2 - 0.3) * (1 + 0.3) / 2e9))
            .epsilon(1e-15));
  CHECK(p.friction == 0.7);
  const Setup s = sphere_contact(1.0, 0.5);
  const TangentialForce t = s.law.force(s.geometry, sliding_along(Vec3::Zero()), PairState{},
                                        s.elastic, s.elastic.force, 1e-6, 1e-6);
  // k_t = 8 G* a with a = sqrt(R* delta) for two equal spheres, R* = r/2.
  CHECK(t.stiffness == Approx(8.0 * s.law.params.effective_shear_modulus *
                              std::sqrt(0.5 * 1.2e-3 * s.geometry.overlap))
                           .epsilon(1e-12));
}

TEST_CASE("mindlin_tangential: load, slip at mu f_n, reverse: the spring path",
          "[contact][mindlin_tangential]") {
  // No damping (e = 1), so the force is the spring's alone.
  const Setup s = sphere_contact(1.0, 0.4);
  const double f_n = s.elastic.force, limit = 0.4 * f_n, dt = 1e-6, mass_eff = 1e-6;
  const double k_t = 8.0 * s.law.params.effective_shear_modulus * s.elastic.contact_radius;
  const double speed = 0.02 * limit / (k_t * dt);  // 50 steps from zero to the limit
  PairState state;
  int step = 0;
  // Loading: F = -k_t xi, xi = v t, linear until the limit.
  for (; step < 49; ++step) {
    const TangentialForce t = s.law.force(s.geometry, sliding_along(Vec3(speed, 0, 0)), state,
                                          s.elastic, f_n, mass_eff, dt);
    REQUIRE_FALSE(t.sliding);
    // Accumulated sums of equal increments: round-off ~1e-15 relative.
    REQUIRE(t.force.x() == Approx(-k_t * speed * dt * (step + 1)).epsilon(1e-12));
    REQUIRE(t.force.y() == 0.0);
    state = t.state;
  }
  // Slip: the force is capped at exactly mu f_n and the spring holds exactly that force.
  for (; step < 80; ++step) {
    const TangentialForce t = s.law.force(s.geometry, sliding_along(Vec3(speed, 0, 0)), state,
                                          s.elastic, f_n, mass_eff, dt);
    if (step >= 50) {
      REQUIRE(t.sliding);
      REQUIRE(t.force.norm() == Approx(limit).epsilon(1e-14));
      REQUIRE(t.state.spring_vector().norm() == Approx(limit / k_t).epsilon(1e-14));
    }
    state = t.state;
  }
  // Reverse: the first steps back are elastic again, the force changes by k_t v dt per
  // step from -mu f_n, and it slips again at +mu f_n after 2 mu f_n/(k_t v dt) = 100 steps.
  int reversed = 0;
  double force = -limit;
  for (; reversed < 120; ++reversed) {
    const TangentialForce t = s.law.force(s.geometry, sliding_along(Vec3(-speed, 0, 0)), state,
                                          s.elastic, f_n, mass_eff, dt);
    if (t.sliding) break;
    REQUIRE(t.force.x() - force == Approx(k_t * speed * dt).epsilon(1e-9));
    force = t.force.x();
    state = t.state;
  }
  // The 100th step back reaches +mu f_n exactly; round-off decides whether it already
  // counts as slipping.
  CHECK(reversed >= 99);
  CHECK(reversed <= 100);
}

TEST_CASE(
    "mindlin_tangential: sticking contacts are damped, the total stays within the Coulomb limit",
    "[contact][mindlin_tangential]") {
  const Setup s = sphere_contact(0.5, 0.4);
  const double f_n = s.elastic.force, dt = 1e-7, mass_eff = 2e-6;
  const double k_t = 8.0 * s.law.params.effective_shear_modulus * s.elastic.contact_radius;
  const Vec3 v(1e-4, -2e-4, 0);
  const PairState state = PairState::with_spring(Vec3(1e-8, 0, 0));
  const TangentialForce t =
      s.law.force(s.geometry, sliding_along(v), state, s.elastic, f_n, mass_eff, dt);
  REQUIRE_FALSE(t.sliding);
  const Vec3 spring = Vec3(1e-8, 0, 0) + v * dt;
  const double c_t =
      -2.0 * std::sqrt(5.0 / 6.0) * tsuji_beta_closed_form(0.5) * std::sqrt(k_t * mass_eff);
  CHECK((t.force - (-k_t * spring - c_t * v)).norm() <= 1e-12 * t.force.norm());
  CHECK((t.state.spring_vector() - spring).norm() <= 1e-15 * spring.norm());
  // A fast stick (spring below the limit, damping above it): the total is scaled back to
  // mu f_n, the spring is kept.
  const Vec3 fast(5.0, 0, 0);
  const TangentialForce u =
      s.law.force(s.geometry, sliding_along(fast), PairState{}, s.elastic, f_n, mass_eff, 1e-12);
  REQUIRE_FALSE(u.sliding);
  CHECK(u.force.norm() == Approx(0.4 * f_n).epsilon(1e-14));
  CHECK(u.state.spring_vector().x() == Approx(5.0 * 1e-12).epsilon(1e-14));
}

TEST_CASE("mindlin_tangential: no normal force, no friction and no spring",
          "[contact][mindlin_tangential]") {
  const Setup s = sphere_contact(0.5, 0.4);
  const TangentialForce t =
      s.law.force(s.geometry, sliding_along(Vec3(1e-3, 0, 0)),
                  PairState::with_spring(Vec3(1e-6, 0, 0)), s.elastic, 0.0, 1e-6, 1e-6);
  CHECK(t.force.norm() == 0.0);
  CHECK(t.state.spring_vector().norm() == 0.0);
}

TEST_CASE("mindlin_tangential: the stored spring is carried into the new tangent plane",
          "[contact][mindlin_tangential]") {
  // The normal has turned since the spring was stored: the law works with the transported
  // spring (same length, in the plane), plus the new increment.
  const Setup s = sphere_contact(1.0, 10.0);  // high friction: stays elastic
  const Vec3 old_spring(3e-8, 0, 1e-8);       // has a component along the current normal z
  const TangentialForce t =
      s.law.force(s.geometry, sliding_along(Vec3::Zero()), PairState::with_spring(old_spring),
                  s.elastic, s.elastic.force, 1e-6, 1e-6);
  const Vec3 xi = t.state.spring_vector();
  CHECK(std::abs(xi.dot(s.geometry.normal)) < 1e-22);  // in the plane, to round-off
  CHECK(xi.norm() == Approx(old_spring.norm()).epsilon(1e-14));
}
