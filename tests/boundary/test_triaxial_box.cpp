// The triaxial box (boundary/triaxial_box.h): wall areas and stresses from the current wall
// positions and the contact forces, and the servo controller on model plants whose answer
// is known in closed form (a wall pressing a spring-damper backing, fixed or moving).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "boundary/triaxial_box.h"
#include "drivers/measurements.h"
#include "drivers/simulation.h"
#include "fiber/fiber_builder.h"

using namespace fiberdem;

namespace {

constexpr double kE = 6.35e6, kNu = 0.45, kRho = 1261.0;

// A sphere (a fiber of aspect ratio 1, one element) of radius r centred at c.
void add_sphere(ElementStore& s, const Vec3& c, double r) {
  add_straight_fiber(s, c - r * Vec3::UnitX(), c + r * Vec3::UnitX(), 2.0 * r, 1, kRho);
}

ExperimentConfig material_only() {
  ExperimentConfig c;
  c.experiment = ExperimentKind::triaxial;
  c.material.youngs_modulus = kE;
  c.material.poisson_ratio = kNu;
  c.contact.wall_friction = 0.0;
  return c;
}

// Hertz sphere on a rigid plane: F = (4/3) E* sqrt(r) delta^(3/2), E* = E/(1 - nu^2).
double hertz_wall_force(double r, double delta) {
  return 4.0 / 3.0 * kE / (1.0 - kNu * kNu) * std::sqrt(r) * std::pow(delta, 1.5);
}

}  // namespace

TEST_CASE("triaxial box: areas and volume follow the current wall positions",
          "[boundary][triaxial]") {
  std::vector<Wall> walls = make_box_walls(Vec3(0.0, 0.0, 0.0), Vec3(0.02, 0.03, 0.04));
  TriaxialBox box(walls);
  // Exact products of the binary fractions of the wall coordinates (one rounding each).
  CHECK(box.size().isApprox(Vec3(0.02, 0.03, 0.04), 1e-15));
  CHECK(box.area(BoxWall::top) == Approx(0.02 * 0.03).epsilon(1e-15));
  CHECK(box.area(BoxWall::bottom) == Approx(0.02 * 0.03).epsilon(1e-15));
  CHECK(box.area(BoxWall::x_min) == Approx(0.03 * 0.04).epsilon(1e-15));
  CHECK(box.area(BoxWall::y_max) == Approx(0.02 * 0.04).epsilon(1e-15));
  CHECK(box.volume() == Approx(0.02 * 0.03 * 0.04).epsilon(1e-15));
  // Move walls: the areas are those of the new box (not of the initial one).
  box.wall(BoxWall::y_max).plane.point.y() = 0.035;
  box.wall(BoxWall::top).plane.point.z() = 0.03;
  box.wall(BoxWall::x_min).plane.point.x() = 0.005;
  CHECK(box.area(BoxWall::x_max) == Approx(0.035 * 0.03).epsilon(1e-14));
  CHECK(box.area(BoxWall::top) == Approx(0.015 * 0.035).epsilon(1e-14));
  CHECK(box.area(BoxWall::y_min) == Approx(0.015 * 0.03).epsilon(1e-14));
  CHECK(box.volume() == Approx(0.015 * 0.035 * 0.03).epsilon(1e-14));
}

