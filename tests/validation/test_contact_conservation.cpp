// Conservation through scenes with contacts: energy with elastic contacts in a closed box,
// momentum in a frictional fiber-fiber collision, and bit-identical repetition.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

constexpr double kDiameter = 1e-3;
constexpr double kElementAxis = 2.4 * kDiameter;

// A small deterministic generator (splitmix64), the same on every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  double uniform(double lo, double hi) {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }
  Vec3 direction() {
    for (;;) {
      const Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      if (v.norm() > 0.1 && v.norm() <= 1.0) return v.normalized();
    }
  }

 private:
  std::uint64_t state_;
};

// A box [0, B]^3 of six walls holding `count` fibers of 3 elements (8.2 mm, d = 1 mm), one
// per cell of a 3x3x3 grid of 10 mm cells (so none overlaps another or a wall), with random
// directions, velocities (each component in +-0.2 m/s) and spins (+-20 rad/s).
std::string box_scene(const SceneMaterial& m, const ContactSceneSettings& c, int count) {
  const double box = 0.03, cell = 0.01;
  std::string s = contact_scene_header(m, c) + "  walls:\n";
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 n = Vec3::Unit(axis);
    s += wall_entry(Vec3::Zero(), n) + wall_entry(box * n, -n);
  }
  s += "  fibers:\n";
  Random random(20240611);
  const double length = 3 * kElementAxis + kDiameter;
  for (int k = 0; k < count; ++k) {
    const Vec3 centre = cell * (Vec3(k % 3, (k / 3) % 3, k / 9) + Vec3::Constant(0.5));
    const Vec3 a = random.direction();
    const Vec3 v(random.uniform(-0.2, 0.2), random.uniform(-0.2, 0.2), random.uniform(-0.2, 0.2));
    const Vec3 w(random.uniform(-20, 20), random.uniform(-20, 20), random.uniform(-20, 20));
    s += fiber_entry(centre - 0.5 * length * a, centre + 0.5 * length * a, kDiameter, 3, v, w);
  }
  return s;
}

}  // namespace

TEST_CASE("explore energy", "[validation][contact][conservation]") {
  SingleThread one_thread;
  SceneMaterial m;
  m.bond_damping = 0.0;
  if (std::getenv("SAFETY")) m.time_step_safety = std::atof(std::getenv("SAFETY"));
  ContactSceneSettings c;
  c.restitution = 1.0;
  c.friction = 0.0;
  c.wall_friction = 0.0;
  c.duration = std::getenv("DUR") ? std::atof(std::getenv("DUR")) : 0.5;
  Simulation sim(parse_experiment(box_scene(m, c, 20), "box.yaml"));
  const double e0 = sim.kinetic_energy() + sim.bond_energy();
  REQUIRE(sim.contacts().active_count() == 0);
  const std::uint64_t n = steps_for(c.duration, sim.time_step());
  double worst = 0.0, last = 0.0;
  int element_steps = 0, wall_steps = 0, collisions = 0, wall_hits = 0;
  bool was_el = false;
  std::size_t prev_walls = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    sim.step();
    const std::size_t ec = sim.contacts().active_count(), wc = sim.wall_contacts().active_count();
    if (ec > 0) ++element_steps;
    if (wc > 0) ++wall_steps;
    if (ec > 0 && !was_el) ++collisions;
    if (wc > prev_walls) wall_hits += static_cast<int>(wc - prev_walls);
    was_el = ec > 0;
    prev_walls = wc;
    static double prev_e = e0;
    static bool had_el = false, had_wall = false;
    had_el |= ec > 0;
    had_wall |= wc > 0;
    if (ec == 0 && wc == 0) {
      const double e = sim.kinetic_energy() + sim.bond_energy();
      if (std::getenv("JUMPS") && std::abs(e - prev_e) > 1e-5 * e0)
        std::printf("t %.5f jump %.3e (el %d wall %d)\n", sim.time(), (e - prev_e) / e0, had_el, had_wall);
      prev_e = e;
      had_el = had_wall = false;
      worst = std::max(worst, std::abs(e / e0 - 1.0));
      last = e / e0 - 1.0;
    }
    if (std::getenv("TRACE") && k % 10000 == 0) std::printf("t %.3f last %.3e\n", sim.time(), last);
  }
  std::printf("dt %g steps %llu: worst %.3e last %.3e; element contact steps %d (starts %d), wall steps %d (hits %d), E0 %g\n",
              sim.time_step(), static_cast<unsigned long long>(n), worst, last, element_steps, collisions, wall_steps, wall_hits, e0);
}
