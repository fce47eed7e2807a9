#include "analysis/histogram.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fiberdem::analysis {

namespace {

// Fills counts and density from edges; `to_axis` maps a sample to the axis the edges are
// equally spaced on (identity or ln), so the bin index is one division, not a search.
template <class Map>
Histogram fill(const std::vector<double>& samples, std::vector<double> edges, Map to_axis,
               bool positive_only) {
  Histogram h;
  h.edges = std::move(edges);
  const std::size_t bins = h.edges.size() - 1;
  h.counts.assign(bins, 0.0);
  h.samples = samples.size();
  const double a = to_axis(h.edges.front()), b = to_axis(h.edges.back());
  for (double x : samples) {
    if ((positive_only && !(x > 0.0)) || !(x >= h.edges.front() && x <= h.edges.back())) {
      ++h.outside;
      continue;
    }
    const double t = b > a ? (to_axis(x) - a) / (b - a) : 0.0;
    const auto k =
        std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, t * static_cast<double>(bins))));
    h.counts[k] += 1.0;
  }
  h.density.assign(bins, 0.0);
  for (std::size_t k = 0; k < bins; ++k) {
    const double width = h.edges[k + 1] - h.edges[k];
    if (h.samples > 0 && width > 0.0)
      h.density[k] = h.counts[k] / (static_cast<double>(h.samples) * width);
  }
  return h;
}

}  // namespace

std::vector<double> Histogram::centres(bool geometric) const {
  std::vector<double> c;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k)
    c.push_back(geometric ? std::sqrt(edges[k] * edges[k + 1]) : 0.5 * (edges[k] + edges[k + 1]));
  return c;
}

Histogram linear_histogram(const std::vector<double>& samples, std::size_t bins, double lo,
                           double hi) {
  if (bins == 0) throw std::invalid_argument("linear_histogram: bins must be >= 1");
  if (lo == 0.0 && hi == 0.0 && !samples.empty()) {
    const auto [mn, mx] = std::minmax_element(samples.begin(), samples.end());
    lo = *mn;
    hi = *mx;
    // All samples equal: one bin of unit width around them, so the density is finite.
    if (hi == lo) {
      lo -= 0.5;
      hi += 0.5;
    }
  }
  if (!(hi >= lo) || !std::isfinite(lo) || !std::isfinite(hi))
    throw std::invalid_argument("linear_histogram: need finite lo <= hi");
  std::vector<double> edges(bins + 1);
  for (std::size_t k = 0; k <= bins; ++k)
    edges[k] = lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(bins);
  edges.back() = hi;  // exactly, so the largest sample is inside
  return fill(
      samples, std::move(edges), [](double x) { return x; }, false);
}

Histogram log_histogram(const std::vector<double>& samples, std::size_t bins, double lo,
                        double hi) {
  if (bins == 0) throw std::invalid_argument("log_histogram: bins must be >= 1");
  if (lo == 0.0 && hi == 0.0) {
    lo = std::numeric_limits<double>::infinity();
    hi = 0.0;
    for (double x : samples)
      if (x > 0.0 && std::isfinite(x)) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    if (!std::isfinite(lo)) {  // no positive sample: an empty histogram over one decade
      lo = 1.0;
      hi = 10.0;
    } else if (hi == lo) {  // all equal: one bin a factor e wide around them
      lo /= std::sqrt(std::exp(1.0));
      hi *= std::sqrt(std::exp(1.0));
    }
  }
  if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(hi))
    throw std::invalid_argument("log_histogram: need 0 < lo < hi");
  std::vector<double> edges(bins + 1);
  const double ratio = std::log(hi / lo);
  for (std::size_t k = 0; k <= bins; ++k)
    edges[k] = lo * std::exp(ratio * static_cast<double>(k) / static_cast<double>(bins));
  edges.back() = hi;  // exactly, so the largest sample is inside
  return fill(
      samples, std::move(edges), [](double x) { return std::log(x); }, true);
}

}  // namespace fiberdem::analysis
