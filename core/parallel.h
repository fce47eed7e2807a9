// When a loop is worth running in parallel. Every OpenMP loop of the step carries
// `if (parallel_worth(n))`: for a few hundred items the fork/join and barrier costs
// exceed the work, and on an oversubscribed machine a spinning barrier can cost far more
// than the loop. The choice never changes a result: each loop writes per-item slots and
// sums in a fixed order, so the output is bit-identical either way.
#pragma once

#include <cstddef>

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

}  // namespace fiberdem
