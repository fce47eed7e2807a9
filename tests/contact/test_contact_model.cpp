// The composed contact model: action-reaction and angular momentum, swapping the bodies,
// the order of its parts (friction bounded by the total normal force), relative motion,
// and an oblique impact in gross sliding (tangential impulse = mu x normal impulse).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "contact/contact_model.h"
#include "contact/geometry/segment_segment.h"

using namespace fiberdem;

namespace {

Vec3 random_vector(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> normal(0.0, scale);
  return Vec3(normal(rng), normal(rng), normal(rng));
}

}  // namespace

TEST_CASE("contact_model: relative motion at the contact point", "[contact][contact_model]") {
  ContactGeometry g;
  g.normal = Vec3(0, 0, 1);
  g.lever_i = Vec3(1e-3, 0, 0);
  g.lever_j = Vec3(0, -2e-3, 0);
  const Vec3 vi(0.1, 0.0, 0.2), wi(0.0, 0.0, 3.0), vj(0.0, 0.1, -0.1), wj(5.0, 0.0, 0.0);
  const RelativeMotion m = relative_motion(g, vi, wi, vj, wj);
  const Vec3 expected = (vj + wj.cross(g.lever_j)) - (vi + wi.cross(g.lever_i));
  CHECK((m.velocity - expected).norm() == 0.0);
  CHECK(m.normal_velocity == expected.z());
  CHECK((m.tangential_velocity - Vec3(expected.x(), expected.y(), 0)).norm() == 0.0);
}

TEST_CASE("contact_model: forces are equal and opposite and conserve angular momentum",
          "[contact][contact_model]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double r = 1.2e-3, h = 2.4 * r;
  const FiberContactModel model(same_material(6.35e6, 0.45, 0.5, 0.8));
  int evaluated = 0;
  while (evaluated < 2000) {
    const Capsule a{random_vector(rng, 0.01), random_vector(rng, 1.0).normalized(), h, r};
    const Capsule b{a.centre + random_vector(rng, 2.0 * r), random_vector(rng, 1.0).normalized(),
                    h * 0.5 * (1.0 + unit(rng)), r};
    const ContactGeometry g = segment_segment(a, b);
    if (!g.touching || g.overlap > 0.1 * r) continue;
    ++evaluated;
    const RelativeMotion m = relative_motion(g, random_vector(rng, 0.05), random_vector(rng, 20.0),
                                             random_vector(rng, 0.05), random_vector(rng, 20.0));
    const PairState state =
        PairState::with_spring(transport_spring(random_vector(rng, 1e-6), g.normal));
    const ContactResult res = model.force(g, m, state, 1e-5, 1e-6);
    // Both forces act at the contact point, so the total torque about the origin,
    // x_i x F_i + t_i + x_j x F_j + t_j, vanishes up to the round-off of ~0.01 m lever
    // arms: 1e-13 of |F| x 0.01 m.
    const Vec3 total = a.centre.cross(res.force_on_i) + res.torque_on_i -
                       b.centre.cross(res.force_on_i) + res.torque_on_j;
    REQUIRE(total.norm() <= 1e-13 * (res.force_on_i.norm() * 0.01 + 1e-30));
    // The pieces: normal part f_n n (on j), the rest tangential.
    const Vec3 on_j = -res.force_on_i;
    REQUIRE(on_j.dot(g.normal) == Approx(res.normal_force).margin(1e-15 * (on_j.norm() + 1e-30)));
    REQUIRE(res.normal_force >= 0.0);
  }
}

TEST_CASE("contact_model: swapping the two bodies gives the same physics",
          "[contact][contact_model]") {
  std::mt19937_64 rng(5);
  const double r = 1.2e-3, h = 2.4 * r;
  const FiberContactModel model(same_material(6.35e6, 0.45, 0.5, 0.8));
  int evaluated = 0;
  while (evaluated < 500) {
    const Capsule a{Vec3::Zero(), random_vector(rng, 1.0).normalized(), h, r};
    const Capsule b{random_vector(rng, 2.0 * r), random_vector(rng, 1.0).normalized(), h, r};
    const ContactGeometry g = segment_segment(a, b);
    if (!g.touching || g.overlap > 0.1 * r) continue;
    ++evaluated;
    const Vec3 va = random_vector(rng, 0.05), wa = random_vector(rng, 20.0);
    const Vec3 vb = random_vector(rng, 0.05), wb = random_vector(rng, 20.0);
    const Vec3 spring = transport_spring(random_vector(rng, 1e-6), g.normal);
    const ContactResult ab = model.force(g, relative_motion(g, va, wa, vb, wb),
                                         PairState::with_spring(spring), 1e-5, 1e-6);
    // Seen from b: the spring is the displacement of a relative to b, i.e. -spring.
    const ContactGeometry s = segment_segment(b, a);
    const ContactResult ba = model.force(s, relative_motion(s, vb, wb, va, wa),
                                         PairState::with_spring(-spring), 1e-5, 1e-6);
    // The geometry agrees to the chord tolerance (1e-12 of r) and the force follows it
    // smoothly: 1e-8 of the force is far above both.
    const double scale = ab.force_on_i.norm() + 1e-30;
    REQUIRE((ba.force_on_i + ab.force_on_i).norm() <= 1e-8 * scale);
    REQUIRE((ba.torque_on_i - ab.torque_on_j).norm() <= 1e-8 * scale * 4 * r);
    REQUIRE((ba.state.spring_vector() + ab.state.spring_vector()).norm() <=
            1e-8 * (ab.state.spring_vector().norm() + 1e-30));
  }
}

