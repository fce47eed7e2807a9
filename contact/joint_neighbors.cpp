#include "contact/joint_neighbors.h"

namespace fiberdem {

std::uint32_t pair_slot(const NeighborList& list, std::size_t a, std::size_t b) {
  for (std::size_t k = list.slot_begin(a); k < list.slot_begin(a + 1); ++k) {
    const std::uint32_t slot = list.slots()[k];
    const ElementPair& p = list.pairs()[slot];
    if ((p.i == a && p.j == b) || (p.i == b && p.j == a)) return slot;
  }
  return kNoSlot;
}

std::uint32_t joint_neighbor_slot(const ElementStore& s, const NeighborList& list, std::size_t e,
                                  int dir, std::size_t partner) {
  if (dir < 0 ? !bonded_below(s, e) : !bonded_above(s, e)) return kNoSlot;
  const std::size_t f = dir > 0 ? e + 1 : e - 1;
  return f == partner ? kNoSlot : pair_slot(list, f, partner);
}

}  // namespace fiberdem
