// Axial pull Delta L = F a/(EA) and torsion phi = T a/(GJ) of a clamped fiber, static,
// through a scene.
//
// The clamp is the centre of the fixed element 0 and the load acts on the last element, so
// a = (N-1) h spans the N-1 bonds, each k_n = EA/h in series (k_tw = GJ/h): the chain
// reproduces both formulas exactly, at any load, because the total-form springs are linear
// in the stretch along the bond axis and in the twist angle about it (the axis stays the
// fiber axis in both loadings). The tolerance is then the residual motion of the damped run.
//
// Set-up: N = 10, d = 1 mm, L = 41 mm, silicone. Global damping gamma = 2 omega_1 with
// omega_1 = (pi/2)/L sqrt(k/inertia per length) the first axial (torsional) mode of the
// clamped-free rod (of the continuous rod: the chain's is within a few %), duration
// omega_1 t = 30: residual ~ (1 + 30) e^{-30} ~ 1e-12 of the answer if exactly critical.
// Two loads each: a small one (strain 1e-4, twist 0.01 rad) and a large one (strain 5 %,
// twist 1.5 rad over the fiber), to show the linearity of the total form.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

const DiscreteCantilever kRod{10, 0.041, 1e-3, 6.35e6, 0.45, 1261.0};

std::string scene(const Vec3& force, const Vec3& torque, double omega1) {
  SceneMaterial m;
  m.time_step_safety = 0.5;  // statics: the answer does not depend on dt
  return scene_header(m, 30.0 / omega1, 2.0 * omega1) + cantilever_fiber(kRod, force, torque);
}

}  // namespace

TEST_CASE("axial pull: Delta L = F a/(EA)", "[validation][axial]") {
  SingleThread one_thread;
  const double ea = kRod.youngs_modulus * kRod.area();
  const double omega1 =
      0.5 * std::numbers::pi / kRod.vibrating_length() * std::sqrt(ea / kRod.line_density());
  for (const double strain : {1e-4, 0.05}) {
    const double f = strain * ea;
    Simulation sim(parse_experiment(scene(Vec3(f, 0.0, 0.0), Vec3::Zero(), omega1), "axial.yaml"));
    const double l0 = sim.elements().position[9].x() - sim.elements().position[0].x();
    REQUIRE(l0 == Approx(kRod.a()).epsilon(1e-14));
    sim.advance(30.0 / omega1);
    const ElementStore& s = sim.elements();
    const double stretch = (s.position[9] - s.position[0]).norm() - l0;
    const double expected = f * kRod.a() / ea;
    report("axial pull, strain " + label(strain) + ": Delta L / (F a/EA) - 1",
           stretch / expected - 1.0);
    // Residual motion ~1e-10 (measured 7e-11; the damping is only near-critical for the
    // chain's own first mode), so 1e-9: any error in k_n or in l_b would be O(1) or O(h/a).
    CHECK(stretch == Approx(expected).epsilon(1e-9));
    // Each bond carries the load: axial force F in all of them.
    for (std::size_t b = 0; b < 9; ++b)
      CHECK(sim.bonds().axial_force[b] == Approx(f).epsilon(1e-9));
    // Nothing bends or twists: the other coordinates stay on the axis to round-off.
    CHECK(std::abs(s.position[9].y()) < 1e-15);
    CHECK(std::abs(s.position[9].z()) < 1e-15);
  }
}

TEST_CASE("torsion: phi = T a/(GJ)", "[validation][torsion]") {
  SingleThread one_thread;
  const double gj = kRod.shear_modulus() * kRod.polar_moment();
  const double axial_inertia_per_length = kRod.element().inertia_axial / kRod.h();
  const double omega1 =
      0.5 * std::numbers::pi / kRod.vibrating_length() * std::sqrt(gj / axial_inertia_per_length);
  for (const double twist : {0.01, 1.5}) {
    const double t = twist * gj / kRod.a();
    Simulation sim(
        parse_experiment(scene(Vec3::Zero(), Vec3(t, 0.0, 0.0), omega1), "torsion.yaml"));
    sim.advance(30.0 / omega1);
    const ElementStore& s = sim.elements();
    // Rotation of the last element relative to the clamp, in the lab frame (axis +x).
    const Vec3 phi = rotation_vector(s.orientation[9] * s.orientation[0].conjugate());
    report("torsion, " + label(twist) + " rad: phi / (T a/GJ) - 1", phi.x() / twist - 1.0);
    // Residual motion ~1e-10 (measured 3e-11), so 1e-9.
    CHECK(phi.x() == Approx(twist).epsilon(1e-9));
    // A pure twist: no bending component, no motion of the centres (round-off).
    CHECK(std::hypot(phi.y(), phi.z()) < 1e-12);
    CHECK((s.position[9] - Vec3(kRod.radius() + 9.5 * kRod.h(), 0.0, 0.0)).norm() < 1e-15);
    // Twist accumulates linearly along the fiber: element k has turned by k/9 of it.
    for (int k = 1; k < 9; ++k) {
      const Vec3 pk = rotation_vector(s.orientation[k] * s.orientation[0].conjugate());
      CHECK(pk.x() == Approx(twist * k / 9.0).epsilon(1e-9));
    }
  }
}
