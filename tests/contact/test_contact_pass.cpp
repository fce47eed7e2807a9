// ContactPass on its own: each touching slot gets exactly the model's force for its
// geometry, in the frame of the lower stable id, and the touching slots come in evaluation
// order (sphere-sphere slots first, each kind ascending); the forces and torques it adds to the
// store balance (Newton's third law, torques about the contact point); the history of a
// slot is the model's state of the step before; the results are bit-identical on any
// thread count; and a partner at a joint is reported once.
#include <catch2/catch.hpp>

#include <omp.h>

#include <random>

#include "contact/contact_model.h"
#include "contact/contact_pass.h"
#include "contact/joint_neighbors.h"
#include "core/neighbor_list.h"
#include "core/parallel.h"
#include "core/reorder.h"
#include "fiber/fiber_builder.h"
#include "tests/contact/reversed_fibers.h"
#include "tests/core/random_packing.h"
#include "tests/same_bits.h"

using namespace fiberdem;
using fiberdem::test::same_bits;

namespace {

constexpr double kDt = 1e-6;  // s

FiberContactModel model() {
  return FiberContactModel(same_material(6.35e6, 0.45, 0.5, 0.8));
}

// A dense random packing with overlaps, random motion, and the store reversed fiber by
// fiber so that the evaluation frame (lower stable id first) differs from the slot's. Every
// single-element fiber is made a sphere of half length exactly 0 (add_straight_fiber leaves
// the packing's spheres a half length of round-off), so that both pair kinds, sphere-sphere
// and capsule, are in the list in numbers.
ElementStore moving_packing() {
  ElementStore s = test::random_packing(500, 11, 0.015);
  for (std::size_t e = 0; e < s.size(); ++e)
    if (!bonded_below(s, e) && !bonded_above(s, e)) s.half_length[e] = 0.0;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t e = 0; e < s.size(); ++e) {
    s.velocity[e] = 0.05 * Vec3(g(rng), g(rng), g(rng));
    s.angular_velocity[e] = 20.0 * Vec3(g(rng), g(rng), g(rng));
  }
  permute_elements(s, test::reversed_fibers(s));
  return s;
}

// One pass as the simulation runs it the first time: save (nothing), build, remap, compute.
struct Pass {
  ElementStore store;
  NeighborList list;
  ContactPass pass;
  explicit Pass(ElementStore s) : store(std::move(s)) {
    pass.save_history(store, list);
    list.build(store, 2e-4);
    pass.on_rebuild(store, list);
  }
  void compute() {
    store.clear_forces();
    pass.compute(store, list, model(), kDt);
  }
};

// The evaluation of slot k done by hand: body a = the element of lower stable id.
struct SlotEvaluation {
  bool touching = false;
  bool swapped = false;
  ContactResult result;
};
SlotEvaluation evaluate_slot(const ElementStore& s, const NeighborList& list, std::size_t k,
                             const PairState& state) {
  SlotEvaluation out;
  const ElementPair p = list.pairs()[k];
  out.swapped = s.id[p.i] > s.id[p.j];
  const std::size_t a = out.swapped ? p.j : p.i, b = out.swapped ? p.i : p.j;
  ContactGeometry g;
  out.touching = touching_geometry(contact_capsule(s, body_axis(s.orientation[a]), a),
                                   contact_capsule(s, body_axis(s.orientation[b]), b), g);
  if (!out.touching) return out;
  const RelativeMotion motion = relative_motion(g, s.velocity[a], s.angular_velocity[a],
                                                s.velocity[b], s.angular_velocity[b]);
  out.result =
      model().force(g, motion, state, s.mass[a] * s.mass[b] / (s.mass[a] + s.mass[b]), kDt);
  return out;
}

}  // namespace

