// `check` warns about experiments that are valid but almost surely not meant: an estimated
// run time over a day, a geometry a thousand times the longest fiber.
#include <catch2/catch.hpp>

#include "drivers/check_experiment.h"
#include "io/config_parser.h"

using namespace fiberdem;
using Catch::Matchers::Contains;

TEST_CASE("check_warnings: a run over a day, a box far larger than the fibers", "[check]") {
  CheckReport r;
  r.longest_fiber = 0.06;
  r.box_size = Vec3(0.06, 0.01, 0.01);
  r.estimated_wall_seconds = 3600.0;
  CHECK(check_warnings(r).empty());
  r.estimated_wall_seconds = 1.01 * kAbsurdRunSeconds;
  REQUIRE(check_warnings(r).size() == 1);
  CHECK_THAT(check_warnings(r)[0], Contains("over a day"));
  r.estimated_wall_seconds = 0.0;
  r.box_size.y() = 1.01 * kAbsurdGeometryRatio * r.longest_fiber;
  REQUIRE(check_warnings(r).size() == 1);
  CHECK_THAT(check_warnings(r)[0], Contains("times the longest fiber"));
  r.box_size.y() = 0.99 * kAbsurdGeometryRatio * r.longest_fiber;
  CHECK(check_warnings(r).empty());
}

TEST_CASE("check warns about a scene whose fibers are kilometres apart", "[check]") {
  const ExperimentConfig c = parse_experiment(R"(experiment: scene
duration: 0.001
scene:
  fibers:
    - {start: [0, 0, 0], end: [0.024, 0, 0], diameter: 2.4e-3, elements: 2}
    - {start: [100, 0, 0], end: [100.024, 0, 0], diameter: 2.4e-3, elements: 2}
)",
                                              "far.yaml");
  const CheckReport r = check_experiment(c, {.calibrate = false});
  CHECK(r.longest_fiber == Approx(0.024).epsilon(1e-12));  // the tip-to-tip length
  REQUIRE(r.warnings.size() == 1);
  CHECK_THAT(format_check_report(c, r), Contains("warning: the 100 m box"));
}
