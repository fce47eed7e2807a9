// Fibers on a wall under gravity, through scenes: a rod dropped tilted comes to rest flat
// on its Hertz overlap, and a fiber on an incline sticks below the friction angle and
// slides with a = g (sin alpha - mu cos alpha) above it.
//
// Statics of a straight fiber lying on a plane: every element touches with both axis
// ends, each a sphere-plane Hertz contact (R* = r, E* = E/(1 - nu^2), rigid wall). By
// symmetry each element carries its own weight on its two ends with no bond force, so each
// end carries f = m g/2 at the overlap delta_s = (3 f/(4 E* sqrt(r)))^{2/3} and every
// element centre sits at z = r - delta_s; the wall carries the whole weight.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

constexpr double kDiameter = 1e-3;
constexpr double kRadius = 0.5 * kDiameter;
constexpr double kElementAxis = 2.4 * kDiameter;  // the paper's Lc
constexpr double kG = 9.81;

// Hertz overlap of a sphere-plane contact (R* = r) carrying the force f.
double hertz_overlap(const SceneMaterial& m, double f) {
  const double e_star = m.youngs_modulus / (1.0 - m.poisson_ratio * m.poisson_ratio);
  return std::pow(3.0 * f / (4.0 * e_star * std::sqrt(kRadius)), 2.0 / 3.0);
}

double total_mass(const ElementStore& s) {
  double mass = 0.0;
  for (std::size_t e = 0; e < s.size(); ++e)
    mass += s.mass[e];
  return mass;
}

Vec3 centre_of_mass(const ElementStore& s, bool velocity) {
  Vec3 x = Vec3::Zero();
  for (std::size_t e = 0; e < s.size(); ++e)
    x += s.mass[e] * (velocity ? s.velocity[e] : s.position[e]);
  return x / total_mass(s);
}

struct RestState {
  double height_error = 0.0;      ///< max |z_e - (r - delta_s)|/delta_s
  double tilt = 0.0;              ///< max |axis_z| over the elements
  double wall_force_error = 0.0;  ///< |F_wall,z/(M g) + 1|
  int contacts = 0;
  double speed = 0.0;  ///< largest element speed, m/s
  double spin = 0.0;   ///< largest angular speed, rad/s
  double delta_s = 0.0;
};

RestState drop(double wall_friction) {
  SceneMaterial m;
  m.bond_damping = 0.1;
  ContactSceneSettings c;
  c.gravity = Vec3(0, 0, -kG);
  c.restitution = 0.5;
  c.wall_friction = wall_friction;
  // gamma t = 16 at the end of the run: the free motion left is e^{-16} = 1e-7 of the
  // impact speed (~0.1 m/s).
  c.global_damping = 20.0;
  c.duration = 0.8;
  const int n = 4;
  const double length = n * kElementAxis + kDiameter;
  const double tilt = 10.0 * std::numbers::pi / 180.0;
  const Vec3 axis(std::cos(tilt), 0.0, std::sin(tilt));
  // The lower cap 0.5 mm above the wall; a sideways velocity so that it lands generically.
  const Vec3 start = Vec3(0.0, 0.0, kRadius + 0.5e-3) - kRadius * axis;
  const std::string text =
      contact_scene_header(m, c) + "  walls:\n" + wall_entry(Vec3::Zero(), Vec3::UnitZ()) +
      "  fibers:\n" +
      fiber_entry(start, start + length * axis, kDiameter, n, Vec3(0.01, 0.005, 0.0));
  Simulation sim(parse_experiment(text, "drop.yaml"));
  sim.advance(c.duration);
  const ElementStore& s = sim.elements();
  RestState r;
  for (std::size_t e = 0; e < s.size(); ++e) {
    const double delta = hertz_overlap(m, 0.5 * s.mass[e] * kG);
    r.delta_s = delta;
    r.height_error =
        std::max(r.height_error, std::abs(s.position[e].z() - (kRadius - delta)) / delta);
    r.tilt = std::max(r.tilt, std::abs(body_axis(s.orientation[e]).z()));
    r.speed = std::max(r.speed, s.velocity[e].norm());
    r.spin = std::max(r.spin, s.angular_velocity[e].norm());
  }
  r.wall_force_error = std::abs(sim.walls()[0].force.z() / (total_mass(s) * kG) + 1.0);
  r.contacts = sim.walls()[0].contacts;
  return r;
}

}  // namespace

