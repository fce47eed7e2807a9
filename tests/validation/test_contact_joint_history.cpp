// Contact history across the joints of a fiber, through a scene: a sphere pressed onto a
// long straight fiber by a constant force rolls along it, pushed by a small constant force,
// and crosses three joints.
//
// Set-up: a fiber of 6 elements (d = 1 mm, L_c = 2.4 d) along x, all elements fixed; a
// sphere of the same diameter on top, pressed by F_p = 1 mN, pushed along x by F_x = 2 uN,
// launched rolling at 0.1 m/s (w = v/r); friction 0.5, restitution 0.5, default time step.
// Joints at x = r + k L_c (2.9, 5.3, 7.7, 10.1 mm); the sphere starts at 3.5 mm, inside
// element 1, and in 45 ms rolls to 10.2 mm, over the joints 1|2, 2|3 and 3|4.
//
// Rolling without slip (the sticking regime): m a = F_x - f and I alpha = f r give the
// static friction f = F_x I/(I + m r^2) = (2/7) F_x = 0.57 uN, which the Mindlin spring must
// hold all the way (deep in sticking: mu F_p = 500 uN). What the joints must not do:
//  - reset the spring where the contact passes from element k to k+1: the spring of the new
//    contact must be the old one plus one step's increment, not zero;
//  - count the contact twice: exactly one counted contact on the sphere, and the normal
//    force the pressing force (not twice it).
// Neighbor-list rebuilds renumber the pair slots without a change of element; those are
// told apart by the element of the counted pair.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

constexpr double kDiameter = 1e-3;
constexpr double kRadius = 0.5 * kDiameter;
constexpr double kElementAxis = 2.4 * kDiameter;

struct StepRecord {
  int counted = 0;             ///< counted contacts on the sphere
  std::size_t element = 0;     ///< fiber element of the counted contact
  double normal = 0.0;         ///< sum of counted normal forces, N
  Vec3 force = Vec3::Zero();   ///< contact force on the sphere, N
  Vec3 spring = Vec3::Zero();  ///< spring of the counted contact after the step, m
  double x = 0.0, y = 0.0;     ///< sphere centre, m
};

}  // namespace

TEST_CASE("a sphere rolling along a fiber crosses its joints with one contact and its spring",
          "[validation][contact][joint]") {
  SingleThread one_thread;
  SceneMaterial m;
  ContactSceneSettings c;
  c.restitution = 0.5;
  c.friction = 0.5;
  c.duration = 0.045;
  const int n = 6;
  const double length = n * kElementAxis + kDiameter;
  const double press = 1e-3, push = 2e-6, v0 = 0.1;
  const Vec3 centre(kRadius + kElementAxis + 0.6e-3, 0.0, kDiameter + 1e-7);
  const Vec3 half(0.5 * kDiameter, 0, 0);
  const std::string text =
      contact_scene_header(m, c) + "  fibers:\n" +
      fiber_entry(Vec3::Zero(), Vec3(length, 0, 0), kDiameter, n, Vec3::Zero(), Vec3::Zero(),
                  "      fixed: [0, 1, 2, 3, 4, 5]\n") +
      fiber_entry(
          centre - half, centre + half, kDiameter, 1, Vec3(v0, 0, 0), Vec3(0, v0 / kRadius, 0),
          "      forces:\n        - {element: 0, force: " + yaml(Vec3(push, 0, -press)) + "}\n");
  Simulation sim(parse_experiment(text, "rolling.yaml"));
  const std::size_t sphere = n;
  const double f_static = 2.0 / 7.0 * push;

  std::vector<StepRecord> steps;
  const std::uint64_t count = steps_for(c.duration, sim.time_step());
  for (std::uint64_t k = 0; k < count; ++k) {
    sim.step();
    const ElementStore& s = sim.elements();
    StepRecord r;
    r.counted = static_cast<int>(sim.contacts().contacts_per_element()[sphere]);
    r.force = s.force[sphere] - s.external_force[sphere];  // no gravity, no damping
    r.x = s.position[sphere].x();
    r.y = s.position[sphere].y();
    const auto& pairs = sim.neighbors().pairs();
    for (std::size_t q = 0; q < pairs.size(); ++q) {
      if (!sim.contacts().active()[q]) continue;
      r.normal += sim.contacts().normal_force()[q];
      r.element = pairs[q].i == sphere ? pairs[q].j : pairs[q].i;
      r.spring = sim.contacts().history().state[q].spring_vector();
    }
    steps.push_back(r);
  }

  // Settled: the touchdown transient (normal and tangential oscillation) has decayed well
  // before the first joint (measured: |F_t/f - 1| < 1e-3 by 3 ms; the first joint is passed
  // at 15 ms).
  const std::size_t settled = steps_for(0.005, sim.time_step());
  int crossings = 0;
  double worst_normal = 0.0, worst_spring_ratio = 0.0, max_tangential = 0.0;
  double worst_force_step = 0.0;
  for (std::size_t k = settled; k < steps.size(); ++k) {
    const StepRecord& r = steps[k];
    INFO("step " << k << " at x = " << r.x);
    // Exactly one counted contact, every step.
    REQUIRE(r.counted == 1);
    // The normal force is the pressing force. The joint changes the contact's geometry
    // (the element-wise cap weight and chord near the element ends; a step of ~2.6 % of
    // F_p where the contact passes to the next element), so the sphere bobs: 5 % covers
    // that; a double count would give 2.
    worst_normal = std::max(worst_normal, std::abs(r.normal / press - 1.0));
    CHECK(std::abs(r.normal / press - 1.0) < 0.05);
    // Sticking throughout, and the sphere stays on the top line of the fiber (the scene
    // is exactly symmetric in y).
    const double tangential = std::abs(r.force.x());
    max_tangential = std::max(max_tangential, tangential);
    CHECK(tangential < c.friction * r.normal);
    CHECK(r.y == 0.0);
    worst_force_step = std::max(worst_force_step, (r.force - steps[k - 1].force).norm() / press);
    if (r.element != steps[k - 1].element) {
      ++crossings;
      // Hand-off: the new contact starts from the old spring. The change at this step must
      // look like any step's increment v_t dt: no more than three times the largest of the
      // 10 steps before. A reset would remove the whole spring, 50 times that here.
      double increment = 0.0;
      for (std::size_t j = k - 10; j < k; ++j)
        increment = std::max(increment, (steps[j].spring - steps[j - 1].spring).norm());
      const double jump = (r.spring - steps[k - 1].spring).norm();
      const double ratio = jump / increment;
      worst_spring_ratio = std::max(worst_spring_ratio, ratio);
      report("joint crossing " + std::to_string(crossings) + " at x = " + label(r.x * 1e3) +
                 " mm: |spring before| (m)",
             steps[k - 1].spring.norm());
      report("joint crossing " + std::to_string(crossings) +
                 ": spring change / largest of the 10 steps before",
             ratio);
      report("joint crossing " + std::to_string(crossings) + ": normal force step / F_p",
             (r.normal - steps[k - 1].normal) / press);
      CHECK(r.element == steps[k - 1].element + 1);
      CHECK(r.spring.norm() > 0.5 * steps[k - 1].spring.norm());
      CHECK(ratio < 3.0);
    }
  }
  report("rolling sphere: max |sum f_n / F_p - 1|", worst_normal);
  report("rolling sphere: max |F_t| / (2/7 F_x)", max_tangential / f_static);
  report("rolling sphere: max |F_t| / (mu F_p)", max_tangential / (c.friction * press));
  report("rolling sphere: largest step of the contact force / F_p", worst_force_step);
  CHECK(crossings == 3);
}

