// The compact per-step results of the touching items (contact/touching_results.h): on any
// thread count the list holds exactly the touching items' results in ascending item
// order, and each item's index finds its own result, including in steps with more
// touching items than any step before (the buffers grow inside the parallel loop) and
// after a reset.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

#include "contact/touching_results.h"
#include "core/parallel.h"

namespace fiberdem {
namespace {

struct ItemResult {
  double value;
  std::uint32_t item;
};

// Whether item k touches in step `step`: a fixed pseudo-random pattern whose share of
// touching items rises from step to step (and drops in the last one).
bool touches(std::size_t k, int step) {
  const std::uint64_t h = (static_cast<std::uint64_t>(k) * 2654435761u + 977u * step) % 1000u;
  const std::uint64_t share[] = {50, 300, 200, 700, 950, 100};  // per mille
  return h < share[step];
}

double value_of(std::size_t k, int step) {
  return 0.5 * static_cast<double>(k) + step;
}

// Evaluates `steps` steps on `threads` threads and checks every step's list and index.
void check_run(int threads, std::size_t items) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  TouchingResults<ItemResult> results;
  results.reset(items);
  for (int step = 0; step < 6; ++step) {
    if (step == 5) results.reset(items);  // a rebuild between steps
    results.evaluate(parallel_worth(static_cast<std::ptrdiff_t>(items)),
                     [&](std::size_t k, ItemResult& r) {
                       if (!touches(k, step)) return false;
                       r.value = value_of(k, step);
                       r.item = static_cast<std::uint32_t>(k);
                       return true;
                     });
    std::vector<std::uint32_t> expected;
    for (std::size_t k = 0; k < items; ++k)
      if (touches(k, step)) expected.push_back(static_cast<std::uint32_t>(k));
    const auto list = results.list();
    REQUIRE(list.size() == expected.size());
    for (std::size_t q = 0; q < list.size(); ++q) {
      REQUIRE(list[q].item == expected[q]);                   // ascending item order
      REQUIRE(list[q].value == value_of(expected[q], step));  // exact: copied, not computed
    }
    for (std::size_t k = 0; k < items; ++k) {
      const std::uint32_t q = results.index(k);
      if (!touches(k, step)) {
        REQUIRE(q == TouchingResults<ItemResult>::kNone);
        continue;
      }
      REQUIRE(q < list.size());
      REQUIRE(list[q].item == k);
    }
    REQUIRE(results.result_capacity() >= list.size());
  }
  omp_set_num_threads(saved);
}

}  // namespace

TEST_CASE("touching results: compact list in item order on any thread count",
          "[contact][touching_results]") {
  // More items than kMinParallelItems, so that the loop runs in parallel.
  const std::size_t items = 4 * static_cast<std::size_t>(kMinParallelItems) + 37;
  for (int threads : {1, 2, 3}) {
    INFO("threads " << threads);
    check_run(threads, items);
  }
}

TEST_CASE("touching results: a few items, serial", "[contact][touching_results]") {
  check_run(2, 17);  // below kMinParallelItems: one thread whatever the thread count
}

}  // namespace fiberdem
