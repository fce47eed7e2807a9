// The element-element contact pass, written once for any contact model:
//   1. geometry and law of every listed pair, with its history, in one loop (parallel over
//      slots) with one kernel per pair kind: at every rebuild the slots are classified as
//      sphere-sphere (the sphere kernel, contact/geometry/sphere_sphere.h) or other (the
//      general capsule geometry), and each kernel runs over its own contiguous run of
//      slots, the sphere-sphere ones first. A touching slot keeps its force, contact point, normal
//      force and where its closest points sit (at a joint end or not), nothing else -- the geometry
//      itself is not stored (it is 200 bytes a slot, more than all the rest). These results are
//      stored for the touching slots only, in one compact list in ascending slot order,
//      with a 4-byte index per slot (contact/touching_results.h): a third to a half of the
//      listed slots touch, and the results are 60 bytes each;
//   2. which touching pairs are *reported* as contacts (coordination, normals, the contact
//      normal forces of the result file) is decided apart, by the joint rule of
//      contact/joint_neighbors.h, so that a contact at a joint is counted once;
//   3. the joint terms (contact/joint_contacts.h): a partner near a joint of a fiber
//      touches both bonded elements, and the inclusion-exclusion with the joint sphere
//      makes the sum one continuous, conservative contact (no pair is ever dropped);
//   4. every element sums its slots in ascending order (the neighbor list's CSR), then its
//      joint terms (their own CSR).
// Torques are lever x force at the contact point (the models have no contact couples), so
// the gather makes them from the stored point and force, bit for bit what the law gives.
// Every step is a plain loop over flat arrays with a static schedule and no atomics, so the
// result is bit-identical on any number of threads. Pairs are evaluated with body i = the
// element of lower stable id, the frame the history is stored in.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "contact/capsule_shape.h"
#include "contact/contact_geometry.h"
#include "contact/geometry/segment_segment.h"
#include "contact/geometry/sphere_sphere.h"
#include "contact/joint_contacts.h"
#include "contact/joint_neighbors.h"
#include "contact/pair_history.h"
#include "contact/relative_motion.h"
#include "contact/touching_results.h"
#include "core/element_store.h"
#include "core/neighbor_list.h"
#include "core/parallel.h"

namespace fiberdem {

/// What a touching slot carries out of a step (plain data, one per touching slot).
struct PairResult {
  Vec3 force_on_first;  ///< force on pairs()[slot].i, N
  Vec3 point;           ///< contact point, m
  double normal_force;  ///< f_n, N
  std::uint32_t slot;   ///< the slot of the neighbor list
  /// Where the closest axis points sit: clamped_bit(side, end) for side 0 = pairs()[slot].i,
  /// 1 = pairs()[slot].j, end 0 = lower (-1), 1 = upper (+1).
  std::uint8_t clamped;
  std::uint8_t active;  ///< reported contact (not a joint duplicate), 0 or 1
};

class ContactPass {
 public:
  /// Before every neighbor-list build, and before the store is reordered: saves the
  /// history of the touching pairs and joint terms by the stable ids of their elements.
  void save_history(const ElementStore& store, const NeighborList& list);
  /// After every neighbor-list build: carries the saved history to the new slots and lists
  /// the joint terms. Also call it (after save_history) once before the first compute().
  void on_rebuild(const ElementStore& store, const NeighborList& list);

  /// The history after compute(), by the stable ids of the elements (what a checkpoint
  /// keeps): the touching pairs, and the touching joint terms (keys of their own kind).
  std::vector<SavedStates::Record> pair_records(const ElementStore& store,
                                                const NeighborList& list) const {
    return history_.records(list, store);
  }
  std::vector<SavedStates::Record> joint_records(const ElementStore& store) const {
    return joints_.records(store);
  }
  /// Starts again from records of a checkpoint, on the list restored with them: what
  /// save_history() and on_rebuild() give, so compute() goes on as if never left.
  void restore_history(const ElementStore& store, const NeighborList& list,
                       std::vector<SavedStates::Record> pairs,
                       std::vector<SavedStates::Record> joints) {
    history_.load(std::move(pairs));
    joints_.load(std::move(joints));
    on_rebuild(store, list);
  }

  /// Evaluates all contacts and adds their forces and torques to store.force/torque.
  template <class Model>
  void compute(ElementStore& store, const NeighborList& list, const Model& model, double dt);