TEST_CASE("contact pass: every touching slot gets the model's force, and its history",
          "[contact][pass]") {
  Pass p(moving_packing());
  REQUIRE(p.list.pairs().size() > 2 * static_cast<std::size_t>(kMinParallelItems));
  p.compute();
  const auto touching = p.pass.touching();
  REQUIRE(touching.size() > 200);

  std::size_t next = 0, wrong = 0, swapped = 0, sphere_pairs = 0;
  std::vector<PairState> first_states(p.list.pairs().size());
  const auto spheres = [&](std::size_t k) {
    return p.store.half_length[p.list.pairs()[k].i] == 0.0 &&
           p.store.half_length[p.list.pairs()[k].j] == 0.0;
  };
  // The slots in evaluation order: the sphere-sphere ones ascending, then the others.
  std::vector<std::size_t> order;
  for (const bool kind : {true, false})
    for (std::size_t k = 0; k < p.list.pairs().size(); ++k)
      if (spheres(k) == kind) order.push_back(k);
  for (const std::size_t k : order) {
    const SlotEvaluation e = evaluate_slot(p.store, p.list, k, PairState{});
    wrong += e.touching != (p.pass.history().touching[k] == 1);
    if (!e.touching) continue;
    sphere_pairs += spheres(k) ? 1 : 0;
    // The touching list holds the touching slots in evaluation order.
    if (next >= touching.size() || touching[next].slot != k) {
      ++wrong;
      continue;
    }
    const PairResult& r = touching[next++];
    swapped += e.swapped;
    const Vec3 on_first = e.swapped ? Vec3(-e.result.force_on_i) : e.result.force_on_i;
    wrong += !same_bits(r.force_on_first, on_first);
    wrong += !same_bits(r.normal_force, e.result.normal_force);
    wrong += !same_bits(p.pass.history().state[k], e.result.state);
    first_states[k] = e.result.state;
  }
  CHECK(next == touching.size());
  CHECK(swapped > 50);  // both frames are exercised
  // Both kinds are exercised (the sphere kernel and the general one).
  CHECK(sphere_pairs > 10);
  CHECK(touching.size() - sphere_pairs > 200);
  CHECK(wrong == 0);

  // The second step at the same positions starts from the first step's states.
  p.compute();
  std::size_t carried = 0;
  wrong = 0;
  for (const PairResult& r : p.pass.touching()) {
    const SlotEvaluation e = evaluate_slot(p.store, p.list, r.slot, first_states[r.slot]);
    wrong += !same_bits(p.pass.history().state[r.slot], e.result.state);
    carried += first_states[r.slot].spring != PairState{}.spring;
  }
  CHECK(carried > 200);  // the springs really grew in the first step
  CHECK(wrong == 0);
}

TEST_CASE("contact pass: forces and torques balance", "[contact][pass]") {
  Pass p(moving_packing());
  p.compute();
  // Internal forces: the total force and the total torque about the origin (x x F + tau)
  // vanish up to the round-off of summing them, bounded relative to the sum of magnitudes.
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  double force_scale = 0.0, torque_scale = 0.0;
  for (std::size_t e = 0; e < p.store.size(); ++e) {
    const Vec3& f = p.store.force[e];
    force += f;
    torque += p.store.position[e].cross(f) + p.store.torque[e];
    force_scale += f.norm();
    torque_scale += p.store.position[e].norm() * f.norm() + p.store.torque[e].norm();
  }
  REQUIRE(force_scale > 0.0);
  CHECK(force.norm() <= 1e-12 * force_scale);
  CHECK(torque.norm() <= 1e-12 * torque_scale);
}

TEST_CASE("contact pass: bit-identical on 1, 2, 3 and 4 threads", "[contact][pass][determinism]") {
  const ElementStore start = moving_packing();
  const int threads_before = omp_get_max_threads();
  std::vector<Pass> runs;
  for (int threads : {1, 2, 3, 4}) {
    omp_set_num_threads(threads);
    runs.emplace_back(start);
    runs.back().compute();
    runs.back().compute();  // a second step, from the carried history
  }
  omp_set_num_threads(threads_before);
  for (std::size_t t = 1; t < runs.size(); ++t) {
    INFO(t + 1 << " threads against 1");
    CHECK(same_bits(runs[t].store.force, runs[0].store.force));
    CHECK(same_bits(runs[t].store.torque, runs[0].store.torque));
    CHECK(runs[t].pass.contacts_per_element() == runs[0].pass.contacts_per_element());
    CHECK(runs[t].pass.touching().size() == runs[0].pass.touching().size());
  }
}

TEST_CASE("contact pass: a sphere on a joint is one reported contact", "[contact][pass]") {
  // A fiber of two elements along x with its joint at x = 0 and a sphere pressed onto the
  // joint from above: it touches both elements (two touching slots), but is reported once.
  ElementStore s;
  const double d = 1e-3;
  add_straight_fiber(s, Vec3(-1.5e-3, 0, 0), Vec3(1.5e-3, 0, 0), d, 2, 1000.0);
  const Vec3 c(0, 0, 0.98e-3);
  const std::size_t sphere = s.first[add_straight_fiber(s, c - Vec3(0, 0, 0.5 * d),
                                                        c + Vec3(0, 0, 0.5 * d), d, 1, 1000.0)];
  Pass p(s);
  p.compute();
  CHECK(p.pass.touching().size() == 2);
  CHECK(p.pass.active_count() == 1);
  CHECK(p.pass.contacts_per_element()[sphere] == 1);
  CHECK(p.pass.contacts_per_element()[0] + p.pass.contacts_per_element()[1] == 1);
  // The net force on the sphere pushes it straight up: the scene is mirror-symmetric about
  // the joint plane x = 0, so F_x is round-off of the two mirrored terms.
  const Vec3 f = p.store.force[sphere];
  CHECK(f.z() > 0.0);
  CHECK(std::abs(f.x()) <= 1e-9 * f.z());
  CHECK(std::abs(f.y()) <= 1e-9 * f.z());
}
