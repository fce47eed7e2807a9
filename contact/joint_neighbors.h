// The pair slots around a joint, and which contact of a partner at a joint is *reported*.
//
// Two consecutive elements k, k+1 of a fiber share the joint sphere, so a partner near a
// joint touches both capsules. The forces are the inclusion-exclusion of
// contact/joint_contacts.h (nothing is dropped or switched). What a user counts as one
// contact -- coordination, contact normals, the contact normal forces written to the
// result file -- is one of the two: a contact whose closest point on element k is clamped
// at a joint end is a *duplicate* (not reported) when the element across that joint touches
// the same partner too, and either that element's closest point is inside it, or both are
// clamped at the joint and k is the upper of the two (the lower one is reported).
//
// The slot table is built once per neighbor-list rebuild; per step the rule reads only
// flat arrays, in a fixed order.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "contact/capsule_shape.h"
#include "core/element_store.h"
#include "core/neighbor_list.h"

namespace fiberdem {

inline constexpr std::uint32_t kNoSlot = 0xffffffffu;

/// Slot of the pair {a, b} in the list, or kNoSlot.
std::uint32_t pair_slot(const NeighborList& list, std::size_t a, std::size_t b);

/// For each pair slot (i, j): the slots of (i-1, j), (i+1, j), (i, j-1), (i, j+1) when the
/// shifted element is bonded to the original one (same fiber, consecutive) and the pair is
/// in the list; kNoSlot otherwise. Order: {i lower, i upper, j lower, j upper}.
std::vector<std::array<std::uint32_t, 4>> joint_neighbor_slots(const ElementStore& store,
                                                               const NeighborList& list);

/// Whether element e is bonded to its lower (e-1) or upper (e+1) neighbour.
inline bool bonded_below(const ElementStore& s, std::size_t e) {
  return e > 0 && s.fiber[e - 1] == s.fiber[e];
}
inline bool bonded_above(const ElementStore& s, std::size_t e) {
  return e + 1 < s.size() && s.fiber[e + 1] == s.fiber[e];
}

/// The capsule the contact geometry sees for element e (axis = its body axis).
inline Capsule contact_capsule(const ElementStore& s, const Vec3& axis, std::size_t e) {
  return Capsule{s.position[e], axis, s.half_length[e], s.radius[e]};
}

}  // namespace fiberdem
