// Capsule-plane contact geometry: one sphere-plane contact per penetrating axis end.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "contact/geometry/segment_plane.h"
#include "contact/laws/kidokoro_normal.h"

using namespace fiberdem;

namespace {
const double kR = 1.2e-3, kH = 2.4 * kR;
const Plane kFloor{Vec3(0.0, 0.0, -0.01), Vec3::UnitZ()};
}  // namespace

TEST_CASE("segment_plane: a capsule lying flat gets two contacts with the right overlaps",
          "[contact][segment_plane]") {
  const double delta = 2e-5;
  const Capsule c{Vec3(0.003, 0.004, -0.01 + kR - delta), Vec3::UnitX(), kH, kR};
  const PlaneContacts p = segment_plane(c, kFloor);
  REQUIRE(p.count == 2);
  for (int k = 0; k < 2; ++k) {
    const ContactGeometry& g = p.contact[k];
    CHECK(p.end[k] == k);
    CHECK(g.touching);
    CHECK(g.pattern == ContactPattern::end_wall);
    // Coordinates ~0.01 m: round-off ~2e-18 m, 1e-13 of delta.
    CHECK(g.overlap == Approx(delta).epsilon(1e-10));
    CHECK((g.normal + Vec3::UnitZ()).norm() == 0.0);  // from the element into the wall
    CHECK(g.s == (k == 0 ? -1.0 : 1.0));
    const Vec3 end = c.centre + g.s * kH * c.axis;
    CHECK((g.point - (end - (kR - 0.5 * g.overlap) * Vec3::UnitZ())).norm() < 1e-18);
    CHECK((g.lever_i - (g.point - c.centre)).norm() == 0.0);
    // Sphere on a flat: curvature 1/r both ways, so R* = r.
    CHECK(g.curvature_min == 1.0 / kR);
    CHECK(g.curvature_max == 1.0 / kR);
  }
}

TEST_CASE("segment_plane: a tilted capsule touches with its lower end only, keyed by that end",
          "[contact][segment_plane]") {
  const double tilt = 0.2, delta = 3e-5;
  // End 1 (at +h along the axis) points down; its sphere dips delta into the floor.
  const Vec3 axis(std::cos(tilt), 0.0, -std::sin(tilt));
  const Vec3 centre(0.0, 0.0, -0.01 + kR - delta + kH * std::sin(tilt));
  const PlaneContacts p = segment_plane(Capsule{centre, axis, kH, kR}, kFloor);
  REQUIRE(p.count == 1);
  CHECK(p.end[0] == 1);
  CHECK(p.contact[0].s == 1.0);
  CHECK(p.contact[0].overlap == Approx(delta).epsilon(1e-10));
  // Flipping the axis flips the end index but not the contact.
  const PlaneContacts q = segment_plane(Capsule{centre, -axis, kH, kR}, kFloor);
  REQUIRE(q.count == 1);
  CHECK(q.end[0] == 0);
  CHECK((q.contact[0].point - p.contact[0].point).norm() < 1e-18);
}

TEST_CASE("segment_plane: a sphere against a plane is one Hertz contact with R* = r",
          "[contact][segment_plane]") {
  const double delta = 1e-5;
  const Plane wall{Vec3(0.02, 0.0, 0.0), Vec3(-1.0, 0.0, 0.0)};  // the domain is at x < 0.02
  const Capsule ball{Vec3(0.02 - kR + delta, 0.0, 0.0), Vec3::UnitZ(), 0.0, kR};
  const PlaneContacts p = segment_plane(ball, wall);
  REQUIRE(p.count == 1);
  CHECK(p.end[0] == 0);
  CHECK(p.contact[0].s == 0.0);
  CHECK((p.contact[0].normal - Vec3::UnitX()).norm() == 0.0);
  const KidokoroNormal law(KidokoroNormal::Params(against_rigid_wall(6.35e6, 0.45, 0.5, 0.0)));
  const NormalForce f = law.force(p.contact[0]);
  CHECK_FALSE(f.line_contact);
  // Coordinates ~0.02 m: delta carries ~3e-18 m of round-off, 3e-13 relative.
  CHECK(f.force ==
        Approx(4.0 / 3.0 * law.params.effective_modulus * std::sqrt(kR) * std::pow(delta, 1.5))
            .epsilon(1e-11));
  // Out of reach: no contact.
  const Capsule away{Vec3(0.02 - kR - 1e-6, 0.0, 0.0), Vec3::UnitZ(), 0.0, kR};
  CHECK(segment_plane(away, wall).count == 0);
}

TEST_CASE("segment_plane: the wall line chord keeps the Hertz branch at any overlap",
          "[contact][segment_plane]") {
  const KidokoroNormal law(KidokoroNormal::Params(against_rigid_wall(6.35e6, 0.45, 0.5, 0.0)));
  for (const double fraction : {1e-4, 1e-2, 0.3, 1.0, 1.5}) {
    const Capsule ball{Vec3(0, 0, -0.01 + kR - fraction * kR), Vec3::UnitZ(), 0.0, kR};
    const PlaneContacts p = segment_plane(ball, kFloor);
    REQUIRE(p.count == 1);
    CHECK_FALSE(law.force(p.contact[0]).line_contact);
  }
}
