// The elliptical-contact factor of Hertz's solution, against independent values.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "contact/laws/elliptic_hertz.h"

using namespace fiberdem;

TEST_CASE("elliptic_hertz: elliptical Hertz factor matches reference values",
          "[contact][elliptic_hertz]") {
  // Reference: the same relations solved with 30-digit arithmetic (mpmath ellipk/ellipe,
  // bisection for the eccentricity). The direct evaluation uses the AGM and a bisection
  // in ln k stopped at 1e-15: agreement to ~1e-13 is expected, 1e-12 is asserted.
  CHECK(elliptic_hertz_factor_direct(1.0) == 1.0);
  CHECK(elliptic_hertz_factor_direct(2.0) == Approx(1.00999329567846).epsilon(1e-12));
  CHECK(elliptic_hertz_factor_direct(10.0) == Approx(1.10904025165614).epsilon(1e-12));
  CHECK(elliptic_hertz_factor_direct(100.0) == Approx(1.43505684259965).epsilon(1e-12));
  CHECK(elliptic_hertz_factor_direct(1e4) == Approx(2.98616209117253).epsilon(1e-12));
  CHECK(elliptic_hertz_factor_direct(1e8) == Approx(18.0311862602283).epsilon(1e-12));
}

TEST_CASE("elliptic_hertz: the tabulated factor follows the direct one",
          "[contact][elliptic_hertz]") {
  // Cubic interpolation of ln c on a grid of 1/8 in ln q: error ~h^3 |(ln c)'''|, measured
  // 2.4e-7 at worst; 3e-7 is the documented bound. Sample off the nodes.
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double q = std::exp(64.0 * (i + 0.37) / 2000.0);
    worst =
        std::max(worst, std::abs(elliptic_hertz_factor(q) / elliptic_hertz_factor_direct(q) - 1.0));
  }
  WARN("elliptical Hertz table: largest relative error " << worst);
  CHECK(worst < 3e-7);
  CHECK(elliptic_hertz_factor(1.0) == 1.0);  // the circular contact is exactly Hertz's
  // Continuous and non-decreasing up to the end of the table and held beyond it.
  double previous = 1.0;
  for (int i = 0; i <= 700; ++i) {
    const double c = elliptic_hertz_factor(std::exp(0.1 * i));
    CHECK(c >= previous * (1.0 - 1e-12));
    previous = c;
  }
}
