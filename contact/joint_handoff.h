// Contacts at the joints of a fiber: duplicates and the hand-off of the tangential spring.
//
// Two consecutive elements k, k+1 of a fiber share the joint sphere. A body touching a
// fiber near a joint therefore overlaps both capsules, with the same geometry when both
// closest axis points sit at the joint. Counting both would double the force; counting
// neither would drop it. The rule (applied per side of each pair):
//   - a contact whose closest point on element k is clamped at a joint end is a
//     *duplicate* when the element across that joint touches the same partner too, and
//     either that element's closest point is inside it, or both are clamped at the joint
//     and k is the upper of the two (the lower one is kept).
// At the switch from k to k+1 the two contacts have identical geometry, so the force is
// continuous as a contact slides along a straight fiber. (On the concave side of a bent
// joint both capsules are touched away from the joint and both contacts count; the
// second one starts at the joint-sphere overlap, a small jump documented in
// docs/physics.md.)
//   - a contact that starts this step (no history) on element k±1 while the contact of the
//     same partner on k was active last step and is not now *inherits* k's spring, so
//     friction does not reset at every joint.
//
// The slot table is built once per neighbor-list rebuild; per step the rules read only
// flat arrays, in a fixed order.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/element_store.h"
#include "core/neighbor_list.h"

namespace fiberdem {

inline constexpr std::uint32_t kNoSlot = 0xffffffffu;

/// For each pair slot (i, j): the slots of (i-1, j), (i+1, j), (i, j-1), (i, j+1) when the
/// shifted element is bonded to the original one (same fiber, consecutive) and the pair is
/// in the list; kNoSlot otherwise. Order: {i lower, i upper, j lower, j upper}.
std::vector<std::array<std::uint32_t, 4>> joint_neighbor_slots(const ElementStore& store,
                                                               const NeighborList& list);

/// Whether parameter s in [-1, 1] of element e sits at the joint with its lower (dir = -1)
/// or upper (dir = +1) bonded neighbour.
inline bool at_joint(const ElementStore& s, std::size_t e, double param, int dir) {
  constexpr double kClamped = 1.0 - 1e-9;  // clamped parameters are exactly +-1; allow round-off
  if (dir > 0) return param >= kClamped && e + 1 < s.size() && s.fiber[e + 1] == s.fiber[e];
  return param <= -kClamped && e > 0 && s.fiber[e - 1] == s.fiber[e];
}

}  // namespace fiberdem
