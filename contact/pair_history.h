// Contact history of element pairs, kept in flat arrays parallel to the neighbor list's
// pair slots (LAMMPS fix neigh/history in spirit): the hot loop reads and writes slot k
// directly, with no lookup. When the list is rebuilt, the states of the touching pairs are
// carried to their new slots by the pair's key (the two stable element ids, lower first),
// so history survives rebuilds and reorderings of the store.
//
// A PairState is stored in the frame of the pair as evaluated, with body i = the element
// of lower id; the contact pass always evaluates pairs in that order.
#pragma once

#include <cstdint>
#include <vector>

#include "contact/pair_state.h"
#include "core/element_store.h"
#include "core/neighbor_list.h"

namespace fiberdem {

struct PairKey {
  std::int64_t low, high;  ///< stable element ids, low < high
  friend bool operator<(const PairKey& a, const PairKey& b) {
    return a.low < b.low || (a.low == b.low && a.high < b.high);
  }
  friend bool operator==(const PairKey& a, const PairKey& b) {
    return a.low == b.low && a.high == b.high;
  }
};

/// States of the touching contacts, saved by key before a rebuild and found again after
/// it (sorted once, binary search per new slot).
class SavedStates {
 public:
  void save(const std::vector<PairKey>& keys, const std::vector<PairState>& state,
            const std::vector<std::uint8_t>& touching);
  /// Sets state to the saved state of key and returns true, or returns false.
  bool find(const PairKey& key, PairState& state) const;
  std::size_t memory_bytes() const;

 private:
  std::vector<std::pair<PairKey, PairState>> saved_;
};

class PairHistory {
 public:
  /// Moves the history onto the slots of a freshly built list. `store` gives the ids of
  /// the new list's elements (its ids are what the keys refer to).
  void remap(const NeighborList& list, const ElementStore& store);

  /// Per slot, the state at the start of this step and whether the pair was in contact.
  std::vector<PairState> state;
  std::vector<std::uint8_t> touching;

  /// Number of pairs in contact.
  std::size_t touching_count() const;
  /// Bytes held (capacities), the remap scratch included.
  std::size_t memory_bytes() const;

 private:
  SavedStates saved_;          // scratch for remap
  std::vector<PairKey> keys_;  // key of each current slot
};

/// Key of the pair (a, b) of store elements.
inline PairKey pair_key(const ElementStore& s, std::size_t a, std::size_t b) {
  const std::int64_t ia = s.id[a], ib = s.id[b];
  return ia < ib ? PairKey{ia, ib} : PairKey{ib, ia};
}

}  // namespace fiberdem
