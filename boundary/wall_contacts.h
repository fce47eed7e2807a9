// The element-wall contact pass. Each axis end of an element that penetrates a wall is a
// sphere-plane contact (contact/geometry/segment_plane.h) evaluated by the same contact
// model as element pairs, with the wall as a rigid body j of infinite mass moving at its
// velocity. History is kept per (element, wall, end), so a capsule lying flat carries two
// springs and one end lifting off does not disturb the other. When both ends touch, each
// contact damps against its stiffness share of the element's mass (end_mass_shares below).
//
// Storage is sparse: only touching (element, wall, end) contacts are kept, in one list
// sorted by (element, wall, end) with a per-element CSR offset into it. In a box only the
// elements next to a wall touch one, so a dense (element x wall x end) table would be
// mostly zeros (twelve records an element for six walls); the list costs 4 B/element plus one
// record per touching end.
//
// Parallel over elements in contiguous chunks, one per thread in ascending order. Each
// element reads its old contacts from its own CSR range (no search) and appends its new
// ones to its thread's buffer; once every old contact is read the buffers are copied back
// into the list in thread order (ordered_append, core/parallel.h), which is element order
// on any thread count. Each element sums its wall contacts in wall order, and each wall's
// total force is the sum over elements in element order (serial, over the new list), so
// the results do not depend on the thread count.
// The list and the buffers keep their capacity from step to step: the step loop allocates
// only when the number of wall contacts exceeds that of every earlier step.
#pragma once

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "boundary/wall.h"
#include "contact/capsule_shape.h"
#include "contact/dissipation.h"
#include "contact/pair_state.h"
#include "contact/relative_motion.h"
#include "contact/touching_results.h"
#include "core/element_store.h"
#include "core/parallel.h"

namespace fiberdem {

/// One touching (element, wall, end) contact and what it carried out of the last pass.
/// Plain data (no Eigen members) so that the list is copied as raw memory.
struct WallContact {
  PairState state;                  ///< tangential spring, carried to the next step
  std::array<double, 3> on_wall{};  ///< force of this element on this wall (both ends), N
  double normal_force = 0.0;        ///< f_n, N
  double stiffness = 0.0;           ///< S_n, N/m
  /// Energy damping and Coulomb slip took in the last pass, J (wall contacts are few: kept
  /// always, so the wall pass needs no tracking switch).
  double damped = 0.0;
  double slipped = 0.0;
  std::uint32_t element = 0;  ///< index in the store
  std::uint16_t wall = 0;     ///< index in the wall list
  std::uint8_t end = 0;       ///< axis end, 0 or 1
};

class WallContacts {
 public:
  /// Sizes the offsets for the store and walls (keeps no contact: call once at set-up and
  /// whenever the element count or wall count changes).
  void reset(std::size_t elements, std::size_t walls);

  /// Adds wall forces to the elements and fills each wall's force/stiffness/contacts.
  /// `models` holds the contact model of each wall (models[w] for wall w), or one model for
  /// every wall.
  template <class Model>
  void compute(ElementStore& store, std::vector<Wall>& walls, std::span<const Model> models,
               double dt);
  /// The same with one model for every wall.
  template <class Model>
  void compute(ElementStore& store, std::vector<Wall>& walls, const Model& model, double dt) {
    compute(store, walls, std::span<const Model>(&model, 1), dt);
  }

  /// Follows a reordering of the store: the history of new element k is that of old
  /// element order[k] (core/reorder.h), so springs survive the permutation.
  void permute(const std::vector<std::uint32_t>& order);

  /// Sizes the pass for the store and walls with the given touching contacts as those of
  /// the last compute() (a checkpoint's; sorted by (element, wall, end)).
  void restore(std::size_t elements, std::size_t walls, std::vector<WallContact> contacts);
  /// Touching (element, wall, end) contacts after the last compute().
  std::size_t active_count() const { return contacts_.size(); }
  /// The touching contacts after the last compute(), sorted by (element, wall, end).
  const std::vector<WallContact>& contacts() const { return contacts_; }
  /// Normal force of every touching wall contact after the last compute(), N, in
  /// (element, wall, end) order.
  std::vector<double> normal_forces() const;
  /// Energy the wall contacts dissipated in the last compute(), J, in list order.
  Dissipation dissipated() const;
  /// Elastic energy stored in the wall contacts now (the store and walls as compute() left
  /// them), J, their geometry computed again; `models` as for compute().
  template <class Model>
  double elastic_energy(const ElementStore& store, const std::vector<Wall>& walls,
                        std::span<const Model> models) const;
  /// Bytes held by the offsets, the list and the per-thread buffers (capacities), for the
  /// memory audit.
  std::size_t memory_bytes() const;

