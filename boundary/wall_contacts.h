// The element-wall contact pass. Each axis end of an element that penetrates a wall is a
// sphere-plane contact (contact/geometry/segment_plane.h) evaluated by the same contact
// model as element pairs, with the wall as a rigid body j of infinite mass moving at its
// velocity. History is kept per (element, wall, end), so a capsule lying flat carries two
// springs and one end lifting off does not disturb the other. When both ends touch, each
// contact damps against its stiffness share of the element's mass (end_mass_shares below).
//
// Parallel over elements; each element sums its wall contacts in wall order, and each
// wall's total force is the sum over elements in element order (serial), so the results
// do not depend on the thread count.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "boundary/wall.h"
#include "contact/capsule_shape.h"
#include "contact/pair_state.h"
#include "contact/relative_motion.h"
#include "core/element_store.h"
#include "core/parallel.h"

namespace fiberdem {

class WallContacts {
 public:
  /// Sizes the history for the store and walls (keeps nothing: call once at set-up and
  /// whenever the element count or wall count changes).
  void reset(std::size_t elements, std::size_t walls);

  /// Adds wall forces to the elements and fills each wall's force/stiffness/contacts.
  template <class Model>
  void compute(ElementStore& store, std::vector<Wall>& walls, const Model& model, double dt);

  /// Follows a reordering of the store: the history of new element k is that of old
  /// element order[k] (core/reorder.h), so springs survive the permutation.
  void permute(const std::vector<std::uint32_t>& order);

  /// Touching (element, wall, end) contacts after the last compute().
  std::size_t active_count() const;
  /// Normal force of every touching wall contact after the last compute(), N.
  std::vector<double> normal_forces() const;
  /// Bytes held by the per-(element, wall) arrays (capacities), for the memory audit.
  std::size_t memory_bytes() const {
    return state_.capacity() * sizeof(PairState) + touching_.capacity() +
           (normal_force_.capacity() + stiffness_.capacity()) * sizeof(double) +
           force_on_wall_.capacity() * sizeof(Vec3);
  }

 private:
  std::size_t walls_ = 0;
  // Indexed [(element * walls + wall) * 2 + end].
  std::vector<PairState> state_;
  std::vector<std::uint8_t> touching_;
  std::vector<double> normal_force_, stiffness_;
  std::vector<Vec3> force_on_wall_;  // [(element * walls + wall)]
};

/// The mass each touching end of one element damps against (normal and tangential
/// damping of the model). One end: the element's mass m. Both ends (a capsule lying on the
/// wall): the two contacts act in parallel on one body, so each gets the share of m its
/// stiffness carries, m S_k/(S_0 + S_1). The pair then damps like one contact of stiffness
/// S_0 + S_1 on mass m, so a flat landing has the calibrated restitution (with m on each
/// end the damping ratio is sqrt(2) too high: e = 0.5 came out 0.39), and the shares are
/// continuous as one end lifts off (S -> 0 gives that end nothing, the other m).
template <class Model>
std::array<double, 2> end_mass_shares(const Model& model, const PlaneContacts& pc, double mass) {
  if (pc.count < 2) return {mass, mass};
  const double s0 = model.normal.force(pc.contact[0]).stiffness;
  const double s1 = model.normal.force(pc.contact[1]).stiffness;
  if (!(s0 + s1 > 0.0)) return {0.5 * mass, 0.5 * mass};
  return {mass * s0 / (s0 + s1), mass * s1 / (s0 + s1)};
}

template <class Model>
void WallContacts::compute(ElementStore& s, std::vector<Wall>& walls, const Model& model,
                           double dt) {
  const std::size_t nw = walls.size();
  if (nw == 0) return;
  if (nw != walls_ || state_.size() != 2 * nw * s.size()) reset(s.size(), nw);
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  // Invariant kept below: a slot that is not touching holds a zero state, force and
  // stiffness, so an element far from a wall (most element-wall pairs of a box) costs one
  // plane distance and no writes unless it has just left the wall.
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t e = 0; e < n; ++e) {
    Capsule c{s.position[e], Vec3::UnitZ(), s.half_length[e], s.radius[e]};
    bool have_axis = false;  // the axis (a quaternion rotation) only when some wall is near
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (std::size_t w = 0; w < nw; ++w) {
      const std::size_t slot = static_cast<std::size_t>(e) * nw + w;
      // Centre farther from the plane than the half length plus the radius: neither end
      // can touch; skip the geometry.
      const double height = (c.centre - walls[w].plane.point).dot(walls[w].plane.normal);
      const bool near = height <= c.half_length + c.radius;
      const bool was_touching = touching_[2 * slot] || touching_[2 * slot + 1];
      if (!near && !was_touching) continue;
      bool touched[2] = {false, false};
      Vec3 on_wall = Vec3::Zero();
      if (near) {
        if (!have_axis) {
          c.axis = body_axis(s.orientation[e]);
          have_axis = true;
        }
        const PlaneContacts pc = segment_plane(c, walls[w].plane);
        const std::array<double, 2> mass = end_mass_shares(model, pc, s.mass[e]);
        for (int k = 0; k < pc.count; ++k) {
          const std::size_t h = 2 * slot + static_cast<std::size_t>(pc.end[k]);
          const ContactGeometry& g = pc.contact[k];
          const RelativeMotion motion = relative_motion(g, s.velocity[e], s.angular_velocity[e],
                                                        walls[w].velocity, Vec3::Zero());
          const PairState state = touching_[h] ? state_[h] : PairState{};
          const auto r = model.force(g, motion, state, mass[k], dt);
          state_[h] = r.state;
          normal_force_[h] = r.normal_force;
          stiffness_[h] = r.normal_stiffness;
          touched[pc.end[k]] = true;
          f += r.force_on_i;
          t += r.torque_on_i;
          on_wall -= r.force_on_i;
        }
      }
      for (int end = 0; end < 2; ++end) {
        const std::size_t h = 2 * slot + static_cast<std::size_t>(end);
        if (!touched[end] && touching_[h]) {
          state_[h] = PairState{};
          normal_force_[h] = 0.0;
          stiffness_[h] = 0.0;
        }
        touching_[h] = touched[end] ? 1 : 0;
      }
      force_on_wall_[slot] = on_wall;
    }
    s.force[e] += f;
    s.torque[e] += t;
  }
  // Wall totals in ascending element order (fixed: the same sums on any thread count);
  // slots without contact hold zeros (the invariant above) and are skipped.
  for (std::size_t w = 0; w < nw; ++w) {
    Wall& wall = walls[w];
    wall.force.setZero();
    wall.normal_stiffness = 0.0;
    wall.contacts = 0;
  }
  for (std::size_t e = 0; e < s.size(); ++e) {
    for (std::size_t w = 0; w < nw; ++w) {
      const std::size_t slot = e * nw + w;
      if (!touching_[2 * slot] && !touching_[2 * slot + 1]) continue;
      Wall& wall = walls[w];
      wall.force += force_on_wall_[slot];
      for (int end = 0; end < 2; ++end) {
        wall.normal_stiffness += stiffness_[2 * slot + end];
        wall.contacts += touching_[2 * slot + end];
      }
    }
  }
}

}  // namespace fiberdem
