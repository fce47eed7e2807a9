// Spatial reordering of whole fibers (core/reorder.h): a permutation of whole fibers that
// carries every per-element quantity along, and a broad phase that stays exact through it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>

#include "core/neighbor_list.h"
#include "core/reorder.h"
#include "tests/core/random_packing.h"

using namespace fiberdem;

namespace {

// A random packing (tests/core/random_packing.h) with random velocities, loads and some
// fixed elements, so that every per-element array has something to follow.
ElementStore random_fibers(int fibers, std::uint64_t seed, double box) {
  ElementStore s = test::random_packing(fibers, seed, box);
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> g(0.0, 1.0);
  s.enable_external_loads();
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.velocity[i] = Vec3(g(rng), g(rng), g(rng));
    s.external_force[i] = Vec3(g(rng), g(rng), g(rng));
    s.fixed[i] = i % 17 == 0 ? 1 : 0;
  }
  return s;
}

// The pair set in terms of stable ids (lower id first), sorted: comparable across orders.
std::vector<std::pair<std::int64_t, std::int64_t>> id_pairs(const ElementStore& s,
                                                            const std::vector<ElementPair>& pairs) {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  for (const ElementPair& p : pairs)
    out.emplace_back(std::min(s.id[p.i], s.id[p.j]), std::max(s.id[p.i], s.id[p.j]));
  std::sort(out.begin(), out.end());
  return out;
}

bool same_pairs(const std::vector<ElementPair>& a, const std::vector<ElementPair>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](auto& x, auto& y) {
           return x.i == y.i && x.j == y.j;
         });
}

}  // namespace

TEST_CASE("Morton order moves whole fibers and every element quantity with its id",
          "[core][reorder]") {
  const ElementStore before = random_fibers(120, 3, 0.03);
  ElementStore s = before;
  const std::vector<std::uint32_t> order = fiber_morton_order(s);
  // A permutation of all elements.
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> identity(s.size());
  std::iota(identity.begin(), identity.end(), 0u);
  REQUIRE(sorted == identity);
  CHECK(order != identity);  // random placement order is not the curve's order
  permute_elements(s, order);
  REQUIRE(s.fiber_count() == before.fiber_count());
  REQUIRE(s.first.back() == s.size());
  for (std::size_t f = 0; f < s.fiber_count(); ++f) {
    // Each new fiber is one old fiber, its elements consecutive and in their old order.
    const std::size_t old_first = order[s.first[f]];
    const std::int32_t old_fiber = before.fiber[old_first];
    CHECK(s.fiber_size(f) == before.fiber_size(static_cast<std::size_t>(old_fiber)));
    CHECK(old_first == before.first[static_cast<std::size_t>(old_fiber)]);
    for (std::size_t i = s.first[f]; i < s.first[f + 1]; ++i) {
      CHECK(s.fiber[i] == static_cast<std::int32_t>(f));
      CHECK(order[i] == old_first + (i - s.first[f]));
    }
  }
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::size_t o = order[k];
    CHECK(s.id[k] == before.id[o]);
    CHECK(s.position[k] == before.position[o]);
    CHECK(s.orientation[k].coeffs() == before.orientation[o].coeffs());
    CHECK(s.axis[k] == before.axis[o]);
    CHECK(s.velocity[k] == before.velocity[o]);
    CHECK(s.mass[k] == before.mass[o]);
    CHECK(s.half_length[k] == before.half_length[o]);
    CHECK(s.fixed[k] == before.fixed[o]);
    CHECK(s.external_force[k] == before.external_force[o]);
  }
  // Sorting again leaves the order unchanged: the curve order is a fixed point.
  const std::vector<std::uint32_t> again = fiber_morton_order(s);
  CHECK(again == identity);
}

TEST_CASE("the broad phase equals brute force after many rebuilds and reorderings",
          "[core][reorder][neighbor]") {
  ElementStore s = random_fibers(250, 7, 0.018);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  const double skin = 3e-4;
  NeighborList list;
  list.build(s, skin);
  int rebuilds = 0, reorders = 0;
  for (int round = 0; round < 60; ++round) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.position[i] += 2e-5 * Vec3(g(rng), g(rng), g(rng));
      s.orientation[i] =
          (quat_from_rotation_vector(0.005 * Vec3(g(rng), g(rng), g(rng))) * s.orientation[i])
              .normalized();
    }
    s.update_axes();
    if (round % 5 == 4) {
      // A drifted packing has moved off the curve order; reorder it.
      const auto before = id_pairs(s, all_pairs_within(s, skin));
      permute_elements(s, fiber_morton_order(s));
      list.invalidate();
      ++reorders;
      // The candidate set, in ids, does not depend on the element order.
      CHECK(id_pairs(s, all_pairs_within(s, skin)) == before);
    }
    if (list.update(s, skin)) {
      ++rebuilds;
      INFO("round " << round);
      CHECK(same_pairs(list.pairs(), all_pairs_within(s, skin)));
    }
  }
  CHECK(rebuilds >= reorders);
  CHECK(rebuilds > reorders);  // rebuilds for motion too, not only after reorders
}
