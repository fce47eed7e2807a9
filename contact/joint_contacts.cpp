#include "contact/joint_contacts.h"

#include <algorithm>
#include <numeric>

#include "contact/joint_neighbors.h"
#include "core/headroom.h"
#include "core/memory_bytes.h"

namespace fiberdem {

PairKey JointContacts::key(const ElementStore& s, const JointTerm& t) const {
  // Joint spheres are named by -1 - (stable id of their lower element), so that no key of
  // a joint term equals another's or a pair's.
  const std::int64_t i = -1 - s.id[t.joint_i];
  const std::int64_t j = t.both_joints ? -1 - s.id[t.j] : s.id[t.j];
  return PairKey{i, j};
}

void JointContacts::save(const ElementStore& s) {
  saved_.save(state_, touching_, [&](std::size_t k) { return key(s, terms_[k]); });
}

std::vector<SavedStates::Record> JointContacts::records(const ElementStore& s) const {
  return touching_records(state_, touching_, [&](std::size_t k) { return key(s, terms_[k]); });
}

void JointContacts::on_rebuild(const ElementStore& s, const NeighborList& list) {
  // Terms in slot order (a deterministic function of the list): (J_i, j) when (i+1, j) is
  // listed too, (J_j, i) when (i, j+1) is, and the two joints when (i+1, j+1) is as well;
  // of those, only the terms whose bodies can touch before the list is rebuilt. The list
  // lives while no axis end has moved more than skin/2 since its build, so no point of an
  // axis segment and no joint centre (each a fixed mean of axis ends) moves more than
  // skin/2 from where it was then. This is called after a build or after a restore (when
  // the elements may already have moved skin/2): from now until the next build every such
  // point moves less than skin, and the distance of two bodies changes by less than 2 skin.
  // A term farther apart than that is apart at every step of the list's life: its
  // contribution is exactly zero (apart terms add nothing, not even a zero, in gather), so
  // leaving it out changes no bit. The thousandth of the skin covers the rounding of the
  // distance.
  terms_.clear();
  const double margin = 2.001 * list.skin();
  const auto push_if_near = [&](const JointTerm& t) {
    const std::array<Capsule, 2> bodies = term_bodies(s, s.axis, t);
    const Capsule &a = bodies[0], &b = bodies[1];
    if (distance_to_axis(b, a.centre) < a.radius + b.radius + margin) terms_.push_back(t);
  };
  const auto& pairs = list.pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t i = pairs[k].i, j = pairs[k].j;
    const bool joint_i = joint_neighbor_slot(s, list, i, +1, j) != kNoSlot;
    const bool joint_j = joint_neighbor_slot(s, list, j, +1, i) != kNoSlot;
    if (joint_i) push_if_near({i, j, false});
    if (joint_j) push_if_near({j, i, false});
    if (joint_i && joint_j && pair_slot(list, i + 1, j + 1) != kNoSlot) {
      // Body i of the evaluation: the joint of the lower stable id (a frame that does
      // not depend on the store's order, as for pairs).
      if (s.id[i] < s.id[j])
        push_if_near({i, j, true});
      else
        push_if_near({j, i, true});
    }
  }

  const std::size_t n = terms_.size();
  // push_back doubles the capacity when it has to grow: back to a quarter of headroom (only
  // at the rebuilds where the terms outgrew every earlier list).
  if (terms_.capacity() > n + n / 2) {
    std::vector<JointTerm> fit;
    fit.reserve(n + n / 4);
    fit.assign(terms_.begin(), terms_.end());
    terms_.swap(fit);
  }
  reserve_with_headroom(state_, n);
  reserve_with_headroom(touching_, n);
  state_.assign(n, PairState{});
  touching_.assign(n, 0);
  results_.reset(n);
  if (tracking_) {
    damped_.resize(n);
    slipped_.resize(n);
  }
  for (std::size_t k = 0; k < n; ++k)
    touching_[k] = saved_.find(key(s, terms_[k]), state_[k]) ? 1 : 0;

