// Per-step results of the items of a contact loop (pair slots, joint terms) stored for the
// items that touch only. About a third to a half of the listed items touch in a dense
// packing; storing a force, a point and flags for every item cost ~60 bytes per item, most
// of it never written. Here each item keeps a 4-byte index into one compact list of the
// touching items' results (kNone when it is apart), and the list holds the results in
// ascending item order.
// Items of two kinds (sphere and capsule pairs) may be taken in a fixed order of positions
// that puts each kind in one contiguous run, evaluated by its own kernel; the list is then
// in position order. Below, "item order" means position order.
//
// The loop is parallel over contiguous chunks of positions, one per thread, ascending with
// the thread number (the chunks of schedule(static)). Thread 0 appends the results of its
// touching items to the list itself; every other thread appends to its own buffer. The
// buffers are then laid end to end behind thread 0's part in thread order (ordered_append,
// core/parallel.h), which is ascending item order on any thread count, and each thread adds
// its offset to the indices of its chunk. On one thread nothing is copied.
// The chunks are balanced by cost, not by count, so that the threads, which meet at the
// barrier, finish together: a touching item counts as kTouchingCost items that are apart
// (a touching contact runs the geometry and the law, ~3 000 instructions; an apart one
// stops at a bounding-sphere or axis test, ~100). After each evaluate() the chunk ends
// move to where the last step's cost, taken as even inside each chunk, is split evenly;
// at a rebuild they scale with the number of items. Where the chunks end never changes a
// result: each item's result is its own and the list is in item order whatever the chunks.
// The list and the buffers keep their capacity from step to step and grow (at least
// twofold, see Buffer::grow) only when a step has more touching items than any step before: no
// allocation in the steady state. Their storage is default-initialised, so the spare capacity is
// not resident until it is used.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "core/headroom.h"
#include "core/memory_bytes.h"
#include "core/parallel.h"

// For the caller's lambda, the body of evaluate()'s loop: GCC does not inline a body as
// large as a contact's geometry and law into the loop by itself and calls it once per item
// (a call per item costs more than the same body written in the loop).
#define FIBERDEM_ALWAYS_INLINE __attribute__((always_inline))

namespace fiberdem {

template <class Result>
class TouchingResults {
 public:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  /// After every neighbor-list rebuild: `items` items, none with a result.
  void reset(std::size_t items) {
    // Keep the balance: the items of a new list are in the same order (by element).
    const std::ptrdiff_t old_items = static_cast<std::ptrdiff_t>(index_.size());
    if (old_items > 0)
      for (std::ptrdiff_t& end : ends_)
        end = end * static_cast<std::ptrdiff_t>(items) / old_items;
    if (!ends_.empty()) ends_.back() = static_cast<std::ptrdiff_t>(items);
    reserve_with_headroom(index_, items);
    index_.assign(items, kNone);
    list_.used = 0;
  }

  /// Runs touches(k, result) for every item k: it returns whether item k touches this step
  /// and, when it does, has filled `result` (otherwise `result` is discarded). Parallel
  /// over contiguous chunks when `parallel`.
  template <class Touches>
  void evaluate(bool parallel, Touches&& touches) {
    evaluate(parallel, {}, index_.size(), touches, touches);
  }
  /// The same over items taken in the order `order` (item order[p] at position p; empty:
  /// the identity) by two kernels: first(k, result) for the positions below `split`,
  /// second(k, result) for the others, each a plain loop over its own contiguous run. The
  /// list is then in position order (first's items, then second's).
  template <class First, class Second>
  void evaluate(bool parallel, std::span<const std::uint32_t> order, std::size_t split,
                First&& first, Second&& second);