TEST_CASE("a fiber dropped tilted onto a wall comes to rest flat on its Hertz overlap",
          "[validation][contact][wall]") {
  SingleThread one_thread;
  SECTION("frictionless wall") {
    const RestState r = drop(0.0);
    report("drop, mu_wall = 0: max |z - (r - delta_s)|/delta_s", r.height_error);
    report("drop, mu_wall = 0: max |axis_z|", r.tilt);
    report("drop, mu_wall = 0: |F_wall/(M g) + 1|", r.wall_force_error);
    report("drop, mu_wall = 0: largest speed (m/s)", r.speed);
    // Both ends of all four elements on the wall.
    CHECK(r.contacts == 8);
    // Without friction nothing locks a deformation in: the fiber reaches the symmetric
    // state. Left: the damped motion (1e-7 of the impact) and round-off of heights
    // (1e-16 m against delta_s = 1.4e-7 m): 1e-6 delta_s.
    CHECK(r.height_error < 1e-6);
    // Flat: the ends of an element differ in height by L_c |axis_z| < 1e-6 delta_s.
    CHECK(r.tilt * kElementAxis < 1e-6 * r.delta_s);
    // Static to the residual motion: the wall carries the weight.
    CHECK(r.wall_force_error < 1e-6);
  }
  SECTION("frictional wall") {
    const RestState r = drop(0.3);
    report("drop, mu_wall = 0.3: max |z - (r - delta_s)|/delta_s", r.height_error);
    report("drop, mu_wall = 0.3: max |axis_z|", r.tilt);
    report("drop, mu_wall = 0.3: |F_wall/(M g) + 1|", r.wall_force_error);
    report("drop, mu_wall = 0.3: largest speed (m/s)", r.speed);
    report("drop, mu_wall = 0.3: largest spin (rad/s)", r.spin);
    CHECK(r.contacts == 8);
    // With friction the landing locks some bending into the fiber (the in-plane shape is
    // held by the sticking springs, ~4e-14 J of bond energy), which shifts weight between
    // the ends: the end forces spread by +-5 % about m g/2, so the overlaps by 2/3 of that.
    // 5 % of delta_s covers it; a missing or doubled contact would be off by 60 % or more.
    CHECK(r.height_error < 0.05);
    CHECK(r.tilt * kElementAxis < 0.1 * r.delta_s);
    CHECK(r.wall_force_error < 1e-6);
    // The locked-in bending relaxes by a slow roll of the fiber about its axis (sticking
    // contacts roll freely; the released bond energy feeds the global damping): ~1e-7 m/s
    // here. 1e-5 m/s is 1e-4 of the landing speed (0.1 m/s after the 0.5 mm fall).
    CHECK(r.speed < 1e-5);
  }
}

