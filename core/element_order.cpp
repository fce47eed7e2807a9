#include "core/element_order.h"

#include <algorithm>

namespace fiberdem {

std::vector<std::uint32_t> id_order(const ElementStore& s) {
  const std::size_t n = s.size();
  std::vector<std::uint32_t> order(n, 0);
  // Ids are normally a permutation of 0..n-1 (add_element numbers them): invert it.
  std::vector<std::uint8_t> seen(n, 0);
  bool permutation = true;
  for (std::size_t i = 0; i < n && permutation; ++i) {
    const std::int64_t id = s.id[i];
    permutation = id >= 0 && static_cast<std::size_t>(id) < n && !seen[id];
    if (permutation) {
      seen[id] = 1;
      order[id] = static_cast<std::uint32_t>(i);
    }
  }
  if (!permutation) {
    for (std::size_t i = 0; i < n; ++i)
      order[i] = static_cast<std::uint32_t>(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return s.id[a] < s.id[b]; });
  }
  return order;
}

}  // namespace fiberdem