  /// After compute(): the touching slots with their results, in evaluation order: the
  /// sphere-sphere slots ascending, then the other slots ascending (the force on an element
  /// also has the joint terms, joints()).
  std::span<const PairResult> touching() const { return results_.list(); }
  /// After compute(): whether slot k is a reported contact (touching and not a joint
  /// duplicate).
  bool active(std::size_t k) const {
    const std::uint32_t q = results_.index(k);
    return q != kNoResult && results_[q].active != 0;
  }
  /// The geometry of slot k as compute() saw it (computed again: for measurements, which
  /// ask at sample times; the store must be as compute() left it). Body i is the element
  /// of lower stable id.
  ContactGeometry slot_geometry(const ElementStore& store, const NeighborList& list,
                                std::size_t k) const;
  /// Reported contacts of each element (coordination), after compute().
  const std::vector<std::uint32_t>& contacts_per_element() const { return contacts_per_element_; }
  /// After compute(): the state of every touching slot (history().state of a slot with
  /// touching = 0 is stale and is never read).
  const PairHistory& history() const { return history_; }
  /// The joint terms of this step.
  const JointContacts& joints() const { return joints_; }
  std::size_t active_count() const;

  /// Energy bookkeeping (docs/physics.md, "Energy balance"). With it on, compute() keeps
  /// what every touching slot and joint term took out of the motion in its step (two
  /// doubles a listed slot and term, held only while on).
  void track_energy(bool on);
  /// After compute() with tracking on: the energy the element contacts dissipated in that
  /// step, summed over the touching slots in ascending order, then the joint terms.
  Dissipation dissipated() const;
  /// Elastic energy stored in the element contacts now (the store as compute() left it),
  /// J: every touching slot and the weighted joint terms, their geometry computed again.
  template <class Model>
  double elastic_energy(const ElementStore& store, const NeighborList& list,
                        const Model& model) const;
  /// Slots the per-slot arrays have room for, and touching slots the result list has room
  /// for (capacities, for the memory audit).
  std::size_t slot_capacity() const { return results_.item_capacity(); }
  std::size_t result_capacity() const { return results_.result_capacity(); }
  /// Bytes held by the per-slot and per-element arrays (capacities), not counting the
  /// touching slots' results, the history and the joint terms (result_bytes(),
  /// history().memory_bytes(), joints().memory_bytes()).
  std::size_t memory_bytes() const;
  /// Bytes held by the touching slots' results (the list and the threads' buffers).
  std::size_t result_bytes() const { return results_.result_bytes(); }

 private:
  /// Sorts the slots by pair kind (order_, sphere_slots_), at every rebuild.
  void classify(const ElementStore& store, const NeighborList& list);
  void find_active(const ElementStore& store, const NeighborList& list);
  void gather(ElementStore& store, const NeighborList& list);

  static constexpr std::uint32_t kNoResult = TouchingResults<PairResult>::kNone;

