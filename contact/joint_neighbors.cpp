#include "contact/joint_neighbors.h"
#include "core/parallel.h"

namespace fiberdem {

std::uint32_t pair_slot(const NeighborList& list, std::size_t a, std::size_t b) {
  for (std::size_t k = list.slot_begin(a); k < list.slot_begin(a + 1); ++k) {
    const std::uint32_t slot = list.slots()[k];
    const ElementPair& p = list.pairs()[slot];
    if ((p.i == a && p.j == b) || (p.i == b && p.j == a)) return slot;
  }
  return kNoSlot;
}

std::vector<std::array<std::uint32_t, 4>> joint_neighbor_slots(const ElementStore& s,
                                                               const NeighborList& list) {
  const auto& pairs = list.pairs();
  std::vector<std::array<std::uint32_t, 4>> table(pairs.size());
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(pairs.size());
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const std::size_t i = pairs[k].i, j = pairs[k].j;
    auto shifted = [&](std::size_t e, int dir, std::size_t partner) {
      const std::size_t f = dir > 0 ? e + 1 : e - 1;
      if ((dir < 0 && e == 0) || f >= s.size() || s.fiber[f] != s.fiber[e] || f == partner)
        return kNoSlot;
      return pair_slot(list, f, partner);
    };
    table[k] = {shifted(i, -1, j), shifted(i, +1, j), shifted(j, -1, i), shifted(j, +1, i)};
  }
  return table;
}

}  // namespace fiberdem
