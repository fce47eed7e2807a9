// Restitution of head-on impacts through scenes: e = -(v_n after)/(v_n before) must be
// the configured material.restitution, independent of the impact speed.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

constexpr double kDiameter = 1e-3;
constexpr double kRadius = 0.5 * kDiameter;

struct Impact {
  double restitution;  ///< measured
  int contact_steps;   ///< steps with the contact on
  double time_step;
};

// Steps the scene until the contact has come and gone; `velocity` gives the relative normal
// velocity (negative while approaching), `touching` whether the contact is on.
Impact run_impact(const std::string& text, const std::function<double(const Simulation&)>& velocity,
                  const std::function<bool(const Simulation&)>& touching) {
  Simulation sim(parse_experiment(text, "impact.yaml"));
  const double before = velocity(sim);
  int on = 0;
  for (int k = 0; k < 2000000; ++k) {
    sim.step();
    if (touching(sim)) {
      ++on;
    } else if (on > 0) {
      break;
    }
  }
  REQUIRE(on > 0);
  REQUIRE(!touching(sim));
  return {-velocity(sim) / before, on, sim.time_step()};
}

ContactSceneSettings settings(double e) {
  ContactSceneSettings c;
  c.restitution = e;
  c.duration = 1.0;
  return c;
}

// Initial gap between the surfaces: small against the flight per step is not needed (free
// flight is exact); 1e-3 d keeps the runs short at 0.01 m/s.
constexpr double kGap = 1e-3 * kDiameter;

Impact spheres(double e, double v, double safety) {
  SceneMaterial m;
  m.time_step_safety = safety;
  const double x = kRadius + 0.5 * kGap;
  const Vec3 half(0.5 * kDiameter, 0, 0);
  const std::string text = contact_scene_header(m, settings(e)) + "  fibers:\n" +
                           fiber_entry(Vec3(-x, 0, 0) - half, Vec3(-x, 0, 0) + half, kDiameter, 1,
                                       Vec3(0.5 * v, 0, 0)) +
                           fiber_entry(Vec3(x, 0, 0) - half, Vec3(x, 0, 0) + half, kDiameter, 1,
                                       Vec3(-0.5 * v, 0, 0));
  return run_impact(
      text,
      [](const Simulation& s) { return (s.elements().velocity[1] - s.elements().velocity[0]).x(); },
      [](const Simulation& s) { return s.contacts().active_count() > 0; });
}

Impact crossed_rods(double e, double v, double safety) {
  SceneMaterial m;
  m.time_step_safety = safety;
  const double half = 2.0 * kDiameter;  // rods 4 d tip to tip
  const double z = kDiameter + kGap;
  const std::string text = contact_scene_header(m, settings(e)) + "  fibers:\n" +
                           fiber_entry(Vec3(-half, 0, 0), Vec3(half, 0, 0), kDiameter, 1,
                                       Vec3(0, 0, 0.5 * v)) +
                           fiber_entry(Vec3(0, -half, z), Vec3(0, half, z), kDiameter, 1,
                                       Vec3(0, 0, -0.5 * v));
  return run_impact(
      text,
      [](const Simulation& s) { return (s.elements().velocity[1] - s.elements().velocity[0]).z(); },
      [](const Simulation& s) { return s.contacts().active_count() > 0; });
}

// A sphere, a rod standing on its end (vertical) or a rod lying flat, falling on the wall z = 0.
enum class Body { sphere, rod_end_on, rod_flat };

Impact against_wall(Body body, double e, double v, double safety) {
  SceneMaterial m;
  m.time_step_safety = safety;
  const double length = body == Body::sphere ? kDiameter : 4.0 * kDiameter;
  Vec3 start, end;
  if (body == Body::rod_flat) {
    start = Vec3(-0.5 * length, 0, kRadius + kGap);
    end = Vec3(0.5 * length, 0, kRadius + kGap);
  } else {
    start = Vec3(0, 0, kGap);
    end = Vec3(0, 0, kGap + length);
  }
  const std::string text = contact_scene_header(m, settings(e)) + "  walls:\n" +
                           wall_entry(Vec3::Zero(), Vec3::UnitZ()) + "  fibers:\n" +
                           fiber_entry(start, end, kDiameter, 1, Vec3(0, 0, -v));
  return run_impact(
      text, [](const Simulation& s) { return s.elements().velocity[0].z(); },
      [](const Simulation& s) { return s.wall_contacts().active_count() > 0; });
}

}  // namespace

TEST_CASE("explore restitution", "[validation][contact][restitution]") {
  SingleThread one;
  for (double safety : {0.2, 0.05}) {
    for (double e : {0.3, 0.5, 0.9}) {
      for (double v : {0.01, 0.1, 1.0}) {
        const Impact a = spheres(e, v, safety), b = crossed_rods(e, v, safety),
                     c = against_wall(Body::sphere, e, v, safety),
                     d = against_wall(Body::rod_end_on, e, v, safety),
                     f = against_wall(Body::rod_flat, e, v, safety);
        std::printf("s=%.2f e=%.1f v=%5.2f | sph %.6f (%d) | rods %.6f (%d) | wall sph %.6f (%d) | end %.6f (%d) | flat %.6f (%d)\n",
                    safety, e, v, a.restitution, a.contact_steps, b.restitution, b.contact_steps,
                    c.restitution, c.contact_steps, d.restitution, d.contact_steps, f.restitution,
                    f.contact_steps);
      }
    }
  }
}
