#include "contact/contact_pass.h"

#include <span>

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
  reserve_with_headroom(swapped_, n);
  swapped_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    swapped_[k] = s.id[list.pairs()[k].i] > s.id[list.pairs()[k].j] ? 1 : 0;
  classify(s, list);
  results_.reset(n);
  if (tracking_) {
    damped_.resize(n);
    slipped_.resize(n);
  }
  contacts_per_element_.assign(s.size(), 0);
}

void ContactPass::classify(const ElementStore& s, const NeighborList& list) {
  const auto& pairs = list.pairs();
  const auto spheres = [&](std::size_t k) {
    return s.half_length[pairs[k].i] == 0.0 && s.half_length[pairs[k].j] == 0.0;
  };
  const std::size_t n = pairs.size();
  sphere_slots_ = 0;
  for (std::size_t k = 0; k < n; ++k)
    sphere_slots_ += spheres(k) ? 1 : 0;
  order_.clear();
  if (sphere_slots_ == 0 || sphere_slots_ == n) return;  // one kind: the slots' own order
  reserve_with_headroom(order_, n);
  for (std::size_t k = 0; k < n; ++k)
    if (spheres(k)) order_.push_back(static_cast<std::uint32_t>(k));
  for (std::size_t k = 0; k < n; ++k)
    if (!spheres(k)) order_.push_back(static_cast<std::uint32_t>(k));
}

// Only with bonded neighbours: without (spheres, single-element rods) there are no joints
// and every touching pair is reported (compute() sets active on every result).
void ContactPass::find_active(const ElementStore& s, const NeighborList& list) {
  const auto& pairs = list.pairs();
  const std::span<PairResult> touching = results_.list();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(touching.size());
  // Whether element e (side `side` of a slot with clamped flags `clamped`) has its closest
  // point at its joint in dir.
  auto at_joint = [&](std::uint8_t clamped, int side, std::size_t e, int dir) {
    const int end = dir > 0 ? 1 : 0;
    return (clamped & clamped_bit(side, end)) != 0 &&
           (dir > 0 ? bonded_above(s, e) : bonded_below(s, e));
  };
  auto side_of = [&](std::uint32_t m, std::size_t e) { return pairs[m].i == e ? 0 : 1; };
  // Each result writes only its own active flag and reads the others' clamped flags.
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t q = 0; q < n; ++q) {
    PairResult& r = touching[static_cast<std::size_t>(q)];
    const std::uint32_t k = r.slot;
    bool duplicate = false;
    const std::size_t elems[2] = {pairs[k].i, pairs[k].j};
    for (int side = 0; side < 2 && !duplicate; ++side) {
      const std::size_t e = elems[side];
      for (int d = 0; d < 2 && !duplicate; ++d) {
        const int dir = d == 0 ? -1 : 1;
        if (!at_joint(r.clamped, side, e, dir)) continue;
        const std::uint32_t m = joint_neighbor_slot(s, list, e, dir, elems[1 - side]);
        if (m == kNoSlot) continue;
        const std::uint32_t qm = results_.index(m);
        if (qm == kNoResult) continue;  // the neighbour pair is apart
        const std::size_t f = dir > 0 ? e + 1 : e - 1;
        const bool neighbour_at_joint = at_joint(results_[qm].clamped, side_of(m, f), f, -dir);
        // Neighbour inside its element: it owns the contact. Both at the joint: the
        // lower element keeps it, so k is dropped when the neighbour is the lower one.
        duplicate = !neighbour_at_joint || dir < 0;
      }
    }
    r.active = duplicate ? 0 : 1;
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
      const std::uint32_t q = results_.index(slot);
      if (q == kNoResult) continue;
      const PairResult& r = results_[q];
      count += r.active;
      const Vec3 lever = r.point - s.position[e];
      if (pairs[slot].i == static_cast<std::uint32_t>(e)) {
        f += r.force_on_first;
        t += lever.cross(r.force_on_first);
      } else {
        const Vec3 on_second = -r.force_on_first;
        f -= r.force_on_first;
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
  return segment_segment(contact_capsule(s, s.axis[a], a), contact_capsule(s, s.axis[b], b));
}

std::size_t ContactPass::memory_bytes() const {
  return capacity_bytes(swapped_) + capacity_bytes(order_) + results_.index_bytes() +
         capacity_bytes(contacts_per_element_) + capacity_bytes(damped_) + capacity_bytes(slipped_);
}

void ContactPass::track_energy(bool on) {
  tracking_ = on;
  damped_.assign(on ? swapped_.size() : 0, 0.0);
  slipped_.assign(on ? swapped_.size() : 0, 0.0);
  joints_.track_energy(on);
}

Dissipation ContactPass::dissipated() const {
  Dissipation d;
  if (!tracking_) return d;
  for (const PairResult& r : results_.list()) {
    d.damping += damped_[r.slot];
    d.friction += slipped_[r.slot];
  }
  d += joints_.dissipated();
  return d;
}

std::size_t ContactPass::active_count() const {
  std::size_t n = 0;
  for (const PairResult& r : results_.list())
    n += r.active;
  return n;
}

}  // namespace fiberdem