TEST_CASE("a fiber on an incline sticks below the friction angle and slides above it",
          "[validation][contact][wall]") {
  // A horizontal wall and gravity tilted by alpha: g = g (sin alpha, 0, -cos alpha). A
  // 3-element fiber along the slope direction x (so that friction pitches it, which the
  // two ends of each element resist, instead of rolling it), placed at the static overlap
  // of f = m g cos alpha/2 per end with no velocity, so the normal forces start balanced.
  SingleThread one_thread;
  const double mu = 0.4;
  SceneMaterial m;
  m.bond_damping = 0.1;
  for (const double ratio : {0.9, 1.1, 1.5}) {
    const double alpha = std::atan(ratio * mu);
    ContactSceneSettings c;
    c.gravity = kG * Vec3(std::sin(alpha), 0, -std::cos(alpha));
    c.restitution = 0.5;
    c.wall_friction = mu;
    c.duration = 0.05;
    const int n = 3;
    const double length = n * kElementAxis + kDiameter;
    // Element mass as the builder sets it, from a first parse.
    const std::string fibers_at =
        "  walls:\n" + wall_entry(Vec3::Zero(), Vec3::UnitZ()) + "  fibers:\n";
    double mass = 0.0;
    {
      const Simulation probe(
          parse_experiment(contact_scene_header(m, c) + fibers_at +
                               fiber_entry(Vec3(0, 0, 1), Vec3(length, 0, 1), kDiameter, n),
                           "probe.yaml"));
      mass = probe.elements().mass[0];
    }
    const double delta_s = hertz_overlap(m, 0.5 * mass * kG * std::cos(alpha));
    const double z = kRadius - delta_s;
    Simulation sim(
        parse_experiment(contact_scene_header(m, c) + fibers_at +
                             fiber_entry(Vec3(0, 0, z), Vec3(length, 0, z), kDiameter, n),
                         "incline.yaml"));
    const Vec3 x0 = centre_of_mass(sim.elements(), false);
    sim.advance(0.01);
    const Vec3 x1 = centre_of_mass(sim.elements(), false),
               v1 = centre_of_mass(sim.elements(), true);
    const double t1 = sim.time();
    sim.advance(0.04);
    const Vec3 x2 = centre_of_mass(sim.elements(), false),
               v2 = centre_of_mass(sim.elements(), true);
    const double dt = sim.time() - t1;
    const std::string tag = "incline tan(alpha) = " + label(ratio) + " mu";
    if (ratio < 1.0) {
      // Per end: load F_L = m g sin(alpha)/2 on a Mindlin spring k_t = 8 G* sqrt(r delta_s)
      // capped at F_c = mu m g cos(alpha)/2 (static displacement xi_s = F_L/k_t). Applied
      // suddenly, an undamped capped spring loads elastically to F_c/k_t, then slips at F_c
      // until the kinetic energy is spent against F_c - F_L: it stops after at most
      // x_max = F_c^2/(2 k_t (F_c - F_L)) = 5.6 xi_s here (damping only shortens it), and
      // sticks from then on.
      const double g_star =
          m.youngs_modulus / (2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio));
      const double k_t = 8.0 * g_star * std::sqrt(kRadius * delta_s);
      const double f_load = 0.5 * mass * kG * std::sin(alpha);
      const double f_cap = 0.5 * mu * mass * kG * std::cos(alpha);
      const double xi_s = f_load / k_t;
      const double x_max = f_cap * f_cap / (2.0 * k_t * (f_cap - f_load));
      report(tag + ": displacement in the first 10 ms / xi_s", (x1.x() - x0.x()) / xi_s);
      report(tag + ": bound x_max / xi_s", x_max / xi_s);
      report(tag + ": drift from 10 to 50 ms (m)", x2.x() - x1.x());
      report(tag + ": static Mindlin displacement xi_s (m)", xi_s);
      CHECK(std::abs(x1.x() - x0.x()) < x_max);
      // After 10 ms the tangential oscillation (omega_t ~ 6e3 rad/s, sticking damping ratio
      // ~0.2) has decayed by e^{-12}: any drift above 1e-4 xi_s would be creep or slip.
      CHECK(std::abs(x2.x() - x1.x()) < 1e-4 * xi_s);
    } else {
      const double a = (v2.x() - v1.x()) / dt;
      const double expected = kG * (std::sin(alpha) - mu * std::cos(alpha));
      report(tag + ": a/(g (sin alpha - mu cos alpha)) - 1", a / expected - 1.0);
      // Every end slides, so the friction is exactly mu times the normal forces, whose sum
      // differs from M g cos alpha only by the normal acceleration: a_x - expected = mu a_z
      // (round-off aside). Bound: mu |dv_z|/dt + 1e-9 of a.
      CHECK(std::abs(a - expected) <= mu * std::abs(v2.z() - v1.z()) / dt + 1e-9 * expected);
      CHECK(x2.x() - x1.x() > 0.0);
    }
  }
}
