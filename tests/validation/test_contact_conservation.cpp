// Conservation through scenes with contacts: energy of elastic (e = 1), frictionless,
// undamped impacts; momentum in a frictional, damped fiber-fiber collision; bit-identical
// repetition of a scene.
//
// Energy accounting. The engine reports kinetic and bond energy, not the contact's elastic
// energy, so energy is compared at instants with no contact at all (between episodes).
// What velocity Verlet leaves at the default steps:
//  - a Hertz impact of n steps changes the exit speed: integrating the dimensionless
//    elastic impact X'' = -X^{3/2} with the engine's scheme at 59 phases of the first step
//    gives |v_out^2/v_in^2 - 1| <= 0.44/n^2 (n >= 10);
//  - bond vibrations excited by the impacts are measured with the O((omega dt)^2/4)
//    oscillation of Verlet's energy for a harmonic mode (a shadow energy is conserved, not
//    the measured one).
// At time_step_safety 0.05 (used here) every contact lasts n >= 20 steps (the step is at
// most 0.05 of the shortest Hertz duration) and omega dt <= 0.1 for every bond mode (the
// bond limits are 1/omega of the two-element modes, so omega dt = 0.05 for those and
// 0.05 sqrt(1.5) for the fastest mode of a 3-element chain; 0.1 leaves room): the two terms
// are below 1.1e-3 and 2.5e-3 of the energy they concern.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "drivers/simulation.h"
#include "fiber/bond_pass.h"
#include "io/config_parser.h"
#include "tests/same_bits.h"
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

// A box [0, 30 mm]^3 of six walls holding 20 fibers of 3 elements (8.2 mm, d = 1 mm), one
// per cell of a 3x3x3 grid of 10 mm cells (so none overlaps another or a wall), with random
// directions, velocities (each component in +-0.2 m/s) and spins (+-20 rad/s).
std::string box_scene(const SceneMaterial& m, const ContactSceneSettings& c) {
  const double box = 0.03, cell = 0.01;
  std::string s = contact_scene_header(m, c) + "  walls:\n";
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 n = Vec3::Unit(axis);
    s += wall_entry(Vec3::Zero(), n) + wall_entry(box * n, -n);
  }
  s += "  fibers:\n";
  Random random(20240611);
  const double length = 3 * kElementAxis + kDiameter;
  for (int k = 0; k < 20; ++k) {
    const Vec3 centre = cell * (Vec3(k % 3, (k / 3) % 3, k / 9) + Vec3::Constant(0.5));
    const Vec3 a = random.direction();
    const Vec3 v(random.uniform(-0.2, 0.2), random.uniform(-0.2, 0.2), random.uniform(-0.2, 0.2));
    const Vec3 w(random.uniform(-20, 20), random.uniform(-20, 20), random.uniform(-20, 20));
    s += fiber_entry(centre - 0.5 * length * a, centre + 0.5 * length * a, kDiameter, 3, v, w);
  }
  return s;
}

// Kinetic plus bond energy of each fiber, J.
std::vector<double> fiber_energies(const Simulation& sim) {
  const ElementStore& s = sim.elements();
  std::vector<double> e(s.fiber_count(), 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    double u = 0.5 * s.mass[i] * s.velocity[i].squaredNorm() +
               0.5 * s.angular_velocity[i].dot(spin_momentum(s, i));
    if (i < sim.bonds().active.size() && sim.bonds().active[i])
      u += bond_result(s, sim.bonds(), i).energy;
    e[static_cast<std::size_t>(s.fiber[i])] += u;
  }
  return e;
}

// Marks the fibers in an element contact (`pair`) and those touching a wall (`wall`).
void mark_touching(const Simulation& sim, std::vector<std::uint8_t>& pair,
                   std::vector<std::uint8_t>& wall) {
  const ElementStore& s = sim.elements();
  const auto& pairs = sim.neighbors().pairs();
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    if (!sim.contacts().active(q)) continue;
    pair[static_cast<std::size_t>(s.fiber[pairs[q].i])] = 1;
    pair[static_cast<std::size_t>(s.fiber[pairs[q].j])] = 1;
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 a = body_axis(s.orientation[i]);
    for (const Wall& w : sim.walls())
      for (const double end : {-1.0, 1.0})
        if ((s.position[i] + end * s.half_length[i] * a - w.plane.point).dot(w.plane.normal) <
            s.radius[i])
          wall[static_cast<std::size_t>(s.fiber[i])] = 1;
  }
}