TEST_CASE(
    "contact_model: friction is bounded by the total damped normal force, and no contact means no "
    "force",
    "[contact][contact_model]") {
  const double r = 1.2e-3;
  const FiberContactModel model(same_material(6.35e6, 0.45, 0.3, 0.5));
  const Capsule a{Vec3::Zero(), Vec3::UnitZ(), 0.0, r};
  const Capsule b{Vec3(0, 0, 2 * r - 2e-5), Vec3::UnitZ(), 0.0, r};
  const ContactGeometry g = segment_segment(a, b);
  // Approaching fast and sliding: f_n exceeds the elastic force, friction is mu f_n.
  const RelativeMotion m =
      relative_motion(g, Vec3::Zero(), Vec3::Zero(), Vec3(3.0, 0, -0.5), Vec3::Zero());
  const ContactResult res = model.force(g, m, PairState{}, 1e-5, 1e-4);
  CHECK(res.sliding);
  CHECK(res.normal_force > model.normal.force(g).force);
  const Vec3 tangential = -res.force_on_i - res.normal_force * g.normal;
  CHECK(tangential.norm() == Approx(0.5 * res.normal_force).epsilon(1e-13));
  CHECK(tangential.dot(Vec3::UnitX()) < 0.0);  // opposes b's sliding
  // Apart: nothing, and the history is reset.
  const Capsule c{Vec3(0, 0, 2 * r + 1e-6), Vec3::UnitZ(), 0.0, r};
  const ContactGeometry apart = segment_segment(a, c);
  const ContactResult none = model.force(
      apart, relative_motion(apart, Vec3::Zero(), Vec3::Zero(), Vec3(1, 0, 0), Vec3::Zero()),
      PairState::with_spring(Vec3(1e-6, 0, 0)), 1e-5, 1e-5);
  CHECK(none.force_on_i.norm() == 0.0);
  CHECK(none.state.spring_vector().norm() == 0.0);
}

TEST_CASE(
    "contact_model: oblique impact in gross sliding: tangential impulse is mu times the normal one",
    "[contact][contact_model]") {
  // A sphere sliding along the side of a long rod (so the normal stays fixed), translation
  // only (rotation would only change the tangential velocity, not the Coulomb bound while
  // sliding). The tangential speed is 20x the normal one, far above mu (1 + e) v_n, so the
  // contact slides throughout except for the first step of spring build-up; the normal
  // impulse is m_eff (1 + e) v_n with the reduced mass of the pair.
  const double r = 1.2e-3, rho = 1261.0, mu = 0.3, e = 0.5;
  const double mass = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r, mass_eff = 0.5 * mass;
  const FiberContactModel model(same_material(6.35e6, 0.45, e, mu));
  const double vn = 0.1, dt = 2e-8;  // ~15000 steps per contact (duration ~3e-4 s)
  const Capsule a{Vec3::Zero(), Vec3::UnitX(), 100.0 * r, r};
  Vec3 x(0, 0, 2 * r), v(20.0 * vn, 0, -vn);  // relative position and velocity of b
  PairState state;
  double normal_impulse = 0.0, tangential_impulse = 0.0;
  bool touched = false;
  for (int step = 0; step < 1000000; ++step) {
    const ContactGeometry g = segment_segment(a, Capsule{x, Vec3::UnitZ(), 0.0, r});
    if (!g.touching && touched) break;
    ContactResult res;
    if (g.touching) {
      touched = true;
      res = model.force(g, relative_motion(g, Vec3::Zero(), Vec3::Zero(), v, Vec3::Zero()), state,
                        mass_eff, dt);
      state = res.state;
      normal_impulse += res.normal_force * dt;
      tangential_impulse += (-res.force_on_i - res.normal_force * g.normal).norm() * dt;
    }
    v += (-res.force_on_i / mass_eff) * dt;  // kick, then drift (symplectic Euler)
    x += v * dt;
  }
  WARN("gross-sliding impact: J_t/(mu J_n) - 1 = "
       << tangential_impulse / (mu * normal_impulse) - 1.0
       << ", J_n/(m_eff (1+e) v_n) - 1 = " << normal_impulse / (mass_eff * (1 + e) * vn) - 1.0);
  // Friction never exceeds mu f_n (round-off only above). It could fall short only while
  // the spring builds up from zero; with f_n ~ delta^(3/2) starting at zero the first
  // increment already exceeds the limit (measured: equality to 1e-14), so 1e-6 is room
  // for a stick step, not for a weaker bound than mu times the total normal force.
  CHECK(tangential_impulse <= mu * normal_impulse * (1.0 + 1e-12));
  CHECK(tangential_impulse >= mu * normal_impulse * (1.0 - 1e-6));
  // Symplectic Euler with ~15000 steps per impact: O(dt/t_c) ~ 1e-4 error in the impulse;
  // the restitution itself is calibrated to 1e-6 (test_tsuji_damping).
  CHECK(normal_impulse == Approx(mass_eff * (1 + e) * vn).epsilon(1e-4));
}