  std::size_t items() const { return index_.size(); }
  /// Position of item k's result in the list, or kNone when k is apart.
  std::uint32_t index(std::size_t k) const { return index_[k]; }
  /// The touching items' results, in the order of evaluate()'s positions (ascending item
  /// order for the one-kernel evaluate()).
  std::span<const Result> list() const { return {list_.data(), list_.size()}; }
  std::span<Result> list() { return {list_.data(), list_.size()}; }
  const Result& operator[](std::uint32_t position) const { return list_.data()[position]; }
  /// Item capacity of the index and result capacity of the list (for the memory audit).
  std::size_t item_capacity() const { return index_.capacity(); }
  std::size_t result_capacity() const { return list_.capacity; }
  /// Bytes of the per-item index (capacity).
  std::size_t index_bytes() const { return capacity_bytes(index_); }
  /// Bytes of the list and the threads' buffers (capacities).
  std::size_t result_bytes() const {
    std::size_t bytes = list_.capacity * sizeof(Result);
    for (const Buffer& b : spill_)
      bytes += b.capacity * sizeof(Result);
    return bytes + capacity_bytes(spill_) + capacity_bytes(counts_);
  }

 private:
  // One cache line per header: each thread appends to its own.
  struct alignas(64) Buffer {
    std::unique_ptr<Result[]> storage;
    std::size_t used = 0, capacity = 0;
    Result* data() { return storage.get(); }
    const Result* data() const { return storage.get(); }
    std::size_t size() const { return used; }
    /// n results, keeping the first ones (the new ones are not initialised).
    void resize(std::size_t n) {
      grow(n);
      used = n;
    }
    // Room for at least `needed` results, keeping the first `used`: a quarter to spare and
    // at least twice the old capacity. The first steps grow a list from nothing, and
    // growing by a quarter at a time would leave several times its size of freed blocks
    // resident.
    void grow(std::size_t needed) {
      if (needed <= capacity) return;
      const std::size_t cap = std::max(needed + needed / 4 + 256, 2 * capacity);
      std::unique_ptr<Result[]> bigger(new Result[cap]);  // default-initialised: not touched
      std::copy(storage.get(), storage.get() + used, bigger.get());
      storage = std::move(bigger);
      capacity = cap;
    }
  };

  std::vector<std::uint32_t> index_;  // per item: position in list_, or kNone
  Buffer list_;                       // thread 0's results, then all of them laid end to end
  std::vector<Buffer> spill_;         // thread t > 0 appends to spill_[t - 1]
  std::vector<std::size_t> counts_;   // results per thread of the last evaluate()
  // Chunk ends of the next evaluate(): thread t takes [ends_[t-1], ends_[t]).
  std::vector<std::ptrdiff_t> ends_;
  std::vector<double> bounds_, cost_;  // scratch of rebalance()
  int teams_ = 0;                      // threads of the last evaluate()'s team

  void chunk_ends(std::size_t threads);
  void rebalance(std::size_t threads);
};

/// The cost of a touching item, in items that are apart (see above).
inline constexpr double kTouchingCost = 20.0;

template <class Result>
void TouchingResults<Result>::chunk_ends(std::size_t threads) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(index_.size());
  if (ends_.size() == threads && ends_.back() == n) return;
  ends_.resize(threads);
  for (std::size_t t = 0; t < threads; ++t)
    ends_[t] =
        thread_share(n, static_cast<std::ptrdiff_t>(t), static_cast<std::ptrdiff_t>(threads)).end;
}