// Known limitation (docs/validation.md, "Known defects"): near a joint of a straight fiber
// the counted contact is that of one element, whose contact chord is cut by its end as if
// the fiber ended there, so the contact point shifts along the axis by micrometres. Under
// F_p = 1 mN that lever gives a rolling torque F_p dx that the spring must balance: the
// friction swings from f to about -13 f and +24 f over +-0.1 mm around each joint. For the
// union of the capsules (a straight cylinder) F_t = f throughout. What this test holds is
// that the spurious friction stays a small part of the friction available, so the sphere
// keeps sticking: measured max |F_t| = 2.75 % of mu F_p; bound 5 %.
TEST_CASE("the friction on a sphere rolling over a joint stays far below the Coulomb limit",
          "[validation][contact][joint]") {
  SingleThread one_thread;
  SceneMaterial m;
  ContactSceneSettings c;
  c.restitution = 0.5;
  c.friction = 0.5;
  c.duration = 0.02;  // over the first joint
  const int n = 6;
  const double length = n * kElementAxis + kDiameter;
  const double press = 1e-3, push = 2e-6, v0 = 0.1;
  const Vec3 centre(kRadius + kElementAxis + 0.6e-3, 0.0, kDiameter + 1e-7);
  const Vec3 half(0.5 * kDiameter, 0, 0);
  const std::string text =
      contact_scene_header(m, c) + "  fibers:\n" +
      fiber_entry(Vec3::Zero(), Vec3(length, 0, 0), kDiameter, n, Vec3::Zero(), Vec3::Zero(),
                  "      fixed: [0, 1, 2, 3, 4, 5]\n") +
      fiber_entry(
          centre - half, centre + half, kDiameter, 1, Vec3(v0, 0, 0), Vec3(0, v0 / kRadius, 0),
          "      forces:\n        - {element: 0, force: " + yaml(Vec3(push, 0, -press)) + "}\n");
  Simulation sim(parse_experiment(text, "rolling.yaml"));
  const double f_static = 2.0 / 7.0 * push;
  sim.advance(0.005);  // settled (see above)
  double worst = 0.0, largest = 0.0;
  while (sim.time() < c.duration) {
    sim.step();
    const ElementStore& s = sim.elements();
    const double f = -(s.force[n] - s.external_force[n]).x();
    worst = std::max(worst, std::abs(f / f_static - 1.0));
    largest = std::max(largest, std::abs(f));
  }
  report("rolling sphere over a joint: max |F_t/(2/7 F_x) - 1|", worst);
  report("rolling sphere over a joint: max |F_t| / (mu F_p)", largest / (c.friction * press));
  // Twice the measured 2.75 %: the contact-point shift of the limitation above would
  // have to double to fail it.
  CHECK(largest < 0.05 * c.friction * press);
}
