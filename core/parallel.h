// When a loop is worth running in parallel. Every OpenMP loop of the step carries
// `if (parallel_worth(n))`: for a few hundred items the fork/join and barrier costs
// exceed the work, and on an oversubscribed machine a spinning barrier can cost far more
// than the loop. The choice never changes a result: each loop writes per-item slots and
// sums in a fixed order, so the output is bit-identical either way.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <span>

namespace fiberdem {

inline constexpr std::ptrdiff_t kMinParallelItems = 1024;

inline bool parallel_worth(std::ptrdiff_t items) {
  return items >= kMinParallelItems;
}

/// The share of thread `me` of `threads` in [0, n): contiguous ranges, ascending with the
/// thread number, covering [0, n) once. For loops that keep a running value from one item
/// to the next, or fill per-thread buffers laid end to end afterwards in item order.
struct ItemRange {
  std::ptrdiff_t begin, end;
};
inline ItemRange thread_share(std::ptrdiff_t n, std::ptrdiff_t me, std::ptrdiff_t threads) {
  return {n * me / threads, n * (me + 1) / threads};
}

/// The ordered append of a parallel region whose thread t has appended the output of the
/// t-th contiguous range of items (thread_share, the chunks of schedule(static)) to a part
/// of its own: lays the parts end to end in thread order, which is item order on any
/// thread count. Every thread of the team calls it once its part is complete (it holds
/// barriers). When `first_in_place`, thread 0 has appended straight to `out` (from empty)
/// and its part stays where it is, so on one thread nothing is copied; otherwise `out` may
/// still be read while the parts are filled (the first barrier here ends that) and every
/// part is copied. `counts` has a slot per thread of the team. Returns the offset of the
/// calling thread's part in `out`, for indices into it. `out` is complete after the next
/// barrier (the end of the region). Out and Part: size(), data(); Out also resize(n), which
/// keeps its first elements.
template <class Out, class Part>
std::size_t ordered_append(Out& out, const Part& part, bool first_in_place,
                           std::span<std::size_t> counts) {
  const int threads = omp_get_num_threads(), me = omp_get_thread_num();
  const bool in_place = first_in_place && me == 0;
  counts[static_cast<std::size_t>(me)] = in_place ? out.size() : part.size();
#pragma omp barrier
#pragma omp single
  {
    std::size_t total = 0;
    for (int t = 0; t < threads; ++t)
      total += counts[static_cast<std::size_t>(t)];
    out.resize(total);
  }  // implicit barrier: `out` is sized before any part is copied into it
  std::size_t base = 0;
  for (int t = 0; t < me; ++t)
    base += counts[static_cast<std::size_t>(t)];
  if (!in_place) std::copy(part.data(), part.data() + part.size(), out.data() + base);
  return base;
}

}  // namespace fiberdem
