// The broad phase's segment distance against the contact geometry's closest points
// (an independent implementation with cross-product parameters for near-parallel axes).
#include <catch2/catch.hpp>

#include <random>

#include "contact/geometry/segment_segment.h"
#include "core/segment_distance.h"

using namespace fiberdem;

TEST_CASE("segment distance equals the contact geometry's closest-point distance",
          "[core][neighbor]") {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    Capsule a, b;
    a.centre = Vec3(g(rng), g(rng), g(rng));
    b.centre = a.centre + 2.0 * Vec3(g(rng), g(rng), g(rng));
    a.axis = Vec3(g(rng), g(rng), g(rng)).normalized();
    // A quarter of the pairs nearly or exactly parallel, some spheres (zero length).
    const Vec3 tilt =
        Vec3(g(rng), g(rng), g(rng)) * (k % 8 == 0 ? 0.0 : std::pow(10.0, -12 * u(rng)));
    b.axis = k % 4 == 0 ? (a.axis + tilt).normalized() : Vec3(g(rng), g(rng), g(rng)).normalized();
    a.half_length = k % 13 == 0 ? 0.0 : 2.0 * u(rng);
    b.half_length = k % 11 == 0 ? 0.0 : 2.0 * u(rng);
    const AxisParameters p = closest_axis_parameters(a, b);
    const double reference = (axis_point(a, p.s) - axis_point(b, p.t)).norm();
    const double d = std::sqrt(segment_distance_squared(axis_point(a, -1.0), axis_point(a, 1.0),
                                                        axis_point(b, -1.0), axis_point(b, 1.0)));
    worst = std::max(worst, std::abs(d - reference));
  }
  // Lengths and distances are O(1). Near the optimum the distance is quadratic in the
  // parameter, so a rounded parameter costs only second-order error, except for axes so
  // nearly parallel (sin(theta) < ~sqrt(eps) = 1.5e-8) that the parameter is arbitrary:
  // then the error is at most L sin(theta) < 4 x 1.5e-8. 1e-7 bounds that; the broad
  // phase's margin (1e-6 of the reach, reach ~ L) covers it.
  CHECK(worst < 1e-7);
}
