// The integrator (core/integrator.h) against closed forms, through kick() and drift() only.
//
// Free translation is exact; torque-free rotation of an axisymmetric capsule follows the
// analytic symmetric-top solution q(t) = R(L_hat, |L| t/I_t) R(a0, (1/I_a - 1/I_t)(a0.L) t) q0
// at any time step (the drift is that flow, and flows of one Hamiltonian compose exactly), so
// every check below is against round-off, not against a discretisation error.
// Set FIBERDEM_TEST_REPORT=1 to print the measured drifts (docs/validation.md quotes them).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numbers>

#include "core/capsule.h"
#include "core/element_store.h"
#include "core/integrator.h"

using namespace fiberdem;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;

void report(const char* what, double value) {
  if (std::getenv("FIBERDEM_TEST_REPORT")) std::printf("[report] %s = %.3e\n", what, value);
}

using ForceLaw = std::function<void(ElementStore&)>;

// One step of the scheme of docs/physics.md, "Time integration": kick(dt/2), drift(dt), forces,
// kick(dt/2). The store must hold the forces of the current state on entry (as after a previous
// step).
void step(ElementStore& s, double dt, const ForceLaw& forces) {
  kick(s, 0.5 * dt);
  drift(s, dt);
  s.clear_forces();
  if (forces) forces(s);
  kick(s, 0.5 * dt);
}

// Angle of the rotation q (in [0, pi]).
double rotation_angle(const Quat& q) {
  return rotation_vector(q).norm();
}

// a - b wrapped into (-pi, pi].
double wrapped_difference(double a, double b) {
  return std::remainder(a - b, 2.0 * kPi);
}

// One free capsule of radius r and axis length 5 r, oriented by a generic rotation.
ElementStore one_capsule(const Vec3& w0) {
  ElementStore s;
  const double r = 1.0e-3;
  const Quat q0(Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()));
  s.add_element(Vec3(0.1, -0.2, 0.3), q0, r, 2.5 * r, 1000.0);
  s.angular_velocity[0] = w0;
  return s;
}

}  // namespace

TEST_CASE("free translation is exact", "[core][integrator]") {
  SECTION("binary-exact values give the exact position after every step") {
    // dt = 2^-10 s and a velocity with short binary fractions: every product and sum is
    // exactly representable, so x_n = x0 + n dt v holds bit for bit.
    ElementStore s;
    s.add_element(Vec3(1.0, 2.0, -4.0), Quat::Identity(), 1e-3, 2e-3, 1000.0);
    const Vec3 v(0.5, -0.25, 2.0);
    s.velocity[0] = v;
    const double dt = std::ldexp(1.0, -10);
    for (int n = 1; n <= 4096; ++n) {
      step(s, dt, nullptr);
      REQUIRE(s.position[0] == Vec3(1.0, 2.0, -4.0) + (n * dt) * v);
    }
    CHECK(s.velocity[0] == v);
    CHECK(s.orientation[0].coeffs() == Quat::Identity().coeffs());
  }
  SECTION("generic values stay on x0 + v t to round-off over 1e5 steps") {
    ElementStore s;
    const Vec3 x0(0.0123, -0.0456, 0.0789), v(0.317, -1.29, 0.0731);
    s.add_element(x0, Quat::Identity(), 1e-3, 2e-3, 1000.0);
    s.velocity[0] = v;
    const double dt = 1.3e-6;
    const int steps = 100000;
    for (int n = 0; n < steps; ++n)
      step(s, dt, nullptr);
    const Vec3 exact = x0 + (steps * dt) * v;
    const double error = (s.position[0] - exact).norm();
    report("free translation, |x - (x0 + v t)| / |x| after 1e5 steps", error / exact.norm());
    // Each step adds dt*v with one rounding of size eps*|x|; the worst case over n steps is
    // n eps |x| (a random walk gives sqrt(n) eps |x|). The bound is the worst case.
    CHECK(error <= steps * kEps * exact.norm());
    CHECK(s.velocity[0] == v);  // no force: the kicks add exactly zero
  }
}

