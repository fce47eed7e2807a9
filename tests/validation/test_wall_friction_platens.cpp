// contact.wall_friction_walls: a capsule sliding on a wall, pressed onto it by gravity,
// decelerates at mu g on a frictional wall (Coulomb sliding under the constant normal force
// m g: v(t) = v0 - mu g t until it stops) and keeps its speed on a frictionless one. With
// `platens` only the walls normal to z (the triaxial box's bottom and top) are frictional:
// the capsule slides on a floor (normal +z, gravity -z) at mu g and on a side wall (normal
// +x, gravity -x) freely; with `all` both decelerate. Both walls are in every scene, so the
// per-wall choice is made among several walls.
#include <catch2/catch.hpp>
#include <cmath>

#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

constexpr double kDiameter = 1e-3;
constexpr double kRadius = 0.5 * kDiameter;
constexpr double kLength = 3.4 * kDiameter;  // one element of axis 2.4 d
constexpr double kG = 9.81;
constexpr double kMu = 0.3;
constexpr double kSpeed = 0.05;  // m/s, along the wall
// Half the time the capsule needs to stop on a frictional wall: it is still sliding.
constexpr double kDuration = 0.5 * kSpeed / (kMu * kG);

enum class Surface { floor, side_wall };

// The capsule's speed along its sliding direction after kDuration, m/s.
double slide(Surface on, const char* walls) {
  SceneMaterial m;
  ContactSceneSettings c;
  c.wall_friction = kMu;
  c.wall_friction_walls = walls;
  c.duration = kDuration;
  const bool floor = on == Surface::floor;
  // Lying on the surface (zero overlap: gravity presses it in), far from the other wall,
  // sliding along its axis away from it (floor: +x) or parallel to both walls (side: +y).
  c.gravity = floor ? Vec3(0, 0, -kG) : Vec3(-kG, 0, 0);
  const Vec3 start = floor ? Vec3(0.02, 0.0, kRadius) : Vec3(kRadius, 0.0, 0.02);
  const Vec3 along = floor ? Vec3::UnitX() : Vec3::UnitY();
  const std::string text =
      contact_scene_header(m, c) + "  walls:\n" + wall_entry(Vec3::Zero(), Vec3::UnitZ()) +
      wall_entry(Vec3::Zero(), Vec3::UnitX()) + "  fibers:\n" +
      fiber_entry(start, start + kLength * along, kDiameter, 1, kSpeed * along);
  Simulation sim(parse_experiment(text, "slide.yaml"));
  sim.advance(c.duration);
  REQUIRE(sim.walls()[floor ? 0 : 1].contacts == 2);  // both ends on the surface
  REQUIRE(sim.walls()[floor ? 1 : 0].contacts == 0);  // the other wall untouched
  return sim.elements().velocity[0].dot(along);
}

}  // namespace

TEST_CASE(
    "wall friction on the platens only: a capsule slides at mu g on a floor and freely on a "
    "side wall",
    "[validation][contact][wall]") {
  SingleThread one_thread;
  const double decelerated = kSpeed - kMu * kG * kDuration;  // = kSpeed / 2
  // Tolerance of the frictional slide: while it slides the friction is mu f_n at every
  // instant, so the speed lost is mu (g T + v_n(T)) whatever the normal force does. The
  // landing from zero overlap rings at ~1.5 kHz, damped by the restitution 0.5 to ~e^-16 of
  // its ~1e-3 m/s by T; the tangential spring reaches mu f_n in ~1 us of the 8.5 ms. 1 % of
  // the speed lost bounds both with a wide margin.
  const double tolerance = 0.01 * (kSpeed - decelerated);
  SECTION("platens") {
    const double on_floor = slide(Surface::floor, "platens");
    const double on_side = slide(Surface::side_wall, "platens");
    report("platens: floor speed error / speed lost", (on_floor - decelerated) / (kSpeed / 2));
    report("platens: side-wall speed change / v0", (on_side - kSpeed) / kSpeed);
    CHECK(std::abs(on_floor - decelerated) < tolerance);
    // A frictionless wall exerts no tangential force at all: only round-off changes it.
    CHECK(std::abs(on_side - kSpeed) < 1e-12 * kSpeed);
  }
  SECTION("all walls") {
    CHECK(std::abs(slide(Surface::floor, "all") - decelerated) < tolerance);
    CHECK(std::abs(slide(Surface::side_wall, "all") - decelerated) < tolerance);
  }
}