TEST_CASE("triaxial box: a wall's stress is the sum of its contact forces over its current area",
          "[boundary][triaxial]") {
  // Spheres at rest pressed into walls by known overlaps: each contact is a Hertz
  // sphere-plane contact (no damping at rest, no friction), so the expected wall force is
  // the sum of closed-form Hertz forces, independent of the wall pass.
  const double r = 1e-3;
  const Vec3 lo(0.0, 0.0, 0.0), hi(0.02, 0.03, 0.04);
  const double d1 = 1e-5, d2 = 3e-5, d3 = 2e-5;
  SimulationSetup setup;
  add_sphere(setup.elements, Vec3(hi.x() - r + d1, 0.010, 0.010), r);  // into x_max
  add_sphere(setup.elements, Vec3(hi.x() - r + d2, 0.020, 0.030), r);  // into x_max
  add_sphere(setup.elements, Vec3(0.010, 0.015, hi.z() - r + d3), r);  // into the top
  add_sphere(setup.elements, Vec3(0.010, 0.015, 0.020), r);            // free, in the middle
  setup.walls = make_box_walls(lo, hi);
  Simulation sim(material_only(), std::move(setup));  // computes the forces of this state
  TriaxialBox box(sim.walls());

  const double fx = hertz_wall_force(r, d1) + hertz_wall_force(r, d2);
  const double ft = hertz_wall_force(r, d3);
  // Tolerance: the overlaps are differences of coordinates ~0.02 m known to ~3e-18 m,
  // a relative error ~1e-12 of delta ~1e-5 m, x1.5 in the force.
  CHECK(box.normal_force(BoxWall::x_max) == Approx(fx).epsilon(1e-10));
  CHECK(box.stress(BoxWall::x_max) == Approx(fx / (0.03 * 0.04)).epsilon(1e-10));
  CHECK(box.stress(BoxWall::top) == Approx(ft / (0.02 * 0.03)).epsilon(1e-10));
  CHECK(box.stress(BoxWall::x_min) == 0.0);
  CHECK(box.stress(BoxWall::bottom) == 0.0);
  CHECK(box.lateral_stress() == Approx(0.25 * fx / (0.03 * 0.04)).epsilon(1e-10));
  CHECK(sim.walls()[static_cast<int>(BoxWall::x_max)].contacts == 2);
  // Newton's third law: the wall's force is minus the force on the spheres.
  CHECK(sim.elements().force[0].x() + sim.elements().force[1].x() == Approx(-fx).epsilon(1e-12));

  // The area, and so the stress, follows the walls across: widen the box in y by moving
  // y_max (which touches nothing) and the same force spreads over the larger area.
  box.wall(BoxWall::y_max).plane.point.y() = 0.045;
  CHECK(box.stress(BoxWall::x_max) == Approx(fx / (0.045 * 0.04)).epsilon(1e-10));

  // The solid fraction the test reports for this hand-placed configuration: four spheres
  // of radius r in the 0.02 x 0.045 x 0.04 box, exactly (4 (4/3) pi r^3) / V.
  const double spheres = 4.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  CHECK(solid_volume(sim.elements()) / box.volume() ==
        Approx(spheres / (0.02 * 0.045 * 0.04)).epsilon(1e-14));  // a few roundings
}

