// Restitution of head-on impacts through scenes as users write them: the measured
// e = -(v_n after)/(v_n before), taken once the contact has ended, must be the configured
// material.restitution at every impact speed (0.01, 0.1, 1 m/s), for two spheres, two
// crossed rods (perpendicular single-element fibers hitting at their middles), and a
// sphere, a rod standing on its end and a rod lying flat falling on a wall.
//
// Why e is speed independent: with Hertz's F = K delta^{3/2} and Tsuji's damping
// ~ delta^{1/4} v_n every such impact is one dimensionless ODE,
//   X'' = -max(0, X^{3/2} + 2 sqrt(5/6) |beta| sqrt(3/2) X^{1/4} X'),  X(0) = 0, X'(0) = 1,
// whose exit speed is e by the calibration of beta (contact/laws/tsuji_damping.h, exact to
// 1e-6). Crossed equal rods are Hertz with R* = r (R_e = r/sin 90 deg, elliptical factor 1);
// a rod on its end is a sphere-plane contact. All these impacts are central (the normal
// passes through both centres), so no rotation is excited.
//
// What remains is the time discretisation of the scene. Velocity Verlet on that ODE has a
// first-order error: the damping ~ X^{1/4} is singular where the contact opens and closes,
// and the step grid meets those instants at an arbitrary phase. Integrating the
// dimensionless ODE with the engine's scheme (force evaluated with the half-step velocity)
// for 10 to 370 steps per contact and 59 phases of the first contact step gives
//   max |e_measured/e - 1| * (steps in contact) = 1.36 (e = 0.3), 0.50 (e = 0.5), 0.10 (e = 0.9),
// nearly independent of the step count: the error is C_e/n. The tolerance is therefore
// 1.1 C_e/n_contact with n_contact the steps the contact lasted in the run (10 % margin for
// the phase sampling). Each case runs at the default time step (time_step_safety 0.2:
// 9 to 60 steps per contact) and at safety 0.02 (10x more), where the same bound is 10x
// tighter, so a speed- or model-dependent error above the discretisation would show.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "contact/laws/tsuji_damping.h"
#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

constexpr double kDiameter = 1e-3;
constexpr double kRadius = 0.5 * kDiameter;
// Initial gap between the surfaces. Free flight is exact, so it only sets how long the
// approach takes: 1e-3 d is crossed in 0.1 ms at the slowest speed.
constexpr double kGap = 1e-3 * kDiameter;

struct Impact {
  double restitution;  ///< measured
  int contact_steps;   ///< steps with the contact on
  Vec3 spin;           ///< largest angular velocity after the impact, rad/s
};

// Steps the scene until the contact has come and gone; `velocity` is the relative normal
// velocity (negative while approaching), `touching` whether the contact is on.
Impact run_impact(const std::string& text, const std::function<double(const Simulation&)>& velocity,
                  const std::function<bool(const Simulation&)>& touching) {
  Simulation sim(parse_experiment(text, "impact.yaml"));
  const double before = velocity(sim);
  int on = 0;
  for (int k = 0; k < 200000 && !(on > 0 && !touching(sim)); ++k) {
    sim.step();
    if (touching(sim)) ++on;
  }
  REQUIRE(on > 0);
  REQUIRE(!touching(sim));
  Vec3 spin = Vec3::Zero();
  for (std::size_t e = 0; e < sim.elements().size(); ++e)
    spin = spin.cwiseMax(sim.elements().angular_velocity[e].cwiseAbs());
  return {-velocity(sim) / before, on, spin};
}

std::string header(double e, double safety) {
  SceneMaterial m;
  m.time_step_safety = safety;
  ContactSceneSettings c;
  c.restitution = e;
  c.duration = 1.0;
  return contact_scene_header(m, c);
}

bool element_contact(const Simulation& s) {
  return s.contacts().active_count() > 0;
}
bool wall_contact(const Simulation& s) {
  return s.wall_contacts().active_count() > 0;
}

// Two spheres (a fiber of length d with one element is a sphere) approaching along x.
Impact spheres(double e, double v, double safety) {
  const double x = kRadius + 0.5 * kGap;
  const Vec3 half(0.5 * kDiameter, 0, 0);
  const std::string text =
      header(e, safety) + "  fibers:\n" +
      fiber_entry(Vec3(-x, 0, 0) - half, Vec3(-x, 0, 0) + half, kDiameter, 1, Vec3(0.5 * v, 0, 0)) +
      fiber_entry(Vec3(x, 0, 0) - half, Vec3(x, 0, 0) + half, kDiameter, 1, Vec3(-0.5 * v, 0, 0));
  return run_impact(
      text,
      [](const Simulation& s) { return (s.elements().velocity[1] - s.elements().velocity[0]).x(); },
      element_contact);
}

// Rods of 4 d tip to tip, one along x, one along y above it, approaching along z.
Impact crossed_rods(double e, double v, double safety) {
  const double half = 2.0 * kDiameter, z = kDiameter + kGap;
  const std::string text =
      header(e, safety) + "  fibers:\n" +
      fiber_entry(Vec3(-half, 0, 0), Vec3(half, 0, 0), kDiameter, 1, Vec3(0, 0, 0.5 * v)) +
      fiber_entry(Vec3(0, -half, z), Vec3(0, half, z), kDiameter, 1, Vec3(0, 0, -0.5 * v));
  return run_impact(
      text,
      [](const Simulation& s) { return (s.elements().velocity[1] - s.elements().velocity[0]).z(); },
      element_contact);
}

