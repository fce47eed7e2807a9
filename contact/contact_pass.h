// The element-element contact pass, written once for any contact model:
//   1. geometry of every listed pair (parallel over slots, each writes its own slot);
//   2. which touching pairs count (joint duplicates dropped, contact/joint_handoff.h);
//   3. the law on every counted pair, with its history (or the spring handed on from the
//      neighbouring element's contact), writing force, torques and the new state to its slot;
//   4. every element sums its slots in ascending order (the neighbor list's CSR).
// Every step is a plain loop over flat arrays with a static schedule and no atomics, so the
// result is bit-identical on any number of threads. Pairs are evaluated with body i = the
// element of lower stable id, the frame the history is stored in.
#pragma once

#include <array>
#include <vector>

#include "contact/capsule_shape.h"
#include "contact/contact_geometry.h"
#include "contact/geometry/segment_segment.h"
#include "contact/joint_handoff.h"
#include "contact/pair_history.h"
#include "contact/relative_motion.h"
#include "core/element_store.h"
#include "core/neighbor_list.h"
#include "core/parallel.h"

namespace fiberdem {

class ContactPass {
 public:
  /// After every neighbor-list build: carries the history to the new slots and rebuilds
  /// the joint table. Also call it once before the first compute().
  void on_rebuild(const ElementStore& store, const NeighborList& list);

  /// Evaluates all contacts and adds their forces and torques to store.force/torque.
  template <class Model>
  void compute(ElementStore& store, const NeighborList& list, const Model& model, double dt);

  /// Per slot, after compute(): counted contact, normal force (N), force on pairs()[k].i,
  /// geometry. Only slots with active()[k] hold this step's values (the others are left
  /// as they were: writing them would cost as much as a contact's law).
  const std::vector<std::uint8_t>& active() const { return active_; }
  const std::vector<double>& normal_force() const { return normal_force_; }
  const std::vector<Vec3>& force_on_first() const { return force_first_; }
  const std::vector<ContactGeometry>& geometry() const { return geometry_; }
  /// Counted contacts of each element (coordination), after compute().
  const std::vector<std::uint32_t>& contacts_per_element() const { return contacts_per_element_; }
  /// After compute(): the state of every active slot (history().state of a slot with
  /// touching = 0 is stale and is never read).
  const PairHistory& history() const { return history_; }
  std::size_t active_count() const;

 private:
  void find_active(const ElementStore& store, const NeighborList& list);
  void gather(ElementStore& store, const NeighborList& list);

  PairHistory history_;
  std::vector<std::array<std::uint32_t, 4>> joint_slots_;
  std::vector<ContactGeometry> geometry_;
  std::vector<std::uint8_t> swapped_;  ///< 1 when body i of the evaluation is pairs()[k].j
  std::vector<std::uint8_t> active_;
  std::vector<double> normal_force_;
  std::vector<Vec3> force_first_, torque_first_, torque_second_;
  std::vector<Vec3> axis_;  ///< body_axis of every element, once per step
  std::vector<std::uint32_t> contacts_per_element_;
};

inline Capsule element_capsule(const ElementStore& s, std::size_t e) {
  return make_capsule(s.position[e], s.orientation[e], s.half_length[e], s.radius[e]);
}

template <class Model>
void ContactPass::compute(ElementStore& s, const NeighborList& list, const Model& model,
                          double dt) {
  const auto& pairs = list.pairs();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(pairs.size());
  const std::ptrdiff_t elements = static_cast<std::ptrdiff_t>(s.size());
  // Each element's axis once (each element is in ~10 listed pairs).
#pragma omp parallel for schedule(static) if (parallel_worth(elements))
  for (std::ptrdiff_t e = 0; e < elements; ++e)
    axis_[e] = body_axis(s.orientation[e]);
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const std::size_t a = swapped_[k] ? pairs[k].j : pairs[k].i;
    const std::size_t b = swapped_[k] ? pairs[k].i : pairs[k].j;
    // Bounding spheres apart: no contact (cheapest test; exact for spheres).
    const double reach = s.half_length[a] + s.radius[a] + s.half_length[b] + s.radius[b];
    if ((s.position[a] - s.position[b]).squaredNorm() > reach * reach) {
      geometry_[k].touching = false;
      continue;
    }
    // Otherwise the closest axis points decide before any more of the geometry is computed
    // or written (a third to a half of the listed pairs are apart).
    const Capsule ca{s.position[a], axis_[a], s.half_length[a], s.radius[a]};
    const Capsule cb{s.position[b], axis_[b], s.half_length[b], s.radius[b]};
    if (!touching_geometry(ca, cb, geometry_[k])) geometry_[k].touching = false;
  }
  find_active(s, list);
  // The law on the counted pairs. The history is updated in place: slot k reads and writes
  // only its own state, and the joint hand-off reads the state of slots that are not
  // counted this step (so not written), which keeps the loop free of races.
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    if (!active_[k]) continue;
    const std::size_t a = swapped_[k] ? pairs[k].j : pairs[k].i;
    const std::size_t b = swapped_[k] ? pairs[k].i : pairs[k].j;
    PairState state = history_.touching[k] ? history_.state[k] : PairState{};
    if (!history_.touching[k]) {
      // A new contact: inherit the spring of the same partner's contact on the element
      // across a joint, if that one was active last step and has just ended.
      // Candidates in the evaluation frame's order, body a's (the lower id) joints first:
      // joint_slots_ lists pairs()[k].i's first, a store index, and a reordering can swap
      // which of the two that is, which would change the spring picked when both qualify.
      static constexpr int kCandidates[2][4] = {{0, 1, 2, 3}, {2, 3, 0, 1}};
      for (int c : kCandidates[swapped_[k]]) {
        const std::uint32_t m = joint_slots_[k][c];
        if (m == kNoSlot || !history_.touching[m] || active_[m]) continue;
        state = history_.state[m];
        break;
      }
    }
    const ContactGeometry& g = geometry_[k];
    const RelativeMotion motion = relative_motion(g, s.velocity[a], s.angular_velocity[a],
                                                  s.velocity[b], s.angular_velocity[b]);
    const double mass_eff = s.mass[a] * s.mass[b] / (s.mass[a] + s.mass[b]);
    const auto r = model.force(g, motion, state, mass_eff, dt);
    history_.state[k] = r.state;
    normal_force_[k] = r.normal_force;
    if (swapped_[k]) {
      force_first_[k] = -r.force_on_i;
      torque_first_[k] = r.torque_on_j;
      torque_second_[k] = r.torque_on_i;
    } else {
      force_first_[k] = r.force_on_i;
      torque_first_[k] = r.torque_on_i;
      torque_second_[k] = r.torque_on_j;
    }
  }
  history_.touching = active_;
  gather(s, list);
}

}  // namespace fiberdem