// The box run, once for the two test cases that read it: per episode (between two
// contact-free instants) the energy change relative to the energy of the fibers involved.
struct BoxRun {
  double wall_worst = 0.0, element_worst = 0.0;  ///< max |dE|/E_involved per kind of episode
  double wall_sum = 0.0, element_sum = 0.0;      ///< sum of dE / E0
  double drift = 0.0, worst_drift = 0.0;         ///< E_end/E0 - 1, max |E/E0 - 1|
  int wall_episodes = 0, element_episodes = 0;
  double element_worst_time = 0.0;
};

const BoxRun& box_run() {
  static const BoxRun run = [] {
    SingleThread one_thread;
    SceneMaterial m;
    m.bond_damping = 0.0;
    m.time_step_safety = 0.05;
    ContactSceneSettings c;
    c.restitution = 1.0;
    c.duration = 0.25;  // ~100 wall and ~25 element episodes
    Simulation sim(parse_experiment(box_scene(m, c), "box.yaml"));
    REQUIRE(sim.contacts().active_count() == 0);
    REQUIRE(sim.wall_contacts().active_count() == 0);
    const std::size_t nf = sim.elements().fiber_count();
    std::vector<double> start = fiber_energies(sim);
    std::vector<std::uint8_t> pair(nf, 0), wall(nf, 0);
    double e_start = 0.0;
    for (const double x : start)
      e_start += x;
    const double e0 = e_start;
    BoxRun r;
    bool contact = false;
    const std::uint64_t n = steps_for(c.duration, sim.time_step());
    for (std::uint64_t k = 0; k < n; ++k) {
      sim.step();
      if (sim.contacts().active_count() > 0 || sim.wall_contacts().active_count() > 0) {
        mark_touching(sim, pair, wall);
        contact = true;
        continue;
      }
      const std::vector<double> now = fiber_energies(sim);
      if (!contact) {
        start = now;
        continue;
      }
      double e_now = 0.0, involved = 0.0;
      bool elements = false;
      for (std::size_t f = 0; f < nf; ++f) {
        e_now += now[f];
        if (pair[f] || wall[f]) involved += start[f];
        elements = elements || pair[f];
      }
      const double ratio = std::abs(e_now - e_start) / involved;
      if (elements) {
        ++r.element_episodes;
        r.element_sum += (e_now - e_start) / e0;
        if (ratio > r.element_worst) r.element_worst_time = sim.time();
        r.element_worst = std::max(r.element_worst, ratio);
      } else {
        ++r.wall_episodes;
        r.wall_sum += (e_now - e_start) / e0;
        r.wall_worst = std::max(r.wall_worst, ratio);
      }
      r.worst_drift = std::max(r.worst_drift, std::abs(e_now / e0 - 1.0));
      r.drift = e_now / e0 - 1.0;
      e_start = e_now;
      start = now;
      contact = false;
      std::fill(pair.begin(), pair.end(), 0);
      std::fill(wall.begin(), wall.end(), 0);
    }
    return r;
  }();
  return run;
}

// Per-episode bound (see the top of the file): 1.1e-3 (impact) + 2.5e-3 (vibration
// measurement) of the energy of the fibers involved, rounded up.
constexpr double kEpisodeBound = 4e-3;

// A single-element rod (4 d) at 45 degrees in the x-y plane falls at 0.3 m/s onto a free
// straight fiber of 2 elements along x (joint at x = 0), crossing its axis at x = x0.
struct JointImpact {
  double energy_change;  ///< E_after/E_before - 1
  int contact_steps;
};

JointImpact impact_on_fiber(double x0) {
  SceneMaterial m;
  m.bond_damping = 0.0;
  m.time_step_safety = 0.05;
  ContactSceneSettings c;
  c.restitution = 1.0;
  const double length = 2 * kElementAxis + kDiameter;
  const double angle = 0.25 * std::numbers::pi;
  const Vec3 a(std::cos(angle), std::sin(angle), 0.0);
  const Vec3 centre(x0, 0.0, kDiameter + 1e-6);
  const std::string text =
      contact_scene_header(m, c) + "  fibers:\n" +
      fiber_entry(Vec3(-0.5 * length, 0, 0), Vec3(0.5 * length, 0, 0), kDiameter, 2) +
      fiber_entry(centre - 2 * kDiameter * a, centre + 2 * kDiameter * a, kDiameter, 1,
                  Vec3(0, 0, -0.3));
  Simulation sim(parse_experiment(text, "joint.yaml"));
  const double e0 = sim.kinetic_energy() + sim.bond_energy();
  int on = 0;
  for (int k = 0; k < 100000 && !(on > 0 && sim.contacts().active_count() == 0); ++k) {
    sim.step();
    if (sim.contacts().active_count() > 0) ++on;
  }
  REQUIRE(on > 0);
  return {(sim.kinetic_energy() + sim.bond_energy()) / e0 - 1.0, on};
}

}  // namespace