template <class Result>
void TouchingResults<Result>::rebalance(std::size_t threads) {
  // The cumulative cost at the chunk ends of this evaluate(), then each new end where
  // the cost, linear inside each old chunk, reaches its share: O(threads), no pass over
  // the items. Repeated every step it follows the packing as it changes.
  bounds_.assign(threads + 1, 0.0);
  cost_.assign(threads + 1, 0.0);
  for (std::size_t t = 0; t < threads; ++t) {
    bounds_[t + 1] = static_cast<double>(ends_[t]);
    cost_[t + 1] = cost_[t] + (bounds_[t + 1] - bounds_[t]) +
                   (kTouchingCost - 1.0) * static_cast<double>(counts_[t]);
  }
  const double total = cost_[threads];
  if (!(total > 0.0)) return;
  std::size_t c = 0;
  for (std::size_t t = 0; t + 1 < threads; ++t) {
    const double target = total * static_cast<double>(t + 1) / static_cast<double>(threads);
    while (c + 1 < threads && cost_[c + 1] < target)
      ++c;
    const double span = cost_[c + 1] - cost_[c];
    const double frac = span > 0.0 ? (target - cost_[c]) / span : 0.0;
    const double end = bounds_[c] + frac * (bounds_[c + 1] - bounds_[c]);
    ends_[t] = std::clamp(static_cast<std::ptrdiff_t>(std::llround(end)),
                          t == 0 ? std::ptrdiff_t{0} : ends_[t - 1], ends_.back());
  }
}

template <class Result>
template <class First, class Second>
void TouchingResults<Result>::evaluate(bool parallel, std::span<const std::uint32_t> order,
                                       std::size_t split, First&& first, Second&& second) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(index_.size());
  const std::ptrdiff_t cut = std::min(static_cast<std::ptrdiff_t>(split), n);
  const std::size_t max_threads = parallel ? static_cast<std::size_t>(omp_get_max_threads()) : 1;
  if (spill_.size() + 1 < max_threads) spill_.resize(max_threads - 1);
  if (counts_.size() < max_threads) counts_.resize(max_threads);
  if (max_threads > 1) chunk_ends(max_threads);
  const std::uint32_t* items = order.empty() ? nullptr : order.data();
#pragma omp parallel if (parallel && max_threads > 1)
  {
    const std::ptrdiff_t threads = omp_get_num_threads(), me = omp_get_thread_num();
    if (me == 0) teams_ = static_cast<int>(threads);
    // A team smaller than asked for (never in practice) takes equal chunks.
    const bool balanced = max_threads > 1 && static_cast<std::size_t>(threads) == max_threads;
    const ItemRange even = thread_share(n, me, threads);
    const std::ptrdiff_t lo = !balanced ? even.begin : me == 0 ? 0 : ends_[me - 1];
    const std::ptrdiff_t hi = balanced ? ends_[me] : even.end;
    Buffer& out = me == 0 ? list_ : spill_[static_cast<std::size_t>(me - 1)];
    // Locals, so that the stores of the loop body (byte stores may alias anything) do not
    // force them to be reloaded.
    Result* data = out.data();
    std::size_t size = 0, capacity = out.capacity;
    std::uint32_t* index = index_.data();
    const auto item_at = [items](std::ptrdiff_t p) {
      return items ? std::size_t{items[p]} : static_cast<std::size_t>(p);
    };
    // One kernel over positions [from, to) of this thread's chunk. The kernel is taken by
    // value: a local copy of its captures, which no store of its body can alias.
    const auto run = [&](std::ptrdiff_t from, std::ptrdiff_t to, auto touches) {
      for (std::ptrdiff_t p = from; p < to; ++p) {
        if (size == capacity) {
          out.used = size;
          out.grow(size + 1);
          data = out.data();
          capacity = out.capacity;
        }
        const std::size_t k = item_at(p);
        index[k] = touches(k, data[size]) ? static_cast<std::uint32_t>(size++) : kNone;
      }
    };
    run(lo, std::min(hi, cut), first);
    run(std::max(lo, cut), hi, second);
    out.used = size;
    if (threads > 1) {
      const std::uint32_t offset =
          static_cast<std::uint32_t>(ordered_append(list_, out, true, counts_));
      if (offset > 0)
        for (std::ptrdiff_t p = lo; p < hi; ++p) {
          const std::size_t k = item_at(p);
          if (index[k] != kNone) index[k] += offset;
        }
    } else {
      counts_[0] = size;
    }
  }
  if (max_threads > 1 && static_cast<std::size_t>(teams_) == max_threads) rebalance(max_threads);
}

}  // namespace fiberdem