  // Per element, the terms acting on it (counting sort: ascending term within an element).
  reserve_with_headroom(entry_offsets_, s.size() + 1);
  entry_offsets_.assign(s.size() + 1, 0);
  auto for_each_entry = [&](auto&& visit) {
    for (std::size_t k = 0; k < n; ++k) {
      const JointTerm& t = terms_[k];
      visit(t.joint_i, k, joint_lower_i);
      visit(t.joint_i + 1, k, joint_upper_i);
      if (t.both_joints) {
        visit(t.j, k, joint_lower_j);
        visit(t.j + 1, k, joint_upper_j);
      } else {
        visit(t.j, k, element_j);
      }
    }
  };
  for_each_entry([&](std::size_t e, std::size_t, Role) { ++entry_offsets_[e + 1]; });
  std::partial_sum(entry_offsets_.begin(), entry_offsets_.end(), entry_offsets_.begin());
  reserve_with_headroom(entries_, entry_offsets_.back());
  entries_.resize(entry_offsets_.back());
  // entry_offsets_[e] is the fill position of e (its start, then advancing to the start
  // of e+1); shifted back by one element afterwards.
  for_each_entry([&](std::size_t e, std::size_t k, Role role) {
    entries_[entry_offsets_[e]++] = static_cast<std::uint32_t>(k) << kRoleBits | role;
  });
  for (std::size_t e = s.size(); e > 0; --e)
    entry_offsets_[e] = entry_offsets_[e - 1];
  entry_offsets_[0] = 0;
}

void JointContacts::gather(ElementStore& s, const std::vector<Vec3>& axis) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t e = 0; e < n; ++e) {
    if (entry_offsets_[e] == entry_offsets_[e + 1]) continue;
    // The joint end of e, from its centre: +h a if e is the joint's lower element.
    const Vec3 end_lever = s.half_length[e] * axis[e];
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (std::uint32_t q = entry_offsets_[e]; q < entry_offsets_[e + 1]; ++q) {
      const std::uint32_t k = entries_[q] >> kRoleBits;
      const std::uint32_t at = results_.index(k);
      if (at == TouchingResults<Result>::kNone) continue;  // apart
      const Result& r = results_[at];
      const Role role = static_cast<Role>(entries_[q] & ((1u << kRoleBits) - 1));
      if (role == element_j) {
        f += -r.force_i;
        t += r.moment_j;
        continue;
      }
      // A joint sphere: half the force at the joint end of e, half the moment about the
      // joint centre.
      const bool lower = role == joint_lower_i || role == joint_lower_j;
      const bool body_i = role == joint_lower_i || role == joint_upper_i;
      const Vec3 half = 0.5 * (body_i ? r.force_i : Vec3(-r.force_i));
      f += half;
      t += (lower ? end_lever : Vec3(-end_lever)).cross(half) +
           0.5 * (body_i ? r.moment_i : r.moment_j);
    }
    s.force[e] += f;
    s.torque[e] += t;
  }
}

void JointContacts::track_energy(bool on) {
  tracking_ = on;
  damped_.assign(on ? terms_.size() : 0, 0.0);
  slipped_.assign(on ? terms_.size() : 0, 0.0);
}

Dissipation JointContacts::dissipated() const {
  Dissipation d;
  if (!tracking_) return d;
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    if (!touching_[k]) continue;
    d.damping += terms_[k].weight() * damped_[k];
    d.friction += terms_[k].weight() * slipped_[k];
  }
  return d;
}

std::size_t JointContacts::touching_count() const {
  return static_cast<std::size_t>(
      std::accumulate(touching_.begin(), touching_.end(), std::size_t{0}));
}

std::size_t JointContacts::memory_bytes() const {
  return capacity_bytes(terms_) + capacity_bytes(state_) + capacity_bytes(touching_) +
         results_.index_bytes() + results_.result_bytes() + capacity_bytes(entry_offsets_) +
         capacity_bytes(entries_) + saved_.memory_bytes() + capacity_bytes(damped_) +
         capacity_bytes(slipped_);
}

}  // namespace fiberdem