TEST_CASE("constant force and torque: velocity Verlet is exact for constant acceleration",
          "[core][integrator]") {
  ElementStore s;
  const double r = 1.0e-3;
  s.add_element(Vec3::Zero(), Quat::Identity(), r, 0.0, 2500.0);  // a sphere
  const Vec3 f(2e-6, -1e-6, 3e-6), t(0.0, 4e-12, -3e-12);
  const Vec3 v0(0.01, 0.02, -0.03);
  s.velocity[0] = v0;
  s.enable_external_loads();
  s.external_force[0] = f;
  s.external_torque[0] = t;
  const ForceLaw loads = [](ElementStore& st) { add_body_forces(st, Vec3::Zero(), 0.0); };
  loads(s);
  const double dt = 1e-5, m = s.mass[0], inertia = s.inertia_axial[0];
  const int steps = 20000;
  for (int n = 0; n < steps; ++n)
    step(s, dt, loads);
  const double time = steps * dt;
  // omega = T t / I; L grows by exactly dt T per step, so only summation round-off remains.
  const Vec3 w_exact = t * (time / inertia);
  CHECK((s.angular_velocity[0] - w_exact).norm() <= 1e-12 * w_exact.norm());
  // Rotation angle about the fixed axis T_hat: the drift angles dt |L_{n+1/2}|/I sum to
  // exactly |T| t^2 / (2 I) (the leapfrog sum of (k + 1/2) dt^2). 1e-12: summation round-off.
  const double angle = rotation_angle(s.orientation[0]);
  const double angle_exact = t.norm() * time * time / (2.0 * inertia);
  REQUIRE(angle_exact < kPi);  // so the logarithm does not wrap
  CHECK(angle == Approx(angle_exact).epsilon(1e-12));
  CHECK(rotation_vector(s.orientation[0]).normalized().dot(t.normalized()) ==
        Approx(1.0).epsilon(1e-12));
  // Translation: x = v0 t + F t^2/(2m), v = v0 + F t/m, same argument.
  const Vec3 x_exact = v0 * time + f * (time * time / (2.0 * m));
  CHECK((s.position[0] - x_exact).norm() <= 1e-12 * x_exact.norm());
  CHECK((s.velocity[0] - (v0 + f * (time / m))).norm() <= 1e-12 * v0.norm());
}

TEST_CASE("torque-free sphere rotates about L at |L|/I", "[core][integrator]") {
  ElementStore s;
  const Quat q0(Eigen::AngleAxisd(1.1, Vec3(0.3, -0.4, 0.8).normalized()));
  s.add_element(Vec3::Zero(), q0, 1e-3, 0.0, 1000.0);
  // I_a and I_t of a sphere agree to an ulp (same terms, different order), so the spin term
  // (1/I_a - 1/I_t) is at most ~eps |w| and the motion is the rotation about L.
  REQUIRE(s.inertia_axial[0] == Approx(s.inertia_transverse[0]).epsilon(1e-15));
  const Vec3 w0(3.0, -7.0, 2.0);
  s.angular_velocity[0] = w0;
  const double dt = 1e-4;
  const int steps = 100000;
  for (int n = 0; n < steps; ++n)
    step(s, dt, nullptr);
  const double time = steps * dt;
  const Quat exact = quat_from_rotation_vector(w0 * time) * q0;  // |L|/I = |w0|
  const double error = rotation_angle(exact.conjugate() * s.orientation[0]);
  report("sphere, orientation error after 1e5 steps (rad)", error);
  // 1e5 quaternion products, each with a rounding of a few eps, add up to at most ~1e-10
  // rad (linear worst case); the total angle |w0| t = 7.9e2 rad contributes eps per radian.
  CHECK(error < 1e-9);
  CHECK((s.angular_velocity[0] - w0).norm() <= 1e-13 * w0.norm());
  CHECK(s.axis[0] == body_axis(s.orientation[0]));  // the stored axis follows the sphere too
}

