// The joint terms of the contact pass (contact/joint_contacts.h) apply the force on a joint
// sphere to the two elements that carry it: half the force at each joint end plus half the
// moment about the joint centre. That must be the transpose of the joint sphere's velocity
// (the mean of the joint ends'), or momentum would not balance. Tested through a scene in
// which every kind of term acts: two 2-element fibers cross at their joints, so the pass
// has the four element pairs, the four joint-against-element terms and the
// joint-against-joint term, all touching.
#include <catch2/catch.hpp>
#include <cmath>

#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

constexpr double kDiameter = 1e-3;
constexpr double kElementAxis = 2.4 * kDiameter;

}  // namespace

TEST_CASE("momentum: a collision of two fibers at their joints conserves momentum",
          "[validation][contact][conservation][momentum][joint]") {
  // Fiber A along y with its joint at the origin; fiber B along x (tilted a little) with
  // its joint one diameter above, falling onto A at 0.3 m/s and spinning; friction 0.5,
  // restitution 0.5, bond damping on. Bound as for the fiber-fiber collision of
  // test_contact_conservation.cpp: 1e-12 of sum |m v| (of sum |x m v| + |I w| for L), a few
  // ulps per step over ~1000 steps.
  SingleThread one_thread;
  const SceneMaterial m = dissipative_material();
  const ContactSceneSettings c = dissipative_contacts();
  const double length = 2 * kElementAxis + kDiameter;
  const Vec3 a = Vec3::UnitY(), b = Vec3(1.0, 0.0, 0.05).normalized();
  const Vec3 centre_b(0.0, 0.0, kDiameter + 2e-6);
  const std::string text = contact_scene_header(m, c) + "  fibers:\n" +
                           fiber_entry(-0.5 * length * a, 0.5 * length * a, kDiameter, 2) +
                           fiber_entry(centre_b - 0.5 * length * b, centre_b + 0.5 * length * b,
                                       kDiameter, 2, Vec3(0.02, -0.01, -0.3), Vec3(4, 2, 6));
  Simulation sim(parse_experiment(text, "joints.yaml"));
  MomentumWatch watch(sim.elements());
  int steps_with_joint_pair = 0, most_terms = 0;
  bool started = false;
  for (int k = 0; k < 200000; ++k) {
    sim.step();
    watch.update();
    const JointContacts& joints = sim.contacts().joints();
    int joint_pair = 0;
    for (std::size_t t = 0; t < joints.terms().size(); ++t)
      if (joints.touching()[t] && joints.terms()[t].both_joints) ++joint_pair;
    most_terms = std::max(most_terms, static_cast<int>(joints.touching_count()));
    if (joint_pair > 0) ++steps_with_joint_pair;
    if (sim.contacts().history().touching_count() > 0) started = true;
    if (started && sim.contacts().history().touching_count() == 0) break;  // over
  }
  const double dp = watch.linear, dl = watch.angular;
  report("joint collision: steps with the joint-joint term touching", steps_with_joint_pair);
  report("joint collision: most joint terms touching at once", most_terms);
  report("joint collision: max |P - P0|/sum|m v|", dp);
  report("joint collision: max |L - L0|/(sum|x m v| + |I w|)", dl);
  REQUIRE(started);
  REQUIRE(sim.contacts().history().touching_count() == 0);  // the collision is over
  // Every kind of term took part: all five joint terms (4 against elements, 1 joint pair).
  CHECK(most_terms == 5);
  CHECK(steps_with_joint_pair > 10);
  CHECK(dp < 1e-12);
  CHECK(dl < 1e-12);
}
