// Contacts near the joints of fibers, by inclusion-exclusion: one continuous, conservative
// contact with the union of two bonded capsules.
//
// Consecutive elements e, e+1 of a fiber share their joint: e's upper axis end E1 and
// e+1's lower end E2 (equal in the rest state, micrometres apart under load) carry nearly
// the same end sphere. A partner p touching the fiber near the joint overlaps both
// capsules, and near the joint both contacts describe the same patch. Counting one of the
// two by a rule (which one changes as the partner or the bond moves) switches the force;
// every such rule tried pumped energy into packings (docs/validation.md, "Known defects").
// Here no contact is ever switched. The contact with the union is
//     C(e, p) + C(e+1, p) - C(J_e, p),
// each term an ordinary contact of the contact model with its own spring, evaluated
// whenever it touches, where J_e is the *joint sphere*: centre J = (E1 + E2)/2, radius the
// mean of the two radii. Where the partner's closest point on e+1 is E2 (the partner is on
// e's side of the joint) C(e+1, p) and C(J, p) are the same contact (the same sphere to
// within the joint gap) and cancel, leaving C(e, p); at the joint of a straight fiber all
// three coincide and the sum is one contact; on the concave side of a bent joint both
// element contacts count and the joint sphere removes their common part. Each term is
// the force of a potential (up to the law's own damping and friction), so the sum is too:
// elastic impacts near a joint conserve energy as they do anywhere else, and a packing can
// come to rest. Terms start and end touching at zero overlap, so nothing jumps.
// For a partner at a joint of its own fiber too, (A_e u A_e+1) against (B_f u B_f+1) adds
// the term + C(J_e, J_f) (the two joint spheres), completing the inclusion-exclusion.
//
// The joint sphere is a body without degrees of freedom of its own: its velocity is the
// mean of the velocities of E1 and E2, its angular velocity the mean of the elements'. A
// force f at a point x on it is applied as f/2 to each element at its joint end plus half
// the moment (x - J) x f to each; this is the transpose of that velocity, so the power of
// the contact is the same on the joint sphere and on the elements, and linear and angular
// momentum are exact.
//
// Terms are listed at each neighbor-list rebuild from the pair slots: (J_e, p) where both
// (e, p) and (e+1, p) are listed, (J_e, J_f) where all four pairs are, and the bodies are
// near enough to touch before the next rebuild (on_rebuild). Their springs are
// carried across rebuilds by a key of stable ids, like the pairs' (pair_history.h): saved
// before the rebuild, found again after it.
// Forces are summed per element in a fixed order (a CSR built at rebuild): bit-identical on
// any number of threads. A term's force and its moments about the two bodies' centres are
// stored only while it touches, in a compact list in term order with a 4-byte index per
// term (contact/touching_results.h).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "contact/capsule_shape.h"
#include "contact/contact_geometry.h"
#include "contact/dissipation.h"
#include "contact/geometry/segment_segment.h"
#include "contact/joint_neighbors.h"
#include "contact/pair_history.h"
#include "contact/relative_motion.h"
#include "contact/touching_results.h"
#include "core/element_store.h"
#include "core/neighbor_list.h"
#include "core/parallel.h"

namespace fiberdem {

/// One term of the inclusion-exclusion: body i is always the joint sphere of element
/// joint_i and joint_i+1; body j is element j, or (both_joints) the joint sphere of j and
/// j+1. Weight -1 for a joint against an element, +1 for two joints.
/// The flag shares j's word (8 bytes a term, not 12).
struct JointTerm {
  std::uint32_t joint_i = 0;
  std::uint32_t j : 31 = 0;
  bool both_joints : 1 = false;
  double weight() const { return both_joints ? 1.0 : -1.0; }
};
static_assert(sizeof(JointTerm) == 8, "JointTerm packs both_joints into j's word");

class JointContacts {
 public:
  /// Before a neighbor-list rebuild (and before the store is reordered): saves the springs
  /// of the touching terms by key. `store` is the store the terms were listed on.
  void save(const ElementStore& store);
  /// After every neighbor-list rebuild: lists the terms and finds their saved springs.
  void on_rebuild(const ElementStore& store, const NeighborList& list);
  /// The springs of the touching terms by key, without changing anything (a checkpoint).
  std::vector<SavedStates::Record> records(const ElementStore& store) const;
  /// Takes records() of a checkpoint as the saved springs; on_rebuild() then places them.
  void load(std::vector<SavedStates::Record> records) { saved_.assign(std::move(records)); }

  /// Evaluates every term and adds the weighted forces and torques to store.force/torque.
  /// axis[e] = body_axis of element e (the store's axis).
  template <class Model>
  void compute(ElementStore& store, const std::vector<Vec3>& axis, const Model& model, double dt);

  const std::vector<JointTerm>& terms() const { return terms_; }
  /// Per term, after compute(): whether it touched this step.
  const std::vector<std::uint8_t>& touching() const { return touching_; }
  std::size_t touching_count() const;

  /// Energy bookkeeping, as ContactPass::track_energy().
  void track_energy(bool on);
  /// After compute() with tracking on: the weighted energy the terms dissipated, J.
  Dissipation dissipated() const;
  /// Weighted elastic energy of the touching terms now, J (their geometry computed again).
  template <class Model>
  double elastic_energy(const ElementStore& store, const std::vector<Vec3>& axis,
                        const Model& model) const;
  /// Bytes held (capacities).
  std::size_t memory_bytes() const;

 private:
  struct Motion {
    Vec3 velocity, angular_velocity;
    double mass;
  };
  PairKey key(const ElementStore& s, const JointTerm& t) const;
  void gather(ElementStore& s, const std::vector<Vec3>& axis);