TEST_CASE("torque-free capsule follows the analytic symmetric top", "[core][integrator]") {
  // Capsule with Lc = 5 r: I_a = 1.3e-11 kg m^2, I_t = 5.3e-11 kg m^2 (ratio ~ 4).
  ElementStore s = one_capsule(Vec3(2.0, -5.0, 9.0));
  const double ia = s.inertia_axial[0], it = s.inertia_transverse[0];
  const Quat q0 = s.orientation[0];
  const Vec3 a0 = body_axis(q0);
  const Vec3 l = spin_momentum(s, 0);
  const Vec3 l_hat = l.normalized();
  const double e0 = kinetic_energy(s);
  REQUIRE(std::abs(a0.dot(l_hat)) < 0.95);  // a genuine precession, not a spin about a0
  const double precession_rate = l.norm() / it;
  const double spin_rate = (1.0 / ia - 1.0 / it) * a0.dot(l);

  const double dt = 1e-4;
  const int steps = 100000;
  double max_energy_drift = 0.0, max_momentum_drift = 0.0, max_cone_drift = 0.0;
  double unwrapped = 0.0;  // accumulated precession angle of the axis about L_hat
  const Vec3 e1 = (a0 - a0.dot(l_hat) * l_hat).normalized(), e2 = l_hat.cross(e1);
  double previous = 0.0;
  bool axis_stored = true;  // the store's axis is body_axis of the orientation, bit for bit
  for (int n = 1; n <= steps; ++n) {
    step(s, dt, nullptr);
    const Vec3 a = body_axis(s.orientation[0]);
    axis_stored = axis_stored && s.axis[0] == a;
    const double phase = std::atan2(a.dot(e2), a.dot(e1));
    unwrapped += wrapped_difference(phase, previous);
    previous = phase;
    if (n % 100 == 0) {
      max_energy_drift = std::max(max_energy_drift, std::abs(kinetic_energy(s) - e0) / e0);
      max_momentum_drift =
          std::max(max_momentum_drift, (spin_momentum(s, 0) - l).norm() / l.norm());
      max_cone_drift = std::max(max_cone_drift, std::abs(a.dot(l_hat) - a0.dot(l_hat)));
    }
  }
  CHECK(axis_stored);
  const double time = steps * dt;
  report("capsule, max relative kinetic-energy drift over 1e5 steps", max_energy_drift);
  report("capsule, max relative |L| drift over 1e5 steps", max_momentum_drift);
  report("capsule, max drift of the cone angle cos(a, L)", max_cone_drift);
  // Energy and L are conserved by the exact flow; only roundings of a few ulps per step
  // remain, and they are uncorrelated: a random walk of ~sqrt(1e5) ulps ~ 1e-13 (measured
  // 4e-13). The bound 1e-11 is one ulp (1.1e-16) per step adding up coherently over 1e5
  // steps: it fails for a systematic rounding bias (the former w -> L -> w round trip
  // drifted 3e-10) and for any true O(dt^2) non-conservation (~1e-3 here).
  CHECK(max_energy_drift < 1e-11);
  CHECK(max_momentum_drift < 1e-11);
  CHECK(max_cone_drift < 1e-11);

  // Precession: the axis turns about L_hat by exactly |L| t / I_t (here 1.6e3 rad).
  const double precession_error = std::abs(unwrapped - precession_rate * time);
  report("capsule, precession angle error after 1e5 steps (rad)", precession_error);
  // Per step the angle dt |L|/I_t carries a relative rounding of a few eps; over 1e5 steps
  // and 1.6e3 rad that is < 1e-10 rad. 1e-9 rad leaves headroom and still rejects any
  // wrong rate (a 1e-12 relative error in the rate would already exceed it).
  CHECK(precession_error < 1e-9);

  // Spin: R(L_hat, -|L| t/I_t) q(t) q0^-1 is the rotation about a0 by (1/I_a - 1/I_t)(a0.L) t.
  const Quat body_spin = quat_from_rotation_vector(-precession_rate * time * l_hat) *
                         s.orientation[0] * q0.conjugate();
  const Vec3 spin_vector = rotation_vector(body_spin);
  const double spin_angle = spin_vector.dot(a0);  // signed angle about a0
  report("capsule, spin angle error after 1e5 steps (rad)",
         std::abs(wrapped_difference(spin_angle, spin_rate * time)));
  // Same rounding argument as for the precession angle.
  CHECK(std::abs(wrapped_difference(spin_angle, spin_rate * time)) < 1e-9);
  CHECK((spin_vector - spin_angle * a0).norm() < 1e-9);  // about a0 and nothing else

  // Full orientation against the closed form.
  const Quat exact = quat_from_rotation_vector(precession_rate * time * l_hat) *
                     quat_from_rotation_vector(spin_rate * time * a0) * q0;
  CHECK(rotation_angle(exact.conjugate() * s.orientation[0]) < 1e-9);
  // The angular velocity is I_lab^-1 L in the new orientation: w.a = (a.L)/I_a.
  CHECK(s.angular_velocity[0].dot(body_axis(s.orientation[0])) ==
        Approx(a0.dot(l) / ia).epsilon(1e-10));
}