  PairHistory history_;
  JointContacts joints_;
  std::vector<std::uint8_t> swapped_;  ///< 1 when body i of the evaluation is pairs()[k].j
  // The pair kinds, classified at every rebuild: the slots in evaluation order, the
  // sphere-sphere slots first (ascending), then the others (ascending); empty when all
  // slots are of one kind (the order is then the slots' own).
  std::vector<std::uint32_t> order_;
  std::size_t sphere_slots_ = 0;  ///< how many slots are sphere-sphere
  TouchingResults<PairResult> results_;
  std::vector<std::uint32_t> contacts_per_element_;
  bool tracking_ = false;
  std::vector<double> damped_, slipped_;  ///< per slot, valid for the touching ones
};

/// Bit of ContactPass's clamped flags: the closest point on side `side` of a slot
/// (0 = pairs()[k].i, 1 = pairs()[k].j) sits at its lower (end 0) or upper (end 1) end.
constexpr std::uint8_t clamped_bit(int side, int end) {
  return static_cast<std::uint8_t>(1u << (2 * side + end));
}

/// The clamped flags of a geometry evaluated with body i = pairs()[k].j when swapped.
inline std::uint8_t clamped_flags(const ContactGeometry& g, bool swapped) {
  constexpr double kClamped = 1.0 - 1e-9;  // clamped parameters are exactly +-1; allow round-off
  const double first = swapped ? g.t : g.s, second = swapped ? g.s : g.t;
  std::uint8_t f = 0;
  if (first <= -kClamped) f |= clamped_bit(0, 0);
  if (first >= kClamped) f |= clamped_bit(0, 1);
  if (second <= -kClamped) f |= clamped_bit(1, 0);
  if (second >= kClamped) f |= clamped_bit(1, 1);
  return f;
}

template <class Model>
void ContactPass::compute(ElementStore& s, const NeighborList& list, const Model& model,
                          double dt) {
  const auto& pairs = list.pairs();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(pairs.size());
  // The law and the result of a touching slot k (bodies a = i, b = j of the evaluation),
  // shared by the kernels of every pair kind. The history is updated in place: slot k reads
  // and writes only its own state.
  const auto contact = [&](std::size_t k, std::size_t a, std::size_t b, const ContactGeometry& g,
                           std::uint8_t clamped, PairResult& out) FIBERDEM_ALWAYS_INLINE {
    const PairState state = history_.touching[k] ? history_.state[k] : PairState{};
    const RelativeMotion motion = relative_motion(g, s.velocity[a], s.angular_velocity[a],
                                                  s.velocity[b], s.angular_velocity[b]);
    const double mass_eff = s.mass[a] * s.mass[b] / (s.mass[a] + s.mass[b]);
    const auto r = tracking_ ? model.template force<true>(g, motion, state, mass_eff, dt)
                             : model.force(g, motion, state, mass_eff, dt);
    history_.state[k] = r.state;
    history_.touching[k] = 1;
    out.force_on_first = swapped_[k] ? Vec3(-r.force_on_i) : r.force_on_i;
    out.point = g.point;
    out.normal_force = r.normal_force;
    out.slot = static_cast<std::uint32_t>(k);
    out.clamped = clamped;
    out.active = 1;  // find_active() drops the joint duplicates
    if (tracking_) {
      damped_[k] = r.damped;
      slipped_[k] = r.slipped;
    }
  };
  // Sphere-sphere slots: the sphere kernel (sphere_sphere.h; no axis, no chord, the closest
  // points are the centres: never clamped). The arrays its test for apart pairs reads are
  // captured as pointers by value, so that they stay in registers from slot to slot (the
  // byte store of the touching flag may alias anything reached through a reference).
  const ElementPair* const pair = pairs.data();
  const std::uint8_t* const swapped = swapped_.data();
  const Vec3* const position = s.position.data();
  const double* const radius = s.radius.data();
  std::uint8_t* const touching = history_.touching.data();
  const auto sphere_pair = [pair, swapped, position, radius, touching, &contact](
                               std::size_t k, PairResult& out) FIBERDEM_ALWAYS_INLINE {
    const std::size_t a = swapped[k] ? pair[k].j : pair[k].i;
    const std::size_t b = swapped[k] ? pair[k].i : pair[k].j;
    // Exact for spheres up to the rounding of the root, which sphere_sphere decides.
    const double reach = radius[a] + radius[b];
    if ((position[a] - position[b]).squaredNorm() > reach * reach) {
      touching[k] = 0;
      return false;
    }
    ContactGeometry g;
    if (!sphere_sphere(position[a], radius[a], position[b], radius[b], g)) {
      touching[k] = 0;
      return false;
    }
    contact(k, a, b, g, 0, out);
    return true;
  };
  // Every other slot: the general capsule geometry.
  const auto capsule_pair = [&](std::size_t k, PairResult& out) FIBERDEM_ALWAYS_INLINE {
    const std::size_t a = swapped_[k] ? pairs[k].j : pairs[k].i;
    const std::size_t b = swapped_[k] ? pairs[k].i : pairs[k].j;
    // Bounding spheres apart: no contact (cheapest test). Otherwise the closest axis points
    // decide before any more of the geometry is computed (a third to a half of the listed
    // pairs are apart).
    const double reach = s.half_length[a] + s.radius[a] + s.half_length[b] + s.radius[b];
    if ((s.position[a] - s.position[b]).squaredNorm() > reach * reach) {
      history_.touching[k] = 0;
      return false;
    }
    ContactGeometry g;  // here, not above: pairs that are apart skip its initialisation
    if (!touching_geometry(contact_capsule(s, s.axis[a], a), contact_capsule(s, s.axis[b], b), g)) {
      history_.touching[k] = 0;
      return false;
    }
    contact(k, a, b, g, clamped_flags(g, swapped_[k]), out);
    return true;
  };
  results_.evaluate(parallel_worth(n), order_, sphere_slots_, sphere_pair, capsule_pair);
  if (s.fiber_count() != s.size()) find_active(s, list);
  gather(s, list);
  joints_.compute(s, s.axis, model, dt);
}

template <class Model>
double ContactPass::elastic_energy(const ElementStore& s, const NeighborList& list,
                                   const Model& model) const {
  double u = 0.0;
  for (const PairResult& r : results_.list())
    u += model.elastic_energy(slot_geometry(s, list, r.slot), history_.state[r.slot]);
  return u + joints_.elastic_energy(s, s.axis, model);
}

}  // namespace fiberdem
