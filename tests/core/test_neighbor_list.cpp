// The cell-list broad phase finds exactly the pairs of a brute-force search.
#include <omp.h>
#include <catch2/catch.hpp>

#include <random>

#include "core/neighbor_list.h"
#include "core/parallel.h"
#include "tests/core/random_packing.h"

using namespace fiberdem;

namespace {

bool same_pairs(const std::vector<ElementPair>& a, const std::vector<ElementPair>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].i != b[k].i || a[k].j != b[k].j) return false;
  return true;
}

}  // namespace

TEST_CASE("cell list equals brute force on random dense packings", "[core][neighbor]") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ElementStore s = test::random_packing(300, seed, 0.02);
    for (double skin : {0.0, 2e-4, 1e-3}) {
      NeighborList list;
      list.build(s, skin);
      INFO("seed " << seed << " skin " << skin << " pairs " << list.pairs().size());
      CHECK(same_pairs(list.pairs(), all_pairs_within(s, skin)));
      // Dense: the random placement overlaps most elements with another, so even the
      // skin-0 list (axis segments within r_i + r_j) holds more than half as many pairs.
      CHECK(list.pairs().size() > s.size() / 2);
    }
  }
}

TEST_CASE("the list is rebuilt after moves beyond half the skin and stays exact",
          "[core][neighbor]") {
  ElementStore s = test::random_packing(200, 11, 0.015);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  const double skin = 3e-4;
  NeighborList list;
  list.build(s, skin);
  int rebuilds = 0;
  for (int round = 0; round < 40; ++round) {
    // Small random translations and rotations.
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.position[i] += 1e-5 * Vec3(g(rng), g(rng), g(rng));
      s.orientation[i] =
          (quat_from_rotation_vector(0.004 * Vec3(g(rng), g(rng), g(rng))) * s.orientation[i])
              .normalized();
    }
    s.update_axes();
    if (list.update(s, skin)) {
      ++rebuilds;
      CHECK(same_pairs(list.pairs(), all_pairs_within(s, skin)));
    } else {
      // Without a rebuild the list must still hold every pair now within reach (skin 0).
      const auto touching = all_pairs_within(s, 0.0);
      for (const ElementPair& p : touching) {
        const bool listed =
            std::any_of(list.pairs().begin(), list.pairs().end(),
                        [&](const ElementPair& q) { return q.i == p.i && q.j == p.j; });
        CHECK(listed);
      }
    }
  }
  CHECK(rebuilds > 2);
  CHECK(rebuilds < 40);
}

TEST_CASE("per-element slot lists index every pair twice, ascending", "[core][neighbor]") {
  ElementStore s = test::random_packing(150, 21, 0.012);
  NeighborList list;
  list.build(s, 2e-4);
  std::vector<int> seen(list.pairs().size(), 0);
  for (std::size_t e = 0; e < s.size(); ++e) {
    for (std::size_t k = list.slot_begin(e); k < list.slot_begin(e + 1); ++k) {
      const std::uint32_t slot = list.slots()[k];
      const ElementPair& p = list.pairs()[slot];
      CHECK((p.i == e || p.j == e));
      if (k > list.slot_begin(e)) CHECK(list.slots()[k - 1] < slot);
      ++seen[slot];
    }
  }
  CHECK(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 2; }));
}

TEST_CASE("the pair list does not depend on the thread count", "[core][neighbor]") {
  ElementStore s = test::random_packing(800, 8, 0.02);
  REQUIRE(s.size() > 2 * kMinParallelItems);  // large enough to run in parallel
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  NeighborList one;
  one.build(s, 2e-4);
  omp_set_num_threads(2);
  NeighborList two;
  two.build(s, 2e-4);
  omp_set_num_threads(saved);
  CHECK(same_pairs(one.pairs(), two.pairs()));
}

TEST_CASE("same-fiber exclusion: neighbours always, further ones only when closer than r_i + r_j",
          "[core][neighbor]") {
  ElementStore s;
  const double d = 1e-3;
  // Long elements (Lc = 2d): only consecutive pairs excluded.
  add_straight_fiber(s, Vec3::Zero(), Vec3(5 * 2 * d + d, 0, 0), d, 5, 1000.0);
  // Short elements (Lc = 0.3d): the gap after m-1 elements in between is 0.3 d (m-1),
  // below d while m - 1 < 3.33, so elements up to 4 apart are excluded.
  add_straight_fiber(s, Vec3(0, 1, 0), Vec3(10 * 0.3 * d + d, 1, 0), d, 10, 1000.0);
  const auto end = contact_exclusion_end(s);
  CHECK(end[0] == 2);
  CHECK(end[3] == 5);  // clipped at the fiber's end
  CHECK(end[5] == 5 + 5);
  CHECK(end[9] == 14);
}
