// Mass and inertia of capsules and spheres against closed forms.
#include <catch2/catch.hpp>
#include <numbers>

#include "core/capsule.h"

using namespace fiberdem;

TEST_CASE("a zero-length capsule is a solid sphere", "[core][capsule]") {
  const double rho = 1261.0, r = 1.2e-3;
  const CapsuleMass m = capsule_mass(rho, r, 0.0);
  const double mass = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  // Closed forms evaluated in a different order: agreement to a few ulps.
  CHECK(m.mass == Approx(mass).epsilon(1e-14));
  CHECK(m.inertia_axial == Approx(0.4 * mass * r * r).epsilon(1e-14));
  CHECK(m.inertia_transverse == Approx(0.4 * mass * r * r).epsilon(1e-14));
}

TEST_CASE("capsule inertia matches numerical integration over its volume", "[core][capsule]") {
  // Independent check: integrate x^2+y^2 (axial) and y^2+z^2 (transverse) over the capsule
  // by the midpoint rule on slices along the axis. Each slice is a disc of radius rho(z),
  // whose own moments are known exactly, so only the 1-D quadrature error remains:
  // O(h^2) with h = (Lc+2r)/200000, about 1e-10 relative.
  const double rho = 1000.0, r = 1.0e-3, lc = 5.0e-3;
  const int slices = 200000;
  const double z0 = -(0.5 * lc + r), h = (lc + 2 * r) / slices;
  double mass = 0, ia = 0, it = 0;
  for (int k = 0; k < slices; ++k) {
    const double z = z0 + (k + 0.5) * h;
    const double dz = std::abs(z) - 0.5 * lc;
    const double rr = dz <= 0 ? r * r : std::max(0.0, r * r - dz * dz);
    const double dm = rho * std::numbers::pi * rr * h;
    mass += dm;
    ia += 0.5 * dm * rr;
    it += dm * (0.25 * rr + z * z);
  }
  const CapsuleMass m = capsule_mass(rho, r, lc);
  CHECK(m.mass == Approx(mass).epsilon(1e-8));
  CHECK(m.inertia_axial == Approx(ia).epsilon(1e-8));
  CHECK(m.inertia_transverse == Approx(it).epsilon(1e-8));
}

TEST_CASE("fiber solid volume counts each joint sphere once", "[core][capsule]") {
  const double r = 1.2e-3, lc = 2.4 * 2.4e-3;
  const int n = 10;
  // n capsules overlap in n-1 joint spheres.
  const double sphere = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  CHECK(fiber_solid_volume(r, lc, n) ==
        Approx(n * capsule_volume(r, lc) - (n - 1) * sphere).epsilon(1e-13));
}
