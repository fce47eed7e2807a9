// Broad phase: a cell list feeding a Verlet (neighbor) list of candidate element pairs.
//
// Each element is bounded by the sphere of radius b = Lc/2 + r about its centre. A pair is
// a candidate when the axis segments are closer than r_i + r_j + skin; bounding spheres
// within b_i + b_j + skin are tested first (cheap) and fix the cell size. For elongated
// elements the segment test lists several times fewer pairs than the bounding spheres
// (docs/benchmarks.md). The list stays valid until some element has moved one of its
// axis ends by more than skin/2 since the build (the distance between two segments
// changes by at most the largest end displacement, so no pair can come into contact
// unseen before that; the ends are kept in float, and the limit less their rounding bound). Cells
// have edge >= 2 max(b) + skin, so candidates are in the 27 surrounding cells.
//
// The list is a half list (i < j), sorted by i then j, built in a deterministic order on
// any number of threads. Pairs of one fiber that physics excludes are never listed:
// consecutive elements (they share a joint) and every pair whose axes are closer than
// r_i + r_j in the straight rest state (the elements between them are shorter in total).
// For each element the list also keeps the pair slots it belongs to (CSR, ascending), so
// per-pair results can be summed per element in a fixed order.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/element_store.h"

namespace fiberdem {

struct ElementPair {
  std::uint32_t i, j;  ///< element indices, i < j
};

/// What a list needs to carry on exactly as it was after its last build (a checkpoint):
/// the pairs and the axis ends the rebuild test measures against. The per-element slot
/// lists follow from the pairs.
struct NeighborListState {
  double skin = 0.0;
  double end_error = 0.0;
  std::uint64_t builds = 0;
  std::vector<ElementPair> pairs;
  std::vector<Eigen::Vector3f> end_a, end_b;
};

class NeighborList {
 public:
  /// Rebuilds the list from the current positions.
  void build(const ElementStore& store, double skin);
  /// True when some element moved an axis end more than skin/2 since the last build,
  /// or the store changed size: rebuild_required() or end_moved() of some element.
  bool needs_rebuild(const ElementStore& store) const;
  /// True when the list must be rebuilt whatever the motion: never built, invalidated, or
  /// built for a store of another size.
  bool rebuild_required(const ElementStore& store) const {
    return builds_ == 0 || stale_ || store.size() != end_a_.size();
  }
  /// Whether element i has moved an axis end more than skin/2 since the last build (for a
  /// list without rebuild_required(); element by element, so that a loop over the elements
  /// doing other work can ask it too).
  bool end_moved(const ElementStore& store, std::size_t i) const {
    // A true displacement above skin/2 shows as more than skin/2 - end_error_ against the
    // float ends: the test errs only towards rebuilding early (by ~1e-4 of the skin).
    const double limit = std::max(0.0, 0.5 * skin_ - end_error_), limit2 = limit * limit;
    const Vec3 offset = store.half_length[i] * store.axis[i];
    return (store.position[i] - offset - end_a_[i].cast<double>()).squaredNorm() > limit2 ||
           (store.position[i] + offset - end_b_[i].cast<double>()).squaredNorm() > limit2;
  }
  /// Makes the next update() rebuild (after the store was reordered: the saved axis ends
  /// belong to the old indices).
  void invalidate() { stale_ = true; }
  /// Rebuilds when needed; returns true if it rebuilt.
  bool update(const ElementStore& store, double skin);

  /// The state after the last build (the list must not be stale).
  NeighborListState saved_state() const;
  /// Makes the list what saved_state() returned, for a store of the same elements in the
  /// same order: the same pairs and the same rebuild test, so the run goes on as if the
  /// list had never been left.
  void restore(const ElementStore& store, const NeighborListState& state);

  const std::vector<ElementPair>& pairs() const { return pairs_; }
  /// Pair slots of element e: slots()[slot_begin(e) .. slot_begin(e+1)), ascending.
  std::size_t slot_begin(std::size_t e) const { return element_slot_offsets_[e]; }
  const std::vector<std::uint32_t>& slots() const { return element_slots_; }
  std::uint64_t builds() const { return builds_; }
  double skin() const { return skin_; }
  /// Bytes held by the list and its build scratch (vector capacities), for the memory audit.
  std::size_t memory_bytes() const {
    std::size_t bytes = pairs_.capacity() * sizeof(ElementPair) +
                        element_slot_offsets_.capacity() * sizeof(std::uint32_t) +
                        element_slots_.capacity() * sizeof(std::uint32_t) +
                        (end_a_.capacity() + end_b_.capacity()) * sizeof(Eigen::Vector3f) +
                        (cell_of_.capacity() + cell_start_.capacity() + cell_elements_.capacity() +
                         fill_.capacity() + excl_.capacity()) *
                            sizeof(std::uint32_t) +
                        slot_fill_.capacity() * sizeof(std::uint32_t) +
                        thread_counts_.capacity() * sizeof(std::size_t);
    for (const auto& v : thread_pairs_)
      bytes += v.capacity() * sizeof(ElementPair);
    for (const auto& v : thread_found_)
      bytes += v.capacity() * sizeof(std::uint32_t);
    return bytes;
  }

 private:
  /// The per-element slot lists (CSR) of pairs_ for a store of n elements.
  void index_slots(std::size_t n);

  std::vector<ElementPair> pairs_;
  std::vector<std::uint32_t> element_slot_offsets_;  // 32 bits: slots are 32-bit too
  std::vector<std::uint32_t> element_slots_;
  /// Axis ends at the last build, rounded to float (12 bytes an end, not 24): they only
  /// decide when to rebuild, with the rounding bound end_error_ taken off the limit.
  std::vector<Eigen::Vector3f> end_a_, end_b_;
  double end_error_ = 0.0;  ///< bound on |stored end - true end|, m
  double skin_ = 0.0;
  std::uint64_t builds_ = 0;
  bool stale_ = false;
  // Scratch reused across builds (no allocation once sizes settle).
  std::vector<std::uint32_t> cell_of_, cell_start_, cell_elements_;
  std::vector<std::uint32_t> fill_, excl_;
  std::vector<std::uint32_t> slot_fill_;
  std::vector<std::vector<ElementPair>> thread_pairs_;  // threads >= 1; thread 0 fills pairs_
  std::vector<std::vector<std::uint32_t>> thread_found_;
  std::vector<std::size_t> thread_counts_;
};

/// For element i, the first element index after i (in its fiber) that it may contact;
/// pairs (i, j) of one fiber with j below it are excluded. Size = store.size().
std::vector<std::uint32_t> contact_exclusion_end(const ElementStore& store);
/// The same, written into `end` (resized; its capacity is reused).
void contact_exclusion_end(const ElementStore& store, std::vector<std::uint32_t>& end);

/// Reference broad phase: every non-excluded pair whose axis segments are within
/// r_i + r_j + skin, by brute force over all pairs.
std::vector<ElementPair> all_pairs_within(const ElementStore& store, double skin);

}  // namespace fiberdem
