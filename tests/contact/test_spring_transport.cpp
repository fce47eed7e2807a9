// Transport of the tangential spring into the current tangent plane.
#include <catch2/catch.hpp>

#include <random>

#include "contact/pair_state.h"
#include "contact/spring_transport.h"

using namespace fiberdem;

TEST_CASE("spring_transport: transported spring keeps its length and lies in the new tangent plane",
          "[contact][spring_transport]") {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 spring = 1e-6 * Vec3(normal(rng), normal(rng), normal(rng));
    const Vec3 unit = Vec3(normal(rng), normal(rng), normal(rng)).normalized();
    const Vec3 moved = transport_spring(spring, unit);
    // Round-off of a projection and one rescaling: a few 1e-16 relative.
    REQUIRE(moved.norm() == Approx(spring.norm()).epsilon(1e-14));
    REQUIRE(std::abs(moved.dot(unit)) <= 1e-14 * spring.norm());
    // It is the projection, rescaled: same direction within the plane.
    const Vec3 projected = spring - spring.dot(unit) * unit;
    REQUIRE(moved.normalized().dot(projected.normalized()) == Approx(1.0).epsilon(1e-14));
  }
}

TEST_CASE(
    "spring_transport: a spring already in the plane is unchanged, one along the normal is dropped",
    "[contact][spring_transport]") {
  const Vec3 n = Vec3(0, 0, 1);
  const Vec3 in_plane(1e-6, -2e-6, 0);
  CHECK((transport_spring(in_plane, n) - in_plane).norm() <= 1e-22);
  CHECK(transport_spring(Vec3(0, 0, 1e-6), n).norm() == 0.0);
  CHECK(transport_spring(Vec3::Zero(), n).norm() == 0.0);
}

TEST_CASE("spring_transport: the pair state is plain data", "[contact][spring_transport]") {
  STATIC_REQUIRE(std::is_trivially_copyable_v<PairState>);
  const Vec3 xi(1e-7, 2e-7, -3e-7);
  CHECK((PairState::with_spring(xi).spring_vector() - xi).norm() == 0.0);
  CHECK(PairState{}.spring_vector().norm() == 0.0);
}