namespace {

// A model plant: the wall x_max presses on a backing of n equal contacts (total stiffness
// K, linear or Hertz-like) with Tsuji-like damping C = c_d sqrt(n m K), whose far side
// moves towards the wall at speed v_back. The contact force after a step of wall motion
// is F = K_el(x) + C v_close, x = overlap, v_close = closing speed (back speed minus the
// wall's outward speed): the force answers the wall speed at once through C, as the
// contacts of a packing do.
struct Plant {
  double k = 2e5;  // N/m (linear) or the Hertz constant (N/m^1.5)
  bool hertz = false;
  double c = 0.0;       // N s/m
  double v_back = 0.0;  // m/s towards the wall
  int contacts = 20;
  double overlap = 1e-5;  // m
  double elastic() const { return hertz ? k * std::pow(overlap, 1.5) : k * overlap; }
  double stiffness() const { return hertz ? 1.5 * k * std::sqrt(overlap) : k; }
};

struct ServoRun {
  std::vector<double> error;  // (F - pA)/(pA) after each step
  std::vector<double> speed;  // outward wall speed of each step
};

ServoRun run_servo(Plant plant, const ServoParams& servo, double dt, int steps) {
  std::vector<Wall> walls = make_box_walls(Vec3::Zero(), Vec3(0.02, 0.02, 0.02));
  TriaxialBox box(walls);
  for (BoxWall w : {BoxWall::top, BoxWall::x_min, BoxWall::y_min, BoxWall::y_max})
    box.set_control(w, WallControl::fixed);
  Wall& wall = box.wall(BoxWall::x_max);
  const double target = servo.pressure * box.area(BoxWall::x_max);
  ServoRun out;
  double closing = 0.0;
  for (int n = 0; n < steps; ++n) {
    // The wall pass: force (outward positive, so Wall::force is along the inward normal
    // reversed), stiffness and contact count.
    const double f = std::max(0.0, plant.elastic() + plant.c * closing);
    wall.force = -f * wall.plane.normal;
    wall.normal_stiffness = plant.overlap > 0 ? plant.stiffness() : 0.0;
    wall.contacts = plant.overlap > 0 ? plant.contacts : 0;
    out.error.push_back((f - target) / target);
    box.update_velocities(servo, dt);
    const double outward = -wall.velocity.dot(wall.plane.normal);
    out.speed.push_back(outward);
    move_walls(walls, dt);
    closing = plant.v_back - outward;
    plant.overlap += closing * dt;
  }
  return out;
}

double mean(const std::vector<double>& v, std::size_t from) {
  double s = 0.0;
  for (std::size_t i = from; i < v.size(); ++i)
    s += v[i];
  return s / static_cast<double>(v.size() - from);
}

// Sign changes of the step-to-step change of the relative error over [from, end): a
// two-step chatter flips every step. Changes below 1e-10 are left out: once converged the
// error is round-off of F (1e-16 relative), whose steps flip at random.
int wiggles(const std::vector<double>& v, std::size_t from) {
  int n = 0;
  for (std::size_t i = from + 2; i < v.size(); ++i) {
    const double a = v[i] - v[i - 1], b = v[i - 1] - v[i - 2];
    if (a * b < 0.0 && std::abs(a) > 1e-10 && std::abs(b) > 1e-10) ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("triaxial servo: converges on a damped backing without chatter",
          "[boundary][triaxial][servo]") {
  // The rubber numbers of the smoke test: dt = 8.6e-6 s, element mass 1.1e-4 kg,
  // K = 2e5 N/m over 20 contacts, restitution 0.5 -> C = c_d sqrt(n m K) = 7.4 N s/m,
  // r = C/(K dt) = 4.3: damping dominates the force's answer to the wall speed.
  const double dt = 8.6e-6, m = 1.1e-4;
  ServoParams servo;
  servo.pressure = 1e4;  // pA = 4 N on the 0.02 m square wall
  servo.max_speed = 0.02;
  servo.damping_factor = servo_damping_factor(0.5);
  servo.element_mass = m;
  servo.integral_steps = 0.0;
  Plant plant;
  plant.c = servo.damping_factor * std::sqrt(plant.contacts * m * plant.k);
  REQUIRE(plant.c / (plant.k * dt) > 3.0);

  SECTION("the gain of physics.md: G = alpha/(K dt + C) closes the error, all alpha") {
    for (double alpha : {0.1, 0.5, 1.0}) {
      INFO("alpha " << alpha);
      servo.gain = alpha;
      const ServoRun run = run_servo(plant, servo, dt, 4000);
      // Starts 50 % below the target (overlap 1e-5 m gives 2 N of 4 N). The error obeys
      // e' = (1 - alpha) e + alpha g e'' with g = r/(1 + r) = 0.81; its slowest root is
      // 0.99 at alpha 0.1 (1e-17 after 4000 steps) and 0.9 at alpha 1: converged to
      // round-off of F ~ 4 N (1e-9 relative is ample).
      CHECK(std::abs(run.error.back()) < 1e-9);
      // No chatter once the start-up is over: the negative root is -0.08 (alpha 0.1) and
      // -0.43 (alpha 0.5), so its alternation is gone within ~40 steps; at alpha 1 the
      // roots are +-0.9 but the start-up puts nothing on the alternating mode.
      CHECK(wiggles(run.error, 100) == 0);
    }
  }
  SECTION("the old gain alpha/(K dt), which ignores C, chatters at the cap for alpha 0.5") {
    servo.gain = 0.5;
    servo.damping_factor = 0.0;  // C left out of G
    const ServoRun run = run_servo(plant, servo, dt, 2000);
    // Loop gain alpha (1 + r) = 2.6 > 2: the error alternates every step and grows until
    // the speed cap holds it; it never settles (more than half the last steps flip).
    CHECK(wiggles(run.error, 1000) > 500);
    CHECK(std::abs(run.speed.back()) == Approx(servo.max_speed));
  }
  SECTION("a Hertz backing (stiffness grows with the force) converges too") {
    servo.gain = 0.5;
    plant.hertz = true;
    plant.k = 4.0 / std::pow(2e-5, 1.5);  // 4 N at 2e-5 m: starts at 35 % of the target
    const ServoRun run = run_servo(plant, servo, dt, 6000);
    CHECK(std::abs(run.error.back()) < 1e-9);  // as above: converged to round-off
    CHECK(wiggles(run.error, 200) == 0);
  }
}

TEST_CASE("triaxial servo: the integral term holds p while the wall has to move",
          "[boundary][triaxial][servo]") {
  // The backing closes in at 5 mm/s (a lateral wall during compression moves out at about
  // that, smoke test at 2/s): a proportional servo needs the steady error u/G to move at u.
  const double dt = 8.6e-6, m = 1.1e-4;
  ServoParams servo;
  servo.pressure = 1e4;
  servo.max_speed = 0.05;
  servo.damping_factor = servo_damping_factor(0.5);
  servo.element_mass = m;
  servo.gain = 0.5;
  Plant plant;
  plant.c = servo.damping_factor * std::sqrt(plant.contacts * m * plant.k);
  plant.v_back = 5e-3;
  plant.overlap = 2e-5;
  const double target = servo.pressure * 0.02 * 0.02;

  SECTION("proportional only: the steady error is u/G, as derived") {
    servo.integral_steps = 0.0;
    const ServoRun run = run_servo(plant, servo, dt, 3000);
    // G = alpha/(K dt + C); at steady state the wall moves at v_back, so e = v_back / G. The
    // damping force adds C (v_back - u) = 0 at steady state. Converged to 1e-6 of e after
    // 3000 steps (slow root ~0.9 per step).
    const double e = plant.v_back * (plant.k * dt + plant.c) / servo.gain / target;
    CHECK(run.error.back() == Approx(e).epsilon(1e-6));
    CHECK(e > 0.02);  // 2.9 % of p: beyond the 2 % the issue allows (the smoke test: 6-11 %)
  }
  SECTION("with the integral term the error averages to zero") {
    servo.integral_steps = 50.0;
    const ServoRun run = run_servo(plant, servo, dt, 20000);
    // The integral's time constant is n_I loop time constants, ~50 (1 + r)/alpha = 530
    // steps; after 20000 steps (38 of them) the remaining error is e^-38 of the initial.
    CHECK(std::abs(mean(run.error, 15000)) < 1e-6);
    CHECK(run.speed.back() == Approx(plant.v_back).epsilon(1e-6));
    CHECK(wiggles(run.error, 200) == 0);  // the integral adds no oscillation
  }
}

TEST_CASE("triaxial servo: without contact a wall closes in at the speed cap",
          "[boundary][triaxial][servo]") {
  std::vector<Wall> walls = make_box_walls(Vec3::Zero(), Vec3::Constant(0.02));
  TriaxialBox box(walls);
  ServoParams servo;
  servo.pressure = 1e4;
  servo.max_speed = 0.3;
  box.update_velocities(servo, 1e-6);
  CHECK(box.wall(BoxWall::bottom).velocity.norm() == 0.0);  // fixed
  for (BoxWall w : {BoxWall::top, BoxWall::x_min, BoxWall::x_max, BoxWall::y_min, BoxWall::y_max}) {
    const Wall& wl = box.wall(w);
    CHECK(wl.velocity.dot(wl.plane.normal) == Approx(0.3));  // inward at u_max
  }
  box.set_control(BoxWall::top, WallControl::prescribed);
  box.set_prescribed_speed(BoxWall::top, 0.01);
  box.update_velocities(servo, 1e-6);
  CHECK(box.wall(BoxWall::top).velocity.z() == Approx(-0.01));  // down at the set speed
}

TEST_CASE("triaxial servo: opposite walls cannot carry the sample sideways at rest",
          "[boundary][triaxial][servo]") {
  // A rigid sample of mass M between x_min and x_max, pressed on each by a linear backing
  // of stiffness K with Tsuji-like damping C (the plant above, on both sides), under the
  // global damping gamma of the preparation, in force balance at p. At the start the
  // sample and both walls drift along +x at V0, as the walls' integrals had learnt it
  // (x_min's outward integral -V0, x_max's +V0). Nothing holds the drift but gamma and the
  // walls, so the sample's speed must fall at least as fast as under gamma alone,
  // V0 exp(-gamma t). Were each wall to keep an integral of its own, the drift would stay
  // stored in them and decay at about kappa G gamma M/2 / (1 + kappa G M/2) = 1.8 /s with these
  // numbers (kappa = alpha K dt/((K dt + C) n_I dt) = 200 /s, G = 0.050 (m/s)/N): 86 % of V0 left
  // at t = 0.1 s instead of at most 13.5 %.
  const double dt = 8.6e-6, m = 1.1e-4, mass = 0.02, gamma = 20.0, v0 = 4e-3;
  ServoParams servo;
  servo.pressure = 1e4;  // pA = 4 N on the 0.02 m square walls
  servo.max_speed = 0.05;
  servo.damping_factor = servo_damping_factor(0.5);
  servo.element_mass = m;
  servo.gain = 0.5;
  servo.integral_steps = 50.0;
  const double k = 2e5;
  const int contacts = 20;
  const double c = servo.damping_factor * std::sqrt(contacts * m * k);

  std::vector<Wall> walls = make_box_walls(Vec3::Zero(), Vec3::Constant(0.02));
  TriaxialBox box(walls);
  for (BoxWall w : {BoxWall::top, BoxWall::y_min, BoxWall::y_max})
    box.set_control(w, WallControl::fixed);
  box.set_integral_speed(BoxWall::x_min, -v0);
  box.set_integral_speed(BoxWall::x_max, v0);
  const double target = servo.pressure * box.area(BoxWall::x_min);
  double overlap_min = target / k, overlap_max = target / k;  // at p
  double v = v0;
  Wall& lo = box.wall(BoxWall::x_min);
  Wall& hi = box.wall(BoxWall::x_max);
  double f_lo = target, f_hi = target;
  const int steps = 11628;  // 0.1 s
  for (int n = 0; n < steps; ++n) {
    for (Wall* w : {&lo, &hi}) {
      w->normal_stiffness = k;
      w->contacts = contacts;
    }
    lo.force = -f_lo * lo.plane.normal;
    hi.force = -f_hi * hi.plane.normal;
    box.update_velocities(servo, dt);
    move_walls(walls, dt);
    const double v_lo = lo.velocity.x(), v_hi = hi.velocity.x();
    overlap_min += (v_lo - v) * dt;
    overlap_max += (v - v_hi) * dt;
    f_lo = std::max(0.0, k * overlap_min + c * (v_lo - v));
    f_hi = std::max(0.0, k * overlap_max + c * (v - v_hi));
    v += ((f_lo - f_hi) / mass - gamma * v) * dt;
  }
  const double t = steps * dt;
  CHECK(std::abs(v) < v0 * std::exp(-gamma * t));
  // The box keeps its size and the walls their stress: the integral still serves the change
  // of size (tested above with one wall).
  CHECK(std::abs(f_lo - target) < 1e-6 * target);
  CHECK(std::abs(f_hi - target) < 1e-6 * target);
  CHECK(box.integral_speed(BoxWall::x_min) == box.integral_speed(BoxWall::x_max));
}