 private:
  std::size_t walls_ = 0;
  // Per wall, how a point's height above it is computed: for an axis-aligned wall, the
  // coordinate k whose unit vector (sign = +1) or its negative (sign = -1) is the normal and
  // the plane point's coordinate, height = sign (x_k - offset); axis -1 for a tilted wall
  // (the dot product). Refreshed at every compute() (walls may be turned between calls).
  struct HeightRule {
    int axis = -1;
    double sign = 0.0, offset = 0.0;
  };
  std::vector<HeightRule> heights_;
  std::vector<std::uint32_t> offsets_;  // element e's contacts: [offsets_[e], offsets_[e+1])
  std::vector<WallContact> contacts_;   // sorted by (element, wall, end)
  // New contacts of each thread's chunk; one cache line per header, as each thread
  // appends to its own.
  struct alignas(64) Buffer {
    std::vector<WallContact> contacts;
  };
  std::vector<Buffer> buffers_;
  std::vector<std::size_t> counts_;   // contacts per thread, for ordered_append
  std::vector<WallContact> scratch_;  // permute()'s output, swapped in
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

/// Appends the record of one touching (element, wall, end) contact with its law's result.
template <class Result>
inline WallContact& append(std::vector<WallContact>& out, const Result& r, std::ptrdiff_t e,
                           std::size_t w, std::uint8_t end) {
  WallContact& rec = out.emplace_back();
  rec.state = r.state;
  rec.normal_force = r.normal_force;
  rec.stiffness = r.normal_stiffness;
  rec.damped = r.damped;
  rec.slipped = r.slipped;
  rec.element = static_cast<std::uint32_t>(e);
  rec.wall = static_cast<std::uint16_t>(w);
  rec.end = end;
  return rec;
}

template <class Model>
void WallContacts::compute(ElementStore& s, std::vector<Wall>& walls, std::span<const Model> models,
                           double dt) {
  const std::size_t nw = walls.size();
  if (nw == 0) return;
  if (nw != walls_ || offsets_.size() != s.size() + 1) reset(s.size(), nw);
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  const std::size_t max_threads = static_cast<std::size_t>(omp_get_max_threads());
  if (buffers_.size() < max_threads) buffers_.resize(max_threads);
  if (counts_.size() < max_threads) counts_.resize(max_threads);
  // Axis-aligned walls (every box wall): the height (x - p).n of a point is then exactly
  // n_k (x_k - p_k), since the other terms of the dot product are (x_j - p_j) * 0 = +-0 and
  // adding a zero changes no nonzero value (a zero height may differ in sign only, which no
  // comparison sees). The same bits as the dot product for the decisions below, at a third of
  // its cost, from one compact rule per wall.
  heights_.resize(nw);
  for (std::size_t w = 0; w < nw; ++w) {
    const Plane& plane = walls[w].plane;
    heights_[w] = HeightRule{-1, 0.0, 0.0};
    for (int k = 0; k < 3; ++k) {
      const Vec3& normal = plane.normal;
      if (std::abs(normal[k]) == 1.0 && normal[(k + 1) % 3] == 0.0 && normal[(k + 2) % 3] == 0.0)
        heights_[w] = HeightRule{k, normal[k], plane.point[k]};
    }
  }
  const HeightRule* const rules = heights_.data();
  const Wall* const wall_data = walls.data();
  const auto height_of = [rules, wall_data](const Vec3& x, std::size_t w) {
    const HeightRule& h = rules[w];
    return h.axis >= 0 ? h.sign * (x[h.axis] - h.offset)
                       : (x - wall_data[w].plane.point).dot(wall_data[w].plane.normal);
  };
#pragma omp parallel if (parallel_worth(n))
  {
    // The chunks of schedule(static): contiguous, ascending with the thread number.
    const std::ptrdiff_t threads = omp_get_num_threads(), me = omp_get_thread_num();
    const auto [lo, hi] = thread_share(n, me, threads);
    std::vector<WallContact>& out = buffers_[static_cast<std::size_t>(me)].contacts;
    out.clear();
    // The two kernels, one element each, by its kind (the element loop stays in element
    // order, which the list's CSR needs; in a store of one kind the choice never changes).
    // A sphere: its one contact per wall (end 0), sphere_plane at the height already known,
    // damped against the whole mass, no axis.
    const auto sphere_walls = [&](std::ptrdiff_t e) FIBERDEM_ALWAYS_INLINE {
      const Vec3& x = s.position[e];
      const double r = s.radius[e];
      std::uint32_t old = offsets_[e];
      const std::uint32_t old_end = offsets_[e + 1];
      Vec3 f = Vec3::Zero(), t = Vec3::Zero();
      bool touching = false;
      for (std::size_t w = 0; w < nw; ++w) {
        const double overlap = r - height_of(x, w);
        if (!(overlap > 0.0)) continue;
        const Model& model = models[models.size() == 1 ? 0 : w];
        while (old < old_end && std::size_t{contacts_[old].wall} < w)
          ++old;
        const bool had =
            old < old_end && std::size_t{contacts_[old].wall} == w && contacts_[old].end == 0;
        ContactGeometry g;
        sphere_plane(x, r, overlap, walls[w].plane, g);
        const RelativeMotion motion = relative_motion(g, s.velocity[e], s.angular_velocity[e],
                                                      walls[w].velocity, Vec3::Zero());
        const auto c = model.template force<true>(
            g, motion, had ? contacts_[old].state : PairState{}, s.mass[e], dt);
        WallContact& rec = append(out, c, e, w, 0);
        const Vec3 on_wall = -c.force_on_i;
        rec.on_wall = {on_wall.x(), on_wall.y(), on_wall.z()};
        f += c.force_on_i;
        t += c.torque_on_i;
        touching = true;
      }
      if (touching) {
        s.force[e] += f;
        s.torque[e] += t;
      }
    };
    // A capsule: one contact per touching axis end (segment_plane).
    const auto capsule_walls = [&](std::ptrdiff_t e) FIBERDEM_ALWAYS_INLINE {
      const Capsule c{s.position[e], s.axis[e], s.half_length[e], s.radius[e]};
      Vec3 f = Vec3::Zero(), t = Vec3::Zero();
      // The old contacts of e, sorted by (wall, end); `old` advances with the wall loop.
      std::uint32_t old = offsets_[e];
      const std::uint32_t old_end = offsets_[e + 1];
      for (std::size_t w = 0; w < nw; ++w) {
        // Centre farther from the plane than the half length plus the radius: neither end
        // can touch; skip the geometry.
        const double height = height_of(c.centre, w);
        if (!(height <= c.half_length + c.radius)) continue;
        const Model& model = models[models.size() == 1 ? 0 : w];
        // `old` only moves forward as w grows, so it is advanced here, for the walls that are
        // near, instead of at every wall.
        while (old < old_end && std::size_t{contacts_[old].wall} < w)
          ++old;
        const PlaneContacts pc = segment_plane(c, walls[w].plane);
        if (pc.count == 0) continue;
        const std::array<double, 2> mass = end_mass_shares(model, pc, s.mass[e]);
        const std::size_t group = out.size();
        Vec3 on_wall = Vec3::Zero();
        for (int k = 0; k < pc.count; ++k) {
          const std::uint8_t end = static_cast<std::uint8_t>(pc.end[k]);
          // pc is in end order, so the old contact of this end (if any) is at or after `old`.
          std::uint32_t h = old;
          while (h < old_end && std::size_t{contacts_[h].wall} == w && contacts_[h].end < end)
            ++h;
          const bool had =
              h < old_end && std::size_t{contacts_[h].wall} == w && contacts_[h].end == end;
          const ContactGeometry& g = pc.contact[k];
          const RelativeMotion motion = relative_motion(g, s.velocity[e], s.angular_velocity[e],
                                                        walls[w].velocity, Vec3::Zero());
          const auto r = model.template force<true>(
              g, motion, had ? contacts_[h].state : PairState{}, mass[k], dt);
          append(out, r, e, w, end);
          f += r.force_on_i;
          t += r.torque_on_i;
          on_wall -= r.force_on_i;
        }
        for (std::size_t k = group; k < out.size(); ++k)
          out[k].on_wall = {on_wall.x(), on_wall.y(), on_wall.z()};
      }
      s.force[e] += f;
      s.torque[e] += t;
    };
    for (std::ptrdiff_t e = lo; e < hi; ++e) {
      if (s.half_length[e] == 0.0)
        sphere_walls(e);
      else
        capsule_walls(e);
    }
    // The list is rebuilt in place from the buffers, once every old contact has been read.
    const std::size_t base = ordered_append(contacts_, out, false, counts_);
    std::size_t p = 0;
    for (std::ptrdiff_t e = lo; e < hi; ++e) {
      offsets_[e] = static_cast<std::uint32_t>(base + p);
      while (p < out.size() && out[p].element == static_cast<std::uint32_t>(e))
        ++p;
    }
  }
  offsets_[s.size()] = static_cast<std::uint32_t>(contacts_.size());
  // Wall totals in ascending element order (fixed: the same sums on any thread count): the
  // force of each (element, wall) once, at its first end, then stiffness and count per end.
  for (Wall& wall : walls) {
    wall.force.setZero();
    wall.normal_stiffness = 0.0;
    wall.contacts = 0;
  }
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const WallContact& c = contacts_[k];
    Wall& wall = walls[c.wall];
    const bool first =
        k == 0 || contacts_[k - 1].element != c.element || contacts_[k - 1].wall != c.wall;
    if (first) wall.force += Vec3(c.on_wall[0], c.on_wall[1], c.on_wall[2]);
    wall.normal_stiffness += c.stiffness;
    wall.contacts += 1;
  }
}

template <class Model>
double WallContacts::elastic_energy(const ElementStore& s, const std::vector<Wall>& walls,
                                    std::span<const Model> models) const {
  double u = 0.0;
  for (const WallContact& c : contacts_) {
    const Model& model = models[models.size() == 1 ? 0 : c.wall];
    const std::size_t e = c.element;
    const Capsule capsule{s.position[e], s.axis[e], s.half_length[e], s.radius[e]};
    const PlaneContacts pc = segment_plane(capsule, walls[c.wall].plane);
    for (int k = 0; k < pc.count; ++k)
      if (pc.end[k] == c.end) u += model.elastic_energy(pc.contact[k], c.state);
  }
  return u;
}

}  // namespace fiberdem
