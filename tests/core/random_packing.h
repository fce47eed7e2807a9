// A random packing for broad-phase and reordering tests: fibers of 1 to 6 elements and
// some spheres at random positions and directions in a small box, so that most elements
// have many neighbours. Overlaps are allowed (the broad phase does not care).
#pragma once

#include <cstdint>
#include <random>

#include "core/element_store.h"
#include "fiber/fiber_builder.h"

namespace fiberdem::test {

inline ElementStore random_packing(int fibers, std::uint64_t seed, double box) {
  ElementStore s;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, box);
  std::normal_distribution<double> g(0.0, 1.0);
  const double d = 1e-3;
  for (int k = 0; k < fibers; ++k) {
    const Vec3 c(u(rng), u(rng), u(rng));
    const Vec3 axis = Vec3(g(rng), g(rng), g(rng)).normalized();
    if (k % 7 == 0) {
      add_straight_fiber(s, c, c + d * axis, d, 1, 1000.0);  // a sphere
      continue;
    }
    const int n = 1 + k % 6;
    const double length = d * (1.0 + 0.8 * n * (1 + k % 3));
    add_straight_fiber(s, c - 0.5 * length * axis, c + 0.5 * length * axis, d, n, 1000.0);
  }
  return s;
}

}  // namespace fiberdem::test
