// beta_b, the rate of the exponential tail above the mean tensile force, recovered from
// synthetic exponential samples within its standard error.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "analysis/exponential_tail.h"

using namespace fiberdem::analysis;

namespace {

// Bond forces like the paper's Fig 4: tensile ones exponential with rate beta, compressive
// ones (negative) from a different law that must not matter.
std::vector<double> bond_like_samples(double beta, std::size_t tensile, std::size_t compressive,
                                      std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::exponential_distribution<double> tension(beta);
  std::normal_distribution<double> compression(-2.0 / beta, 1.0 / beta);
  std::vector<double> x;
  for (std::size_t i = 0; i < tensile; ++i)
    x.push_back(tension(rng));
  for (std::size_t i = 0; i < compressive; ++i)
    x.push_back(-std::abs(compression(rng)));
  return x;
}

}  // namespace

TEST_CASE("beta_b recovers the rate of exponential tensile forces", "[analysis][beta_b]") {
  // f_b/(E_b A) of order 1e-3 in the paper's Fig 4: rates of a few hundred.
  for (double beta : {150.0, 400.0, 1200.0}) {
    const auto x = bond_like_samples(beta, 20000, 15000, static_cast<std::uint64_t>(beta));
    const ExponentialTail t = fit_tail_above_positive_mean(x);
    INFO("beta " << beta << " fitted " << t.beta << " +- " << t.beta_stderr << ", n " << t.tail);
    REQUIRE(t.valid);
    CHECK(t.positive == 20000);
    // The threshold is the sample mean of the tensile forces, 1/beta within 1/sqrt(20000).
    CHECK(t.threshold == Approx(1.0 / beta).epsilon(4.0 / std::sqrt(20000.0)));
    // Memoryless: the excess above the mean is again Exp(beta), and about e^-1 of the
    // samples lie above it.
    CHECK(t.tail == Approx(20000 * std::exp(-1.0)).epsilon(0.05));
    // The estimate is normal about beta with the reported standard error beta/sqrt(n)
    // (~1.2 % here): 4 standard errors.
    CHECK(std::abs(t.beta - beta) < 4 * t.beta_stderr);
    CHECK(t.beta_stderr == Approx(t.beta / std::sqrt(static_cast<double>(t.tail))));
  }
}

TEST_CASE("beta_b standard error matches the spread over independent samples",
          "[analysis][beta_b]") {
  // 400 packings of 272 tensile bonds (~100 in the tail each): the z-scores
  // (beta_hat - beta)/stderr have standard deviation 1 up to the estimator's skew at
  // n ~ 100 (a few %), and the sample standard deviation of 400 of them scatters by
  // 1/sqrt(800) = 3.5 %: 0.8 .. 1.2 is beyond 5 sigma of that scatter.
  const double beta = 500.0;
  double sum = 0, sum2 = 0;
  const int runs = 400;
  for (int r = 0; r < runs; ++r) {
    const ExponentialTail t =
        fit_tail_above_positive_mean(bond_like_samples(beta, 272, 100, 1000 + r));
    REQUIRE(t.valid);
    const double z = (t.beta - beta) / t.beta_stderr;
    sum += z;
    sum2 += z * z;
  }
  const double mean = sum / runs, sd = std::sqrt(sum2 / runs - mean * mean);
  CHECK(sd > 0.8);
  CHECK(sd < 1.2);
  // The MLE's bias beta/(n - 1) is 1 % = 0.1 standard errors for n ~ 100; the mean z over 400
  // runs scatters by 0.05: |mean| < 0.35 holds with margin.
  CHECK(std::abs(mean) < 0.35);
}

TEST_CASE("exponential tail above a given threshold; too few samples", "[analysis][beta_b]") {
  // Excesses 1, 2, 3, 4 over threshold 10 plus values below: beta = 4 / 10 exactly.
  std::vector<double> x = {11, 12, 13, 14, 5, 9, 10};
  const ExponentialTail t = fit_exponential_tail(x, 10.0, 4);
  REQUIRE(t.valid);
  CHECK(t.tail == 4);
  CHECK(t.beta == Approx(0.4));
  CHECK(t.beta_stderr == Approx(0.2));
  CHECK_FALSE(fit_exponential_tail(x, 10.0, 5).valid);            // fewer than min_tail
  CHECK_FALSE(fit_tail_above_positive_mean({-1.0, -2.0}).valid);  // no tensile forces
  CHECK_FALSE(fit_tail_above_positive_mean({}).valid);
}
