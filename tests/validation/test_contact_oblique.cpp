// Oblique impact of a sphere on a wall: gross sliding and sticking.
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/laws/tsuji_damping.h"
#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

constexpr double kDiameter = 1e-3;
constexpr double kRadius = 0.5 * kDiameter;
constexpr double kGap = 1e-3 * kDiameter;

struct Outcome {
  Vec3 velocity, angular_velocity;
  double max_overlap;
  int contact_steps;
  double time_step;
};

Outcome oblique_impact(double e, double mu, double v_t, double v_n, double safety) {
  SceneMaterial m;
  m.time_step_safety = safety;
  ContactSceneSettings c;
  c.restitution = e;
  c.wall_friction = mu;
  const Vec3 centre(0, 0, kRadius + kGap), half(0.5 * kDiameter, 0, 0);
  const std::string text = contact_scene_header(m, c) + "  walls:\n" +
                           wall_entry(Vec3::Zero(), Vec3::UnitZ()) + "  fibers:\n" +
                           fiber_entry(centre - half, centre + half, kDiameter, 1, Vec3(v_t, 0, -v_n));
  Simulation sim(parse_experiment(text, "oblique.yaml"));
  int on = 0;
  double max_overlap = 0.0;
  for (int k = 0; k < 1000000; ++k) {
    sim.step();
    if (sim.wall_contacts().active_count() > 0) {
      ++on;
      max_overlap = std::max(max_overlap, kRadius - sim.elements().position[0].z());
    } else if (on > 0) {
      break;
    }
  }
  REQUIRE(on > 0);
  return {sim.elements().velocity[0], sim.elements().angular_velocity[0], max_overlap, on,
          sim.time_step()};
}

}  // namespace

TEST_CASE("explore oblique", "[validation][contact][oblique]") {
  SingleThread one;
  for (double safety : {0.2, 0.05}) {
    for (double vn : {0.01, 0.1, 1.0}) {
      const Outcome o = oblique_impact(0.5, 0.1, 10 * vn, vn, safety);
      const double dvt = 10 * vn - o.velocity.x(), dvn = o.velocity.z() + vn;
      std::printf("slide s=%.2f vn=%g: dvt/(mu dvn)-1 = %.3e, e=%.6f, w r/(2.5 dvt)-1 = %.3e, dmax/r=%.3e, steps %d, v=%s w=%s\n",
                  safety, vn, dvt / (0.1 * dvn) - 1, dvn / vn - 1, o.angular_velocity.y() * kRadius / (2.5 * dvt) - 1,
                  o.max_overlap / kRadius, o.contact_steps, yaml(o.velocity).c_str(), yaml(o.angular_velocity).c_str());
    }
    for (double vn : {0.01, 0.1, 1.0}) {
      const Outcome o = oblique_impact(0.5, 1.0, 0.1 * vn, vn, safety);
      const double v0 = 0.1 * vn;
      const double c = o.velocity.x() - o.angular_velocity.y() * kRadius;
      std::printf("stick s=%.2f vn=%g: v'/v0 = %.6f, c'/v0 = %.6f, (I w + m r v')/(m r v0) - 1 = %.3e\n", safety, vn,
                  o.velocity.x() / v0, c / v0, (0.4 * o.angular_velocity.y() * kRadius + o.velocity.x()) / v0 - 1);
    }
  }
}
