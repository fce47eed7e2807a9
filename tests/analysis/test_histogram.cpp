// PDFs on linear and logarithmic bins: exact counts on hand-made samples, normalisation,
// and the density of known distributions.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "analysis/histogram.h"

using namespace fiberdem::analysis;

TEST_CASE("linear histogram counts and normalises", "[analysis][histogram]") {
  const Histogram h = linear_histogram({0.0, 0.1, 0.5, 0.99, 1.0, 2.0, -1.0}, 2, 0.0, 1.0);
  REQUIRE(h.edges.size() == 3);
  CHECK(h.counts == std::vector<double>{2, 3});  // 1.0 is in the last bin; 2 and -1 outside
  CHECK(h.outside == 2);
  CHECK(h.samples == 7);
  CHECK(h.density[0] == Approx(2.0 / (7 * 0.5)));
  CHECK(h.centres() == std::vector<double>{0.25, 0.75});
  // Automatic range: min..max of the samples, every sample inside.
  const Histogram a = linear_histogram({-3.0, 1.0, 5.0}, 4);
  CHECK(a.edges.front() == -3.0);
  CHECK(a.edges.back() == 5.0);
  CHECK(a.outside == 0);
  double total = 0;
  for (std::size_t k = 0; k < a.density.size(); ++k)
    total += a.density[k] * (a.edges[k + 1] - a.edges[k]);
  CHECK(total == Approx(1.0));
  CHECK_THROWS_AS(linear_histogram({1.0}, 0), std::invalid_argument);
  CHECK(linear_histogram({2.0, 2.0}, 3).outside == 0);  // all equal: a unit-wide range
}

TEST_CASE("log histogram of log-uniform samples is flat in counts, 1/x in density",
          "[analysis][histogram]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, std::log(1000.0));
  std::vector<double> x;
  const int n = 60000;
  for (int i = 0; i < n; ++i)
    x.push_back(std::exp(u(rng)));
  x.push_back(-1.0);  // non-positive: outside
  x.push_back(0.0);
  const Histogram h = log_histogram(x, 6, 1.0, 1000.0);
  CHECK(h.outside == 2);
  CHECK(h.edges[2] == Approx(10.0));  // two bins per decade
  const auto centres = h.centres(true);
  for (std::size_t k = 0; k < 6; ++k) {
    // 10^4 expected per bin, Poisson scatter 1 %: 5 % is 5 sigma.
    CHECK(h.counts[k] == Approx(n / 6.0).epsilon(0.05));
    // p(x) = 1/(x ln 1000); the density at the geometric centre within the same 5 % plus
    // the bin-averaging error of 1/x over a factor-sqrt(10) bin (~3 %).
    CHECK(h.density[k] == Approx(1.0 / (centres[k] * std::log(1000.0))).epsilon(0.08));
  }
  const Histogram a = log_histogram({0.5, 3.0, 8.0, -3.0}, 2);
  CHECK(a.edges.front() == 0.5);
  CHECK(a.edges.back() == 8.0);
  CHECK(a.counts == std::vector<double>{1, 2});  // edges 0.5, 2, 8
  CHECK_THROWS_AS(log_histogram({1.0}, 3, -1.0, 1.0), std::invalid_argument);
}
