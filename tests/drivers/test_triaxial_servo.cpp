// The servo walls in a real (small, fast) triaxial test: the top wall at p when preparation
// ends, every lateral wall at p on average during compression, without oscillation.
// 60 rubber fibers of aspect ratio 4 in two elements (bonds, so the joints and the bond time
// step of the real runs are there), 10 kPa, compressed at 1/s to 4 % strain: ~4 s CPU in
// Release.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "drivers/run_options.h"
#include "drivers/triaxial_experiment.h"
#include "io/config_parser.h"
#include "io/h5_file.h"
#include "tests/test_support.h"

using namespace fiberdem;

namespace {

const char* kSmall = R"(
name: servo
experiment: triaxial
seed: 3
contact: {friction: 0.5}
fibers: {diameter: 2.4e-3, aspect_ratio: 4, elements_per_fiber: 2, count: 60}
triaxial:
  confining_pressure: 1.0e4
  initial_solid_fraction: 0.2
  compression_strain_rate: 1.0
  final_strain: 0.04
  preparation_damping: 20.0
output: {sample_strain: 0.0005, snapshot_strain: 0}
)";

struct WallSeries {
  std::vector<double> stress;  // samples x 6, BoxWall order
  std::size_t samples = 0;
  double at(std::size_t k, int w) const { return stress[6 * k + static_cast<std::size_t>(w)]; }
};

WallSeries run_small(const std::vector<std::string>& overrides, const test::TempDir& dir) {
  ExperimentConfig c = parse_experiment(kSmall, "servo.yaml", overrides);
  c.output.directory = dir.path().string();
  RunOptions options;
  options.quiet = true;
  options.threads = 1;
  const RunSummary s = run_triaxial_experiment(c, options);
  const h5::File f = h5::File::open_read(s.result_path);
  WallSeries out;
  h5::Dims dims;
  out.stress = f.read_doubles("/timeseries/wall_stress", &dims);
  out.samples = dims.at(0);
  return out;
}

}  // namespace

TEST_CASE("triaxial servo: walls hold the confining pressure in a real packing",
          "[drivers][triaxial][servo]") {
  const double p = 1e4;
  test::TempDir dir;
  const WallSeries run = run_small({}, dir);
  REQUIRE(run.samples > 50);

  // Preparation ended with every servo wall within preparation_tolerance (2 %) of p for
  // 1000 steps; the first sample is that state.
  CHECK(std::abs(run.at(0, 1) - p) / p < 0.02);

  // Compression: each lateral wall's time-averaged stress within 2 % of p (the issue's
  // criterion). Measured 0.03-0.07 %, sample standard deviations 0.07-0.3 % of p; the
  // proportional-only servo of before was 6-11 % off at the smoke test's rate.
  for (int w = 2; w < 6; ++w) {
    INFO("lateral wall " << w);
    double mean = 0.0, square = 0.0;
    for (std::size_t k = 0; k < run.samples; ++k) {
      mean += run.at(k, w);
      square += run.at(k, w) * run.at(k, w);
    }
    mean /= static_cast<double>(run.samples);
    const double sd =
        std::sqrt(std::max(0.0, square / static_cast<double>(run.samples) - mean * mean));
    CHECK(std::abs(mean - p) / p < 0.02);
    // No oscillation: a chattering wall swings by several % of p (the old gain 0.5: 4-5 %
    // stuck at the speed cap); 2 % is 10x what the servo shows here.
    CHECK(sd / p < 0.02);
  }
  // The top wall is driven, not servoed, in compression: its stress rises above p.
  CHECK(run.at(run.samples - 1, 1) > 1.2 * p);
}
