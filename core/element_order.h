// The stable order of the elements: by id, which the store gives in set-up order and
// which travels with each element through reorderings (core/reorder.h). Output written in
// this order does not depend on how the store happens to be arranged.
#pragma once

#include <cstdint>
#include <vector>

#include "core/element_store.h"

namespace fiberdem {

/// Store indices sorted by stable id: order[k] is the index of the element with the k-th
/// smallest id: the set-up order (fibers in set-up order, each from its first element)
/// whatever reorderings happened since. Bonds, indexed by their lower element, follow it.
std::vector<std::uint32_t> id_order(const ElementStore& store);

}  // namespace fiberdem
