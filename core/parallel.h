// When a loop is worth running in parallel. Every OpenMP loop of the step carries
// `if (parallel_worth(n))`: for a few hundred items the fork/join and barrier costs
// exceed the work, and on an oversubscribed machine a spinning barrier can cost far more
// than the loop. The choice never changes a result: each loop writes per-item slots and
// sums in a fixed order, so the output is bit-identical either way.
#pragma once

#include <cstddef>

namespace fiberdem {

inline constexpr std::ptrdiff_t kMinParallelItems = 1024;

inline bool parallel_worth(std::ptrdiff_t items) { return items >= kMinParallelItems; }

}  // namespace fiberdem
