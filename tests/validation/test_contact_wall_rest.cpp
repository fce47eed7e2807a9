// Fibers at rest and sliding on a wall under gravity.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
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

double effective_modulus_wall(const SceneMaterial& m) {
  return m.youngs_modulus / (1.0 - m.poisson_ratio * m.poisson_ratio);
}

// Hertz overlap of a sphere-plane contact (R* = r) carrying force f.
double hertz_overlap(const SceneMaterial& m, double f) {
  return std::pow(3.0 * f / (4.0 * effective_modulus_wall(m) * std::sqrt(kRadius)), 2.0 / 3.0);
}

double element_mass(const SceneMaterial& m) {
  return capsule_mass(m.density, kRadius, kElementAxis).mass;
}

}  // namespace

TEST_CASE("explore drop", "[validation][contact][wall]") {
  SingleThread one;
  SceneMaterial m;
  m.bond_damping = std::getenv("BD") ? std::atof(std::getenv("BD")) : 0.1;
  ContactSceneSettings c;
  c.gravity = Vec3(0, 0, -kG);
  c.restitution = 0.5;
  c.wall_friction = std::getenv("MU") ? std::atof(std::getenv("MU")) : 0.3;
  c.global_damping = std::getenv("GAMMA") ? std::atof(std::getenv("GAMMA")) : 20.0;
  c.duration = 1.0;
  const int n = std::getenv("N") ? std::atoi(std::getenv("N")) : 4;
  const double length = n * kElementAxis + kDiameter;
  const double tilt = 10.0 * std::numbers::pi / 180.0;
  const Vec3 axis(std::cos(tilt), 0.0, std::sin(tilt));
  const Vec3 first_cap(0.0, 0.0, kRadius + 0.5e-3);
  const Vec3 start = first_cap - kRadius * axis;
  const Vec3 end = start + length * axis;
  const std::string text = contact_scene_header(m, c) + "  walls:\n" +
                           wall_entry(Vec3::Zero(), Vec3::UnitZ()) + "  fibers:\n" +
                           fiber_entry(start, end, kDiameter, n, Vec3(0.01, 0.005, 0.0));
  Simulation sim(parse_experiment(text, "drop.yaml"));
  const double delta_s = hertz_overlap(m, 0.5 * element_mass(m) * kG);
  std::printf("dt %g delta_s %g\n", sim.time_step(), delta_s);
  for (int k = 0; k < (std::getenv("LONG") ? 60 : 20); ++k) {
    sim.advance(0.05);
    const ElementStore& s = sim.elements();
    double dz = 0, vmax = 0, tilt_max = 0;
    for (std::size_t e = 0; e < s.size(); ++e) {
      dz = std::max(dz, std::abs(s.position[e].z() - (kRadius - delta_s)));
      vmax = std::max(vmax, s.velocity[e].norm());
      tilt_max = std::max(tilt_max, std::abs(body_axis(s.orientation[e]).z()));
    }
    std::printf("t=%.2f dz/delta_s %.3e vmax %.3e axis_z %.3e Fwall/W+1 %.3e contacts %d\n", sim.time(),
                dz / delta_s, vmax, tilt_max, sim.walls()[0].force.z() / (n * element_mass(m) * kG) + 1,
                sim.walls()[0].contacts);
    if (std::getenv("ENERGY")) std::printf("   KE %.10e Ub %.10e Ug %.10e\n", sim.kinetic_energy(), sim.bond_energy(), sim.gravity_energy());
  }
  if (std::getenv("JITTER")) {
    for (int k = 0; k < 12; ++k) {
      sim.step();
      const ElementStore& q = sim.elements();
      std::printf("step: v0 %s w0 %s | v1 %s f0 %s\n", yaml(q.velocity[0]).c_str(), yaml(q.angular_velocity[0]).c_str(), yaml(q.velocity[1]).c_str(), yaml(q.force[0]).c_str());
    }
    auto st = sim.wall_contacts();
    (void)st;
  }
  const ElementStore& s = sim.elements();
  double mass = 0;
  for (std::size_t e = 0; e < s.size(); ++e) {
    mass += s.mass[e];
    const double ds = hertz_overlap(m, 0.5 * s.mass[e] * kG);
    std::printf("e %zu mass %.6e z-(r-ds) %.3e axis %s v %s w %s\n", e, s.mass[e],
                (s.position[e].z() - (kRadius - ds))/ds, yaml(body_axis(s.orientation[e])).c_str(), yaml(s.velocity[e]).c_str(), yaml(s.angular_velocity[e]).c_str());
  }
  for (double f : sim.wall_contacts().normal_forces()) std::printf("fn %.6e (mg/2 %.6e)\n", f, 0.5 * element_mass(m) * kG);
  std::printf("wall force %s, weight %.6e\n", yaml(sim.walls()[0].force).c_str(), mass * kG);
}

TEST_CASE("explore incline", "[validation][contact][wall]") {
  SingleThread one;
  SceneMaterial m;
  m.bond_damping = 0.1;
  const double mu = 0.4;
  for (double ratio : {0.9, 1.1, 1.5}) {
    const double alpha = std::atan(ratio * mu);
    ContactSceneSettings c;
    c.gravity = kG * Vec3(std::sin(alpha), 0, -std::cos(alpha));
    c.restitution = 0.5;
    c.wall_friction = mu;
    c.duration = 1.0;
    const int n = 3;
    const double length = n * kElementAxis + kDiameter;
    const double delta_s = hertz_overlap(m, 0.5 * element_mass(m) * kG * std::cos(alpha));
    const double z = kRadius - delta_s;
    const std::string text = contact_scene_header(m, c) + "  walls:\n" +
                             wall_entry(Vec3::Zero(), Vec3::UnitZ()) + "  fibers:\n" +
                             fiber_entry(Vec3(0, 0, z), Vec3(length, 0, z), kDiameter, n);
    Simulation sim(parse_experiment(text, "incline.yaml"));
    auto com = [&](bool vel) {
      const ElementStore& s = sim.elements();
      Vec3 x = Vec3::Zero();
      double mass = 0;
      for (std::size_t e = 0; e < s.size(); ++e) {
        x += s.mass[e] * (vel ? s.velocity[e] : s.position[e]);
        mass += s.mass[e];
      }
      return Vec3(x / mass);
    };
    const Vec3 x0 = com(false);
    sim.advance(0.01);
    const Vec3 v1 = com(true), x1 = com(false);
    const double t1 = sim.time();
    sim.advance(0.04);
    const Vec3 v2 = com(true), x2 = com(false);
    const double a = (v2.x() - v1.x()) / (sim.time() - t1);
    const double expected = kG * (std::sin(alpha) - mu * std::cos(alpha));
    std::printf("ratio %.1f: a %.6e expected %.6e rel %.3e; x1-x0 %.3e x2-x1 %.3e v2 %.3e\n", ratio, a,
                expected, a / expected - 1, x1.x() - x0.x(), x2.x() - x1.x(), v2.x());
  }
}
