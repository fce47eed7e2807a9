#include "contact/pair_history.h"

#include <algorithm>
#include <numeric>

#include "core/memory_bytes.h"

namespace fiberdem {

void SavedStates::save(const std::vector<PairKey>& keys, const std::vector<PairState>& state,
                       const std::vector<std::uint8_t>& touching) {
  saved_.clear();
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (touching[k]) saved_.emplace_back(keys[k], state[k]);
  std::sort(saved_.begin(), saved_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
}

bool SavedStates::find(const PairKey& key, PairState& state) const {
  const auto it = std::lower_bound(saved_.begin(), saved_.end(), key,
                                   [](const auto& e, const PairKey& k) { return e.first < k; });
  if (it == saved_.end() || !(it->first == key)) return false;
  state = it->second;
  return true;
}

std::size_t SavedStates::memory_bytes() const {
  return capacity_bytes(saved_);
}

std::size_t PairHistory::memory_bytes() const {
  return capacity_bytes(state) + capacity_bytes(touching) + capacity_bytes(keys_) +
         saved_.memory_bytes();
}

void PairHistory::remap(const NeighborList& list, const ElementStore& s) {
  saved_.save(keys_, state, touching);
  const auto& pairs = list.pairs();
  keys_.resize(pairs.size());
  state.assign(pairs.size(), PairState{});
  touching.assign(pairs.size(), 0);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    keys_[k] = pair_key(s, pairs[k].i, pairs[k].j);
    touching[k] = saved_.find(keys_[k], state[k]) ? 1 : 0;
  }
}

std::size_t PairHistory::touching_count() const {
  return static_cast<std::size_t>(
      std::accumulate(touching.begin(), touching.end(), std::size_t{0}));
}

}  // namespace fiberdem