  /// What a touching term carries out of a step: the force and its moments about the
  /// centres of the two bodies, each computed once for the up to four elements that share
  /// them (the gather adds the joint-end levers).
  struct Result {
    Vec3 force_i;   ///< weighted force on body i (the joint sphere), N
    Vec3 moment_i;  ///< (point - centre of i) x force_i, N m
    Vec3 moment_j;  ///< (point - centre of j) x (-force_i), N m
  };

  std::vector<JointTerm> terms_;
  std::vector<PairState> state_;
  std::vector<std::uint8_t> touching_;
  TouchingResults<Result> results_;

  // Per element, the (term, role) entries that act on it, ascending: CSR. An entry is
  // term << kRoleBits | role.
  enum Role : std::uint8_t {
    joint_lower_i,
    joint_upper_i,
    element_j,
    joint_lower_j,
    joint_upper_j
  };
  static constexpr unsigned kRoleBits = 3;
  std::vector<std::uint32_t> entry_offsets_;
  std::vector<std::uint32_t> entries_;
  SavedStates saved_;  // between save() and on_rebuild()
  bool tracking_ = false;
  std::vector<double> damped_, slipped_;  ///< per term, unweighted, valid for the touching ones
};

/// The joint sphere of elements e and e+1: centre (E1 + E2)/2, the mean radius.
inline Capsule joint_sphere(const ElementStore& s, const std::vector<Vec3>& axis, std::size_t e) {
  const std::size_t f = e + 1;
  const Vec3 end_e = s.position[e] + s.half_length[e] * axis[e];
  const Vec3 end_f = s.position[f] - s.half_length[f] * axis[f];
  return Capsule{0.5 * (end_e + end_f), axis[e], 0.0, 0.5 * (s.radius[e] + s.radius[f])};
}

/// The joint sphere's motion: the mean velocity of the two joint ends, the mean angular
/// velocity and mass of the two elements.
inline void joint_motion(const ElementStore& s, const std::vector<Vec3>& axis, std::size_t e,
                         Vec3& velocity, Vec3& angular_velocity, double& mass) {
  const std::size_t f = e + 1;
  const Vec3 lever_e = s.half_length[e] * axis[e], lever_f = -s.half_length[f] * axis[f];
  velocity = 0.5 * ((s.velocity[e] + s.angular_velocity[e].cross(lever_e)) +
                    (s.velocity[f] + s.angular_velocity[f].cross(lever_f)));
  angular_velocity = 0.5 * (s.angular_velocity[e] + s.angular_velocity[f]);
  mass = 0.5 * (s.mass[e] + s.mass[f]);
}

/// The two bodies of term t: its joint sphere, and the element or the other joint sphere.
inline std::array<Capsule, 2> term_bodies(const ElementStore& s, const std::vector<Vec3>& axis,
                                          const JointTerm& t) {
  return {joint_sphere(s, axis, t.joint_i),
          t.both_joints ? joint_sphere(s, axis, t.j) : contact_capsule(s, axis[t.j], t.j)};
}

/// Whether the bodies of a term touch; fills g when they do. Body a is a sphere: the
/// distance of its centre to b's axis decides before the full geometry is computed (most
/// listed terms are apart).
inline bool term_touching(const std::array<Capsule, 2>& bodies, ContactGeometry& g) {
  const Capsule &a = bodies[0], &b = bodies[1];
  const double reach = a.radius + b.half_length + b.radius;
  if ((a.centre - b.centre).squaredNorm() > reach * reach) return false;
  if (b.half_length > 0.0 && !(distance_to_axis(b, a.centre) < a.radius + b.radius)) return false;
  return touching_geometry(a, b, g);
}

template <class Model>
void JointContacts::compute(ElementStore& s, const std::vector<Vec3>& axis, const Model& model,
                            double dt) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(terms_.size());
  results_.evaluate(parallel_worth(n), [&](std::size_t k, Result& out) FIBERDEM_ALWAYS_INLINE {
    const JointTerm& t = terms_[k];
    ContactGeometry g;
    if (!term_touching(term_bodies(s, axis, t), g)) {
      touching_[k] = 0;
      return false;
    }
    Vec3 v_a, w_a, v_b, w_b;
    double m_a, m_b;
    joint_motion(s, axis, t.joint_i, v_a, w_a, m_a);
    if (t.both_joints) {
      joint_motion(s, axis, t.j, v_b, w_b, m_b);
    } else {
      v_b = s.velocity[t.j];
      w_b = s.angular_velocity[t.j];
      m_b = s.mass[t.j];
    }
    const PairState state = touching_[k] ? state_[k] : PairState{};
    const RelativeMotion motion = relative_motion(g, v_a, w_a, v_b, w_b);
    const double m_eff = m_a * m_b / (m_a + m_b);
    const auto r = tracking_ ? model.template force<true>(g, motion, state, m_eff, dt)
                             : model.force(g, motion, state, m_eff, dt);
    state_[k] = r.state;
    touching_[k] = 1;
    out.force_i = t.weight() * r.force_on_i;
    out.moment_i = g.lever_i.cross(out.force_i);
    out.moment_j = g.lever_j.cross(Vec3(-out.force_i));
    if (tracking_) {
      damped_[k] = r.damped;
      slipped_[k] = r.slipped;
    }
    return true;
  });
  gather(s, axis);
}

template <class Model>
double JointContacts::elastic_energy(const ElementStore& s, const std::vector<Vec3>& axis,
                                     const Model& model) const {
  double u = 0.0;
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    if (!touching_[k]) continue;
    ContactGeometry g;
    if (term_touching(term_bodies(s, axis, terms_[k]), g))
      u += terms_[k].weight() * model.elastic_energy(g, state_[k]);
  }
  return u;
}

}  // namespace fiberdem
