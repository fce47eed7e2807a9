#include "contact/pair_history.h"

#include <algorithm>
#include <numeric>

namespace fiberdem {

void PairHistory::remap(const NeighborList& list, const ElementStore& s) {
  // Save the touching pairs of the old slots, sorted by key.
  saved_.clear();
  for (std::size_t k = 0; k < keys_.size(); ++k)
    if (touching[k]) saved_.emplace_back(keys_[k], state[k]);
  std::sort(saved_.begin(), saved_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });

  const auto& pairs = list.pairs();
  keys_.resize(pairs.size());
  state.assign(pairs.size(), PairState{});
  touching.assign(pairs.size(), 0);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    keys_[k] = pair_key(s, pairs[k].i, pairs[k].j);
    const auto it =
        std::lower_bound(saved_.begin(), saved_.end(), keys_[k],
                         [](const auto& e, const PairKey& key) { return e.first < key; });
    if (it != saved_.end() && it->first == keys_[k]) {
      state[k] = it->second;
      touching[k] = 1;
    }
  }
}

std::size_t PairHistory::touching_count() const {
  return static_cast<std::size_t>(
      std::accumulate(touching.begin(), touching.end(), std::size_t{0}));
}

}  // namespace fiberdem