TEST_CASE("the scheme is time-reversible", "[core][integrator]") {
  // Two capsules in a harmonic trap F = -k x with an aligning torque T = kappa a x e
  // (potential -kappa a.e): position- and orientation-dependent forces, so reversibility
  // is a property of the whole splitting, not of free flight.
  ElementStore s = one_capsule(Vec3(20.0, -50.0, 90.0));
  s.add_element(Vec3(-0.05, 0.02, 0.01), Quat(Eigen::AngleAxisd(2.0, Vec3::UnitX())), 1e-3, 0.5e-3,
                1000.0);
  s.end_fiber();
  s.velocity[0] = Vec3(0.1, 0.0, -0.2);
  s.velocity[1] = Vec3(-0.3, 0.1, 0.0);
  s.angular_velocity[1] = Vec3(0.0, 30.0, 10.0);
  const double k = 1e-3, kappa = 1e-9;
  const Vec3 e = Vec3(1.0, 1.0, 0.0).normalized();
  const ForceLaw trap = [&](ElementStore& st) {
    for (std::size_t i = 0; i < st.size(); ++i) {
      st.force[i] += -k * st.position[i];
      st.torque[i] += kappa * body_axis(st.orientation[i]).cross(e);
    }
  };
  trap(s);
  const ElementStore start = s;
  const double dt = 2e-4;
  const int steps = 5000;  // 1 s: one to two periods of the traps, ~16 turns of the spins
  for (int n = 0; n < steps; ++n)
    step(s, dt, trap);
  double travelled = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    travelled = std::max(travelled, (s.position[i] - start.position[i]).norm());
    s.velocity[i] = -s.velocity[i];
    s.angular_velocity[i] = -s.angular_velocity[i];
  }
  REQUIRE(travelled > 0.01);  // it really went somewhere
  for (int n = 0; n < steps; ++n)
    step(s, dt, trap);
  double position_error = 0.0, angle_error = 0.0, velocity_error = 0.0, spin_error = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    position_error = std::max(position_error, (s.position[i] - start.position[i]).norm());
    angle_error =
        std::max(angle_error, rotation_angle(start.orientation[i].conjugate() * s.orientation[i]));
    velocity_error = std::max(velocity_error, (s.velocity[i] + start.velocity[i]).norm());
    spin_error = std::max(spin_error, (s.angular_velocity[i] + start.angular_velocity[i]).norm() /
                                          start.angular_velocity[i].norm());
  }
  report("reversibility, position error / 0.1 m after 2 x 5000 steps", position_error / 0.1);
  report("reversibility, orientation error (rad)", angle_error);
  // The map is exactly reversible in real arithmetic; in floating point each step rounds at
  // ~eps relative and the (mildly non-linear) motion amplifies it modestly. 1e-10 relative
  // to the 0.1 m and 1 rad scales allows 1e4 steps x ~1e-15 with growth; an irreversible
  // term (a lagged force, an unsymmetric rotation) gives errors of order dt, i.e. > 1e-6.
  CHECK(position_error < 1e-10 * 0.1);
  CHECK(angle_error < 1e-10);
  CHECK(velocity_error < 1e-10 * 0.3);
  CHECK(spin_error < 1e-10);
}

TEST_CASE("fixed elements do not move and keep zero velocity", "[core][integrator]") {
  ElementStore s;
  s.add_element(Vec3(1.0, 0.0, 0.0), Quat::Identity(), 1e-3, 1e-3, 1000.0);
  s.fixed[0] = 1;
  s.force[0] = Vec3(1.0, 2.0, 3.0);
  s.torque[0] = Vec3(1e-3, 0.0, 0.0);
  kick(s, 1e-3);
  drift(s, 1e-3);
  CHECK(s.position[0] == Vec3(1.0, 0.0, 0.0));
  CHECK(s.velocity[0] == Vec3::Zero());
  CHECK(s.angular_velocity[0] == Vec3::Zero());
  s.velocity[0] = Vec3(1.0, 0.0, 0.0);
  hold_fixed(s);
  CHECK(s.velocity[0] == Vec3::Zero());
}

TEST_CASE("global damping decays the velocity at the rate gamma", "[core][integrator]") {
  // The damping force -gamma m v is evaluated after the drift from the half-step velocity,
  // so the half-step velocities shrink by (1 - gamma dt) per step and
  //   v_N = (1 - gamma dt/2)^2 (1 - gamma dt)^(N-1) v_0,
  // which tends to e^{-gamma t} with relative error ~ N (gamma dt)^2 / 2 (first order in dt).
  ElementStore s;
  s.add_element(Vec3::Zero(), Quat::Identity(), 1e-3, 1e-3, 1000.0);
  s.velocity[0] = Vec3(1.0, 0.0, 0.0);
  s.angular_velocity[0] = Vec3(0.0, 0.0, 10.0);  // along the axis: I_lab w = I_a w
  const double gamma = 50.0, dt = 1e-5;
  const ForceLaw damping = [&](ElementStore& st) { add_body_forces(st, Vec3::Zero(), gamma); };
  damping(s);
  const int steps = 2000;
  for (int n = 0; n < steps; ++n)
    step(s, dt, damping);
  const double g = gamma * dt;
  const double discrete = (1.0 - 0.5 * g) * (1.0 - 0.5 * g) * std::pow(1.0 - g, steps - 1);
  // The discrete factor itself: products of 2000 roundings, 1e-12 relative.
  CHECK(s.velocity[0].x() == Approx(discrete).epsilon(1e-12));
  CHECK(s.angular_velocity[0].z() == Approx(10.0 * discrete).epsilon(1e-12));
  // Against e^{-gamma t}: N g^2 / 2 = 2.5e-4 predicted, so 5e-4.
  CHECK(s.velocity[0].x() == Approx(std::exp(-gamma * steps * dt)).epsilon(5e-4));
}
