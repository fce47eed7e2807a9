// touching_geometry (the contact pass's entry) gives the bits of segment_segment, on random
// pairs concentrated around first touch (where a different decision would show). The sphere
// kernel against the general geometry: test_sphere_shortcuts.cpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include "contact/geometry/segment_segment.h"

#include "tests/contact/same_geometry.h"

using namespace fiberdem;

using test::random_unit;
using test::same_bits;
using test::same_geometry;

TEST_CASE("touching_geometry decides exactly as segment_segment", "[contact][segment_segment]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int touching = 0, near = 0;
  for (int k = 0; k < 50000; ++k) {
    Capsule a, b;
    a.radius = 1.2e-3;
    b.radius = k % 2 ? 1.2e-3 : 1e-3 * (0.5 + u(rng));
    a.half_length = k % 7 == 0 ? 0.0 : 5e-3 * u(rng);
    b.half_length = k % 5 == 0 ? 0.0 : 5e-3 * u(rng);
    a.axis = random_unit(rng);
    // Every fourth pair nearly parallel (tilts down to 1e-12 rad), the hard case of the
    // closest points.
    b.axis = k % 4 == 0
                 ? Vec3(a.axis + std::pow(10.0, -12.0 * u(rng)) * random_unit(rng)).normalized()
                 : random_unit(rng);
    a.centre = Vec3(u(rng), u(rng), u(rng)) * 0.1;
    // Place b so that its closest axis distance to a is the radius sum times a factor in
    // [0.9, 1.1], or, every tenth pair, within 1e-14 relative of first touch.
    b.centre = a.centre + 0.02 * random_unit(rng);
    const ContactGeometry probe = segment_segment(a, b);
    const double target = (a.radius + b.radius) *
                          (k % 10 == 0 ? 1.0 + 1e-14 * (2.0 * u(rng) - 1.0) : 0.9 + 0.2 * u(rng));
    b.centre += (target - (a.radius + b.radius - probe.overlap)) * probe.normal;
    const ContactGeometry g = segment_segment(a, b);
    touching += g.touching ? 1 : 0;
    near += std::abs(g.overlap) < 1e-12 * (a.radius + b.radius) ? 1 : 0;
    INFO("pair " << k);
    ContactGeometry out;
    out.overlap = 123.0;  // a marker: left alone when apart
    REQUIRE(touching_geometry(a, b, out) == g.touching);
    REQUIRE((g.touching ? same_geometry(out, g) : out.overlap == 123.0));
  }
  CHECK(touching > 10000);
  CHECK(near > 1000);  // ~5000 pairs placed within ~1e-14 of touching
}