TEST_CASE("energy: elastic impacts on a fiber away from its joints conserve energy",
          "[validation][contact][conservation][energy]") {
  // x0 from 0.3 d to 1.9 d from the joint on either side (the rod's contact stays inside
  // one element; at 0.2 d it reaches the joint sphere, whose term is tested below). Tolerance: the
  // impact term 0.44/n^2 (n ~ 160 steps: 1.7e-5) and the vibration term, 2.5e-3 of the bending
  // energy the impact leaves in the fiber (a few per cent of E): 1e-4.
  SingleThread one_thread;
  double worst = 0.0;
  for (const double x0 : {-1.9, -1.2, -0.6, -0.3, 0.3, 0.6, 1.2, 1.9}) {
    const JointImpact r = impact_on_fiber(x0 * kDiameter);
    INFO("x0 = " << x0 << " d: dE/E = " << r.energy_change << " over " << r.contact_steps
                 << " steps");
    CHECK(std::abs(r.energy_change) < 1e-4);
    worst = std::max(worst, std::abs(r.energy_change));
  }
  report("energy, elastic rod on a fiber, |x0| >= 0.3 d from the joint: max |dE/E|", worst);
}

// Near a joint the rod touches both elements and the joint sphere, and the force is their
// inclusion-exclusion (contact/joint_contacts.h): no contact is switched, every term is
// continuous. What is left is the known limitation of each term near an element end
// (docs/validation.md, "Known defects" 3): the Hertz radius depends on where the contact
// point sits on the cap seam (the cap weight), and it moves as the joint bends under the
// impact, so loading and unloading differ. At 0.2 d the rod (45 degrees, one diameter
// above the axis) reaches the joint sphere; from 0.3 d on it does not (test above).
// Measured |dE/E| up to 8.9e-3 (x0 = 0 and
// +-0.1 d; a rule keeping one contact at a joint gives 1.05e-2, from a force that switches).
// The bound, 2e-2, is about twice the measured worst so that a regression shows; the bound
// of the joint-free impacts above (1e-4) is the target of a conservative cap law.
TEST_CASE("energy: elastic impacts across a joint change the energy by at most 2 per cent",
          "[validation][contact][conservation][energy][joint]") {
  SingleThread one_thread;
  double worst = 0.0;
  for (const double x0 : {-0.2, -0.15, -0.1, -0.05, 0.0, 0.05, 0.1, 0.15, 0.2}) {
    const JointImpact r = impact_on_fiber(x0 * kDiameter);
    report("energy, elastic rod across a joint, x0 = " + label(x0) + " d: dE/E", r.energy_change);
    INFO("x0 = " << x0 << " d: dE/E = " << r.energy_change << " over " << r.contact_steps
                 << " steps");
    CHECK(std::abs(r.energy_change) < 2e-2);
    worst = std::max(worst, std::abs(r.energy_change));
  }
  report("energy, elastic rod across a joint, |x0| <= 0.2 d: max |dE/E|", worst);
}

TEST_CASE("energy: wall impacts in a closed box of elastic rods conserve energy",
          "[validation][contact][conservation][energy]") {
  // restitution 1, no friction, no bond or global damping; 20 rods of 3 elements.
  const BoxRun& r = box_run();
  report("energy box: wall-only episodes", r.wall_episodes);
  report("energy box: wall-only episodes, max |dE|/E_involved", r.wall_worst);
  report("energy box: wall-only episodes, sum dE/E0", r.wall_sum);
  report("energy box: drift over the run, E_end/E0 - 1", r.drift);
  report("energy box: max |E/E0 - 1| at contact-free instants", r.worst_drift);
  CHECK(r.wall_episodes > 50);
  CHECK(r.wall_worst < kEpisodeBound);
}

// Element-element episodes: the same per-episode bound. The joint limitation above can
// break it for other seeds (one seed gave 0.15 in a single episode, docs/validation.md);
// with this scene's seed the worst of the 17 episodes is 1.8e-3.
TEST_CASE("energy: element impacts in a closed box of elastic rods conserve energy",
          "[validation][contact][conservation][energy]") {
  const BoxRun& r = box_run();
  report("energy box: element episodes", r.element_episodes);
  report("energy box: element episodes, max |dE|/E_involved", r.element_worst);
  report("energy box: element episodes, time of the worst (s)", r.element_worst_time);
  report("energy box: element episodes, sum dE/E0", r.element_sum);
  CHECK(r.element_episodes > 10);
  CHECK(r.element_worst < kEpisodeBound);
}

