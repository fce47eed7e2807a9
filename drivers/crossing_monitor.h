// Evidence that no fiber passes through another (docs/physics.md, "Energy balance and
// interpenetration"), taken at the samples of a run.
//
// Two axis segments can only pass through each other if the overlap of their capsules
// reaches r_i + r_j on the way, so the largest overlap over the diameter bounds how close
// any pair came to crossing. A crossing itself shows as a flip of the side on which one
// axis passes the other: for a touching pair whose closest axis points are both inside
// their segments, the side is the sign of n . (a_i x a_j) (n the contact normal from i to
// j, a the element axes, i the element of lower stable id). Between two samples an element
// moves a small fraction of a diameter, so a pair that passes through is touching at both
// samples around the event, and the flip is seen. Pairs near parallel (crossing sine below
// kMinCrossingSine at either sample) are not compared: their side is ill defined, and an
// axis turning through parallel flips it without any crossing.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "drivers/simulation.h"

namespace fiberdem {

class CrossingMonitor {
 public:
  static constexpr double kMinCrossingSine = 0.1;

  /// The side of one touching pair at a sample.
  struct Side {
    std::int64_t i, j;  ///< stable ids, i < j
    std::int8_t sign;   ///< +1 or -1
    bool operator<(const Side& o) const { return i != o.i ? i < o.i : j < o.j; }
  };
  /// Everything a restart needs to continue the count (a checkpoint keeps it).
  struct State {
    std::vector<Side> sides;  ///< sorted by key, from the last sample
    double max_overlap_ratio = 0.0;
    std::uint64_t flips = 0;
  };

  CrossingMonitor() = default;
  explicit CrossingMonitor(State s) : state_(std::move(s)) {}

  /// Examines the touching element pairs now; call at every sample, in order.
  void sample(const Simulation& sim);

  /// Largest overlap of any element pair at the last sample, over the smaller diameter.
  double overlap_ratio() const { return overlap_ratio_; }
  /// Largest overlap ratio over all samples so far.
  double max_overlap_ratio() const { return state_.max_overlap_ratio; }
  /// Pairs whose side flipped between consecutive samples, all samples so far.
  std::uint64_t flips() const { return state_.flips; }
  const State& state() const { return state_; }

 private:
  State state_;
  double overlap_ratio_ = 0.0;
};

}  // namespace fiberdem
