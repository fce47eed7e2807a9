// The run-time estimate of `check`: the preparation model (closing at the servo cap,
// exponential settling, the held checks), the measured prepared state by aspect ratio, the
// wall time of a sweep's cases run `jobs` at a time, and what `check` prints for a sweep.
#include <catch2/catch.hpp>

#include <cmath>

#include "drivers/check_experiment.h"
#include "drivers/sweep_command.h"
#include "drivers/triaxial_experiment.h"
#include "io/config_parser.h"
#include "tests/test_support.h"

using namespace fiberdem;
using namespace fiberdem::test;
using Catch::Matchers::Contains;

TEST_CASE("the preparation estimate: closing at the cap, settling under damping, held checks",
          "[check]") {
  const ExperimentConfig c = load_experiment(FIBERDEM_SOURCE_DIR "/configs/paper_fig1_ar25.yaml");
  const double dt = 1.8e-5, side = 0.1226, cap = side, phi_p = 0.362;
  const PreparationEstimate e = estimate_preparation(c, dt, side, cap, phi_p);
  // The walls at the cap for close_time leave the volume of the prepared fraction: the
  // lateral sides close from both ends, the height from the top.
  const double tau = e.close_time * cap / side;
  CHECK((1 - 2 * tau) * (1 - 2 * tau) * (1 - tau) ==
        Approx(c.triaxial.initial_solid_fraction / phi_p).epsilon(1e-9));
  // The rms speed decays from the cap to the rest criterion at twice the preparation
  // damping (the contacts dissipate as much).
  const double rest =
      c.triaxial.preparation_speed_ratio * c.triaxial.compression_strain_rate * (1 - tau) * side;
  CHECK(e.settle_time * 2 * c.triaxial.preparation_damping == Approx(std::log(cap / rest)));
  const PreparationCriteria criteria = preparation_criteria(c.triaxial, dt);
  CHECK(e.hold_time == Approx(criteria.hold_checks * criteria.check_every * dt));
  CHECK(e.steps == steps_for(e.close_time + e.settle_time + e.hold_time, dt));
  // Bounded by preparation_max_time: a very slow servo cap runs into it.
  CHECK(estimate_preparation(c, dt, side, 1e-4 * cap, phi_p).steps == criteria.max_steps);
  // A slower compression asks for a lower rest speed: longer settling.
  ExperimentConfig slow = c;
  slow.triaxial.compression_strain_rate = 0.1;
  CHECK(estimate_preparation(slow, dt, side, cap, phi_p).settle_time > e.settle_time);
}

TEST_CASE("the expected prepared state follows the measured runs and is held outside them",
          "[check]") {
  const auto [phi2, z2] = expected_prepared_state(2);
  const auto [phi25, z25] = expected_prepared_state(25);
  const auto [phi16, z16] = expected_prepared_state(16);
  CHECK(phi2 > phi16);
  CHECK(phi16 > phi25);
  CHECK(z16 < z2);
  CHECK(expected_prepared_state(1).first == phi2);
  CHECK(expected_prepared_state(100).first == phi25);
  CHECK(expected_prepared_state(100).second == z25);
}

TEST_CASE("a sweep's wall time: each case goes to the slot that frees first", "[check]") {
  CHECK(sweep_wall_seconds({3, 3, 3, 3}, 1) == 12);
  CHECK(sweep_wall_seconds({3, 3, 3, 3}, 2) == 6);
  CHECK(sweep_wall_seconds({5, 1, 1, 1}, 2) == 5);
  CHECK(sweep_wall_seconds({1, 1, 5}, 2) == 6);
  CHECK(sweep_wall_seconds({}, 4) == 0);
}

TEST_CASE("the triaxial estimate has a preparation and a compression part", "[check]") {
  const ExperimentConfig c = load_experiment(FIBERDEM_SOURCE_DIR "/configs/smoke.yaml");
  const CheckReport r = check_experiment(c, {.calibrate = true, .threads = 1});
  CHECK(r.threads == 1);
  CHECK(r.seconds_per_element_step > 0);
  CHECK(r.compression_seconds_per_element_step > r.seconds_per_element_step);
  CHECK(r.preparation.steps > 0);
  CHECK(r.estimated_preparation_seconds > 0);
  CHECK(r.estimated_compression_seconds > 0);
  CHECK(r.estimated_wall_seconds ==
        Approx(r.estimated_preparation_seconds + r.estimated_compression_seconds));
  const std::string text = format_check_report(c, r);
  CHECK_THAT(text, Contains("preparation steps"));
  CHECK_THAT(text, Contains("expected prepared"));
  CHECK_THAT(text, Contains("trial of 400 preparation steps on the generated packing"));
}

TEST_CASE("check on a sweep file prints each case's estimate and the totals", "[cli]") {
  TempDir tmp;
  const std::string base = text_of(FIBERDEM_SOURCE_DIR "/configs/smoke.yaml");
  tmp.write("base.yaml", base);
  const std::string sweep = tmp.write("sweep.yaml", R"(base: base.yaml
name: plan
replicas: 2
vary:
  contact.friction: [0.2, 1.4]
)");
  const auto r = run_fiberdem("check '" + sweep + "' --jobs 2 --threads 1");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("4 cases"));
  CHECK_THAT(r.output, Contains("plan_friction-0.2_seed-1"));
  CHECK_THAT(r.output, Contains("(preparation "));
  CHECK_THAT(r.output, Contains("total CPU time"));
  CHECK_THAT(r.output, Contains("(4 cases x 1 thread, on free cores)"));
  CHECK_THAT(r.output, Contains("at --jobs 2 --threads 1"));
  // A case over a day is warned about by name (check_warnings, as for one config).
  const std::string slow = tmp.write("slow.yaml", R"(base: base.yaml
name: slow
vary:
  triaxial.compression_strain_rate: [2.0, 1e-5]
)");
  const auto w = run_fiberdem("check '" + slow + "' --threads 1");
  INFO(w.output);
  REQUIRE(w.exit_code == 0);
  CHECK_THAT(w.output, Contains("warning: slow_compression_strain_rate-1e-5_seed-1: the "
                                "estimated run time"));
  CHECK_THAT(w.output, !Contains("warning: slow_compression_strain_rate-2.0"));
}