enum class Body { sphere, rod_on_end, rod_flat };

const char* name(Body b) {
  return b == Body::sphere ? "sphere" : b == Body::rod_on_end ? "rod on its end" : "flat rod";
}

// A body falling on the wall z = 0 (rods: one element, 4 d tip to tip).
Impact against_wall(Body body, double e, double v, double safety) {
  const double length = body == Body::sphere ? kDiameter : 4.0 * kDiameter;
  const Vec3 start =
      body == Body::rod_flat ? Vec3(-0.5 * length, 0, kRadius + kGap) : Vec3(0, 0, kGap);
  const Vec3 end =
      body == Body::rod_flat ? Vec3(0.5 * length, 0, kRadius + kGap) : Vec3(0, 0, kGap + length);
  const std::string text = header(e, safety) + "  walls:\n" +
                           wall_entry(Vec3::Zero(), Vec3::UnitZ()) + "  fibers:\n" +
                           fiber_entry(start, end, kDiameter, 1, Vec3(0, 0, -v));
  return run_impact(
      text, [](const Simulation& s) { return s.elements().velocity[0].z(); }, wall_contact);
}

// C_e of the discretisation bound C_e/n (see the top of the file).
double discretisation_constant(double e) {
  return e < 0.4 ? 1.36 : e < 0.7 ? 0.50 : 0.10;
}

void check_impact(const std::string& what, double e, double safety, const Impact& r) {
  const double error = r.restitution / e - 1.0;
  const double bound = 1.1 * discretisation_constant(e) / r.contact_steps;
  INFO(what << ": measured e = " << r.restitution << " over " << r.contact_steps
            << " steps, relative error " << error << ", bound " << bound);
  CHECK(std::abs(error) <= bound);
  // Central impacts: nothing may spin. Round-off of the contact geometry (~1e-16 m of lever
  // on 1e-4 N) gives angular velocities far below 1e-6 rad/s.
  CHECK(r.spin.maxCoeff() < 1e-6);
  (void)safety;
}

}  // namespace

TEST_CASE("restitution of head-on impacts is the configured e at 0.01 to 1 m/s",
          "[validation][contact][restitution]") {
  SingleThread one_thread;
  struct Case {
    std::string name;
    std::function<Impact(double, double, double)> run;
  };
  const std::vector<Case> cases = {
      {"two spheres", spheres},
      {"crossed rods", crossed_rods},
      {"sphere on a wall",
       [](double e, double v, double s) { return against_wall(Body::sphere, e, v, s); }},
      {"rod on its end on a wall",
       [](double e, double v, double s) { return against_wall(Body::rod_on_end, e, v, s); }}};
  for (const Case& c : cases) {
    for (const double safety : {0.2, 0.02}) {
      double worst = 0.0, lo = 1e300, hi = -1e300;
      for (const double e : {0.3, 0.5, 0.9}) {
        for (const double v : {0.01, 0.1, 1.0}) {
          const Impact r = c.run(e, v, safety);
          check_impact(
              c.name + ", e = " + label(e) + ", v = " + label(v) + " m/s, safety " + label(safety),
              e, safety, r);
          const double error = r.restitution / e - 1.0;
          worst = std::max(worst, std::abs(error));
          lo = std::min(lo, error * r.contact_steps / discretisation_constant(e));
          hi = std::max(hi, error * r.contact_steps / discretisation_constant(e));
        }
      }
      const std::string tag = "restitution, " + c.name + ", safety " + label(safety);
      report(tag + ": max |e/e_set - 1|", worst);
      report(tag + ": min of error n/C_e", lo);
      report(tag + ": max of error n/C_e", hi);
    }
  }
}

TEST_CASE("restitution of a rod landing flat on a wall is the configured e",
          "[validation][contact][restitution][wall]") {
  // A capsule lying flat touches the wall with both axis ends: two sphere-plane contacts
  // in parallel on one body. Each carries half the rod's weight and half its momentum, so
  // each must damp like a contact on half the mass; with the full mass on each, the damping
  // ratio is sqrt(2) too high and e falls to hertz_restitution(sqrt(2) beta) (0.39 for 0.5).
  // Same tolerance as above: the two contacts are identical copies of a sphere-plane impact.
  SingleThread one_thread;
  for (const double safety : {0.2, 0.02}) {
    double worst = 0.0;
    for (const double e : {0.3, 0.5, 0.9}) {
      const double beta = tsuji_beta_calibrated(e);
      report("flat rod: e with the full mass on each end, e = " + label(e),
             hertz_restitution(std::sqrt(2.0) * beta, true));
      for (const double v : {0.01, 0.1, 1.0}) {
        const Impact r = against_wall(Body::rod_flat, e, v, safety);
        check_impact(std::string(name(Body::rod_flat)) + ", e = " + label(e) + ", v = " + label(v) +
                         " m/s, safety " + label(safety),
                     e, safety, r);
        worst = std::max(worst, std::abs(r.restitution / e - 1.0));
      }
    }
    report("restitution, flat rod on a wall, safety " + label(safety) + ": max |e/e_set - 1|",
           worst);
  }
}