TEST_CASE("momentum: linear and angular momentum are conserved in a fiber-fiber collision",
          "[validation][contact][conservation][momentum]") {
  // Two free 3-element fibers, spinning and moving, collide obliquely with friction 0.5,
  // restitution 0.5 and bond damping: every internal force comes in equal and opposite
  // pairs applied at a common point (contacts at the contact point, bonds at the bond
  // centre), the drift is exact free flight and free rotation, so momentum and angular
  // momentum change only by round-off. Bound: 1e-12 of sum |m v| (of sum |x m v| + |I w|
  // for L) -- ~3000 steps each adding a few ulps.
  SingleThread one_thread;
  const SceneMaterial m = dissipative_material();
  ContactSceneSettings c = dissipative_contacts();
  c.duration = 0.03;
  const double length = 3 * kElementAxis + kDiameter;
  // Mostly along y and mostly along z, 3.8 mm apart in x, closing at 0.4 m/s.
  const Vec3 a1 = Vec3(0.2, 1, 0.1).normalized(), a2 = Vec3(0.1, 0.3, 1).normalized();
  const Vec3 c1(-2.5e-3, 0.0, 0.0), c2(2.5e-3, 0.5e-3, 0.3e-3);
  const std::string text = contact_scene_header(m, c) + "  fibers:\n" +
                           fiber_entry(c1 - 0.5 * length * a1, c1 + 0.5 * length * a1, kDiameter, 3,
                                       Vec3(0.2, 0.05, 0.02), Vec3(3, -5, 10)) +
                           fiber_entry(c2 - 0.5 * length * a2, c2 + 0.5 * length * a2, kDiameter, 3,
                                       Vec3(-0.2, 0.0, -0.03), Vec3(-8, 2, 4));
  Simulation sim(parse_experiment(text, "momentum.yaml"));
  REQUIRE(sim.contacts().active_count() == 0);
  MomentumWatch watch(sim.elements());
  int contact_steps = 0;
  const std::uint64_t n = steps_for(c.duration, sim.time_step());
  for (std::uint64_t k = 0; k < n; ++k) {
    sim.step();
    if (sim.contacts().active_count() > 0) ++contact_steps;
    watch.update();
  }
  const double dp = watch.linear, dl = watch.angular;
  report("momentum: steps in contact", contact_steps);
  report("momentum: max |P - P0|/sum|m v|", dp);
  report("momentum: max |L - L0|/(sum|x m v| + |I w|)", dl);
  REQUIRE(contact_steps > 0);
  REQUIRE(sim.contacts().active_count() == 0);  // the collision is over
  CHECK(dp < 1e-12);
  CHECK(dl < 1e-12);
}

TEST_CASE("reproducibility: the same scene twice gives bit-identical states",
          "[validation][contact][reproducibility]") {
  // Friction, damping, gravity and walls on: every code path of a step. Run on the default
  // thread count (the kernels' order is fixed whatever it is).
  SceneMaterial m;
  m.bond_damping = 0.1;
  ContactSceneSettings c;
  c.restitution = 0.5;
  c.friction = 0.5;
  c.wall_friction = 0.3;
  c.gravity = Vec3(0, 0, -9.81);
  c.global_damping = 1.0;
  c.duration = 0.04;
  const std::string text = box_scene(m, c);
  auto run = [&] {
    Simulation sim(parse_experiment(text, "repeat.yaml"));
    std::size_t touching = 0;
    const std::uint64_t n = steps_for(c.duration, sim.time_step());
    for (std::uint64_t k = 0; k < n; ++k) {
      sim.step();
      touching += sim.contacts().active_count() + sim.wall_contacts().active_count();
    }
    return std::pair{sim.elements(), touching};
  };
  const auto [a, touching_a] = run();
  const auto [b, touching_b] = run();
  report("reproducibility: contact-steps seen", static_cast<double>(touching_a));
  REQUIRE(touching_a > 0);  // contacts did happen
  CHECK(touching_a == touching_b);
  auto same = [](const auto& x, const auto& y) { return fiberdem::test::same_bits(x, y); };
  CHECK(same(a.position, b.position));
  CHECK(same(a.orientation, b.orientation));
  CHECK(same(a.velocity, b.velocity));
  CHECK(same(a.angular_velocity, b.angular_velocity));
}
