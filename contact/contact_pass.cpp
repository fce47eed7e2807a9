#include "contact/contact_pass.h"

#include <numeric>
#include "core/headroom.h"
#include "core/memory_bytes.h"
#include "core/parallel.h"

namespace fiberdem {

void ContactPass::save_history(const ElementStore& s, const NeighborList& list) {
  history_.save(list, s);
  joints_.save(s);
}

void ContactPass::on_rebuild(const ElementStore& s, const NeighborList& list) {
  history_.remap(list, s);
  joints_.on_rebuild(s, list);
  const std::size_t n = list.pairs().size();
  for (auto* v : {&swapped_, &active_, &clamped_})
    reserve_with_headroom(*v, n);
  reserve_with_headroom(normal_force_, n);
  reserve_with_headroom(force_first_, n);
  reserve_with_headroom(point_, n);
  swapped_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    swapped_[k] = s.id[list.pairs()[k].i] > s.id[list.pairs()[k].j] ? 1 : 0;
  active_.assign(n, 0);
  normal_force_.assign(n, 0.0);
  force_first_.assign(n, Vec3::Zero());
  point_.assign(n, Vec3::Zero());
  clamped_.assign(n, 0);
  axis_.resize(s.size());
  contacts_per_element_.assign(s.size(), 0);
}

void ContactPass::find_active(const ElementStore& s, const NeighborList& list) {
  const auto& pairs = list.pairs();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(pairs.size());
  const auto& touching = history_.touching;
  if (s.fiber_count() == s.size()) {
    // No element has a bonded neighbour (spheres, single-element rods): no joints, every
    // touching pair is reported.
#pragma omp parallel for schedule(static) if (parallel_worth(n))
    for (std::ptrdiff_t k = 0; k < n; ++k)
      active_[k] = touching[k];
    return;
  }
  // Whether element e (side `side` of slot m) has its closest point at its joint in dir.
  auto at_joint = [&](std::uint32_t m, int side, std::size_t e, int dir) {
    const int end = dir > 0 ? 1 : 0;
    return (clamped_[m] & clamped_bit(side, end)) != 0 &&
           (dir > 0 ? bonded_above(s, e) : bonded_below(s, e));
  };
  auto side_of = [&](std::uint32_t m, std::size_t e) { return pairs[m].i == e ? 0 : 1; };
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    bool duplicate = false;
    if (touching[k]) {
      const std::size_t elems[2] = {pairs[k].i, pairs[k].j};
      for (int side = 0; side < 2 && !duplicate; ++side) {
        const std::size_t e = elems[side];
        for (int d = 0; d < 2 && !duplicate; ++d) {
          const int dir = d == 0 ? -1 : 1;
          if (!at_joint(static_cast<std::uint32_t>(k), side, e, dir)) continue;
          const std::uint32_t m = joint_neighbor_slot(s, list, e, dir, elems[1 - side]);
          if (m == kNoSlot || !touching[m]) continue;
          const std::size_t f = dir > 0 ? e + 1 : e - 1;
          const bool neighbour_at_joint = at_joint(m, side_of(m, f), f, -dir);
          // Neighbour inside its element: it owns the contact. Both at the joint: the
          // lower element keeps it, so k is dropped when the neighbour is the lower one.
          duplicate = !neighbour_at_joint || dir < 0;
        }
      }
    }
    active_[k] = touching[k] && !duplicate ? 1 : 0;
  }
}

void ContactPass::gather(ElementStore& s, const NeighborList& list) {
  const auto& pairs = list.pairs();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t e = 0; e < n; ++e) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    std::uint32_t count = 0;
    for (std::size_t k = list.slot_begin(e); k < list.slot_begin(e + 1); ++k) {
      const std::uint32_t slot = list.slots()[k];
      if (!history_.touching[slot]) continue;
      count += active_[slot];
      const Vec3 lever = point_[slot] - s.position[e];
      if (pairs[slot].i == static_cast<std::uint32_t>(e)) {
        f += force_first_[slot];
        t += lever.cross(force_first_[slot]);
      } else {
        const Vec3 on_second = -force_first_[slot];
        f -= force_first_[slot];
        t += lever.cross(on_second);
      }
    }
    s.force[e] += f;
    s.torque[e] += t;
    contacts_per_element_[e] = count;
  }
}

ContactGeometry ContactPass::slot_geometry(const ElementStore& s, const NeighborList& list,
                                           std::size_t k) const {
  const auto& pairs = list.pairs();
  const std::size_t a = swapped_[k] ? pairs[k].j : pairs[k].i;
  const std::size_t b = swapped_[k] ? pairs[k].i : pairs[k].j;
  const Vec3 axis_a = body_axis(s.orientation[a]), axis_b = body_axis(s.orientation[b]);
  return segment_segment(contact_capsule(s, axis_a, a), contact_capsule(s, axis_b, b));
}

std::size_t ContactPass::memory_bytes() const {
  return capacity_bytes(swapped_) + capacity_bytes(active_) + capacity_bytes(clamped_) +
         capacity_bytes(normal_force_) + capacity_bytes(force_first_) + capacity_bytes(point_) +
         capacity_bytes(axis_) + capacity_bytes(contacts_per_element_);
}

std::size_t ContactPass::active_count() const {
  return static_cast<std::size_t>(std::accumulate(active_.begin(), active_.end(), std::size_t{0}));
}

}  // namespace fiberdem
