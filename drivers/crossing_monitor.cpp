#include "drivers/crossing_monitor.h"

#include <algorithm>
#include <cmath>

namespace fiberdem {

void CrossingMonitor::sample(const Simulation& sim) {
  const ElementStore& s = sim.elements();
  const NeighborList& list = sim.neighbors();
  const ContactPass& pass = sim.contacts();
  std::vector<Side> now;
  overlap_ratio_ = 0.0;
  for (const PairResult& r : pass.touching()) {
    const ContactGeometry g = pass.slot_geometry(s, list, r.slot);
    if (!g.touching) continue;
    const std::size_t a = list.pairs()[r.slot].i, b = list.pairs()[r.slot].j;
    const double d = 2.0 * std::min(s.radius[a], s.radius[b]);
    overlap_ratio_ = std::max(overlap_ratio_, g.overlap / d);
    if (r.clamped != 0 || std::abs(g.crossing_sine) < kMinCrossingSine) continue;
    // slot_geometry's body i is the element of lower stable id.
    const bool a_first = s.id[a] < s.id[b];
    const std::size_t i = a_first ? a : b, j = a_first ? b : a;
    const Vec3 across = s.axis[i].cross(s.axis[j]);
    const std::int8_t sign = g.normal.dot(across) >= 0.0 ? 1 : -1;
    now.push_back({s.id[i], s.id[j], sign});
  }
  std::sort(now.begin(), now.end());
  // Both lists sorted by key: one merge finds the pairs seen at both samples.
  const std::vector<Side>& before = state_.sides;
  auto old = before.begin();
  for (const Side& side : now) {
    while (old != before.end() && *old < side)
      ++old;
    if (old != before.end() && old->i == side.i && old->j == side.j && old->sign != side.sign)
      ++state_.flips;
  }
  state_.sides.swap(now);
  state_.max_overlap_ratio = std::max(state_.max_overlap_ratio, overlap_ratio_);
}

}  // namespace fiberdem
