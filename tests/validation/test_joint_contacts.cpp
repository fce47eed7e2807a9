// The joint terms of the contact pass (contact/joint_contacts.h) apply the force on a joint
// sphere to the two elements that carry it: half the force at each joint end plus half the
// moment about the joint centre. That must be the transpose of the joint sphere's velocity
// (the mean of the joint ends'), or momentum would not balance. Tested through a scene in
// which every kind of term acts: two 2-element fibers cross at their joints, so the pass
// has the four element pairs, the four joint-against-element terms and the
// joint-against-joint term, all touching.
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <set>
#include <tuple>

#include "contact/geometry/segment_segment.h"
#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "tests/drivers/crossed_pile.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

constexpr double kDiameter = 1e-3;
constexpr double kElementAxis = 2.4 * kDiameter;

using TermKey = std::tuple<std::uint32_t, std::uint32_t, bool>;

// Every term the list allows (both pairs of a joint against an element listed, all four
// for two joints), without on_rebuild's distance filter.
std::vector<JointTerm> candidate_terms(const ElementStore& s, const NeighborList& list) {
  std::vector<JointTerm> out;
  for (const ElementPair& p : list.pairs()) {
    const bool joint_i = joint_neighbor_slot(s, list, p.i, +1, p.j) != kNoSlot;
    const bool joint_j = joint_neighbor_slot(s, list, p.j, +1, p.i) != kNoSlot;
    if (joint_i) out.push_back({p.i, p.j, false});
    if (joint_j) out.push_back({p.j, p.i, false});
    if (joint_i && joint_j && pair_slot(list, p.i + 1, p.j + 1) != kNoSlot) {
      out.push_back({p.i, p.j, true});
      out.push_back({p.j, p.i, true});  // on_rebuild lists one of the two (by stable id)
    }
  }
  return out;
}

struct TermCount {
  long candidates = 0, listed = 0, touching = 0, missing = 0;
};

// Counts the candidate terms whose bodies touch by the full geometry (segment_segment) and
// those of them that are not listed.
void count_terms(const Simulation& sim, TermCount& count) {
  const ElementStore& s = sim.elements();
  const JointContacts& joints = sim.contacts().joints();
  std::set<TermKey> listed;
  for (const JointTerm& t : joints.terms()) {
    listed.insert({t.joint_i, t.j, t.both_joints});
    if (t.both_joints) listed.insert({t.j, t.joint_i, true});
  }
  const std::vector<JointTerm> candidates = candidate_terms(s, sim.neighbors());
  count.candidates += static_cast<long>(candidates.size());
  count.listed += static_cast<long>(joints.terms().size());
  for (const JointTerm& t : candidates) {
    const std::array<Capsule, 2> bodies = term_bodies(s, s.axis, t);
    if (!segment_segment(bodies[0], bodies[1]).touching) continue;
    ++count.touching;
    if (!listed.count({t.joint_i, t.j, t.both_joints})) ++count.missing;
  }
}

}  // namespace

TEST_CASE("joint terms: every term that touches is listed, after a build and after a restore",
          "[contact][joint]") {
  // on_rebuild lists only the terms whose bodies are within 2 skins of touching (nearer
  // ones cannot come to touch before the next rebuild). Checked at every step against the
  // full geometry of every term the list allows: three crossed layers of six 6-element
  // fibers, thrown and spun onto a floor with the default skin (the list is rebuilt a few
  // times), and a copy restored from its state in the middle of a list's life (the
  // elements have moved since the build).
  SingleThread one_thread;
  const std::string top = "experiment: scene\nname: near\nduration: 0.01\ngravity: [0, 0, -9.81]\n";
  const std::string text = test::crossed_pile_yaml(top, 3, 6, 6, 0.03, [](int layer, int k) {
    return test::PileFiber{static_cast<double>(k), 1e-4 * ((k + layer) % 3 - 1),
                           fmt::format("velocity: [{}, 0.02, -0.1], angular_velocity: [{}, 3, 0]",
                                       0.03 * (k % 2), 5.0 * (k % 3))};
  });
  Simulation sim(parse_experiment(text, "near.yaml"));
  std::optional<Simulation> restored;
  TermCount built, after_restore;
  for (int step = 0; step < 2000; ++step) {
    sim.step();
    if (restored) restored->step();
    if (step == 1000) restored.emplace(sim.config(), sim.state());
    count_terms(sim, built);
    if (restored) count_terms(*restored, after_restore);
  }
  INFO("candidates " << built.candidates << ", listed " << built.listed << ", touching "
                     << built.touching << ", restored: touching " << after_restore.touching);
  CHECK(sim.neighbors().builds() > 2);
  CHECK(built.touching > 0);
  CHECK(after_restore.touching > 0);
  CHECK(built.missing == 0);
  CHECK(after_restore.missing == 0);
  // The filter drops terms (else this test would not test it).
  CHECK(built.listed < built.candidates);
  // The restored run is the same run: terms that are never listed never touch.
  CHECK(restored->elements().position == sim.elements().position);
}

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
