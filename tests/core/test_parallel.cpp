// The ordered append of core/parallel.h: per-thread parts of a parallel region laid end to
// end in thread order give the serial loop's output, in item order, on any team size.
#include <catch2/catch.hpp>

#include <omp.h>

#include <cstdint>
#include <vector>

#include "core/parallel.h"

using namespace fiberdem;

namespace {

// The output of item k: none, one or two values, so that parts differ in length and some
// are empty (whole chunks without output when `sparse`).
void emit(std::ptrdiff_t k, bool sparse, std::vector<std::int64_t>& out) {
  if (sparse && k % 97 != 0) return;
  if (k % 3 == 0) return;
  out.push_back(10 * k);
  if (k % 5 == 0) out.push_back(10 * k + 1);
}

// The loop over [0, n) on `threads` threads with ordered_append; `offsets` gets each
// item's first output index from the returned part offsets.
std::vector<std::int64_t> parallel_output(std::ptrdiff_t n, int threads, bool in_place, bool sparse,
                                          std::vector<std::int64_t>& offsets) {
  std::vector<std::int64_t> out{-1, -2, -3};  // stale content, discarded
  std::vector<std::vector<std::int64_t>> parts(static_cast<std::size_t>(threads));
  std::vector<std::size_t> counts(static_cast<std::size_t>(threads));
  offsets.assign(static_cast<std::size_t>(n), -1);
#pragma omp parallel num_threads(threads)
  {
    const int me = omp_get_thread_num();
    const ItemRange r = thread_share(n, me, omp_get_num_threads());
    std::vector<std::int64_t>& mine =
        in_place && me == 0 ? out : parts[static_cast<std::size_t>(me)];
    mine.clear();
    std::vector<std::int64_t> local_offset(static_cast<std::size_t>(r.end - r.begin));
    for (std::ptrdiff_t k = r.begin; k < r.end; ++k) {
      local_offset[static_cast<std::size_t>(k - r.begin)] = static_cast<std::int64_t>(mine.size());
      emit(k, sparse, mine);
    }
    const std::size_t base = ordered_append(out, mine, in_place, counts);
    for (std::ptrdiff_t k = r.begin; k < r.end; ++k)
      offsets[static_cast<std::size_t>(k)] =
          static_cast<std::int64_t>(base) + local_offset[static_cast<std::size_t>(k - r.begin)];
  }
  return out;
}

}  // namespace

TEST_CASE("ordered_append lays the parts out in item order on any team size", "[parallel]") {
  for (const std::ptrdiff_t n :
       {std::ptrdiff_t{0}, std::ptrdiff_t{1}, std::ptrdiff_t{7}, std::ptrdiff_t{1000}}) {
    for (const bool sparse : {false, true}) {
      std::vector<std::int64_t> serial, serial_offsets;
      for (std::ptrdiff_t k = 0; k < n; ++k) {
        serial_offsets.push_back(static_cast<std::int64_t>(serial.size()));
        emit(k, sparse, serial);
      }
      for (int threads = 1; threads <= 4; ++threads) {
        for (const bool in_place : {false, true}) {
          INFO("n " << n << ", sparse " << sparse << ", threads " << threads << ", in place "
                    << in_place);
          std::vector<std::int64_t> offsets;
          const std::vector<std::int64_t> out =
              parallel_output(n, threads, in_place, sparse, offsets);
          CHECK(out == serial);
          // Each item's output sits where the returned offset of its thread's part says.
          CHECK(offsets == serial_offsets);
        }
      }
    }
  }
}
