// A contact model: a normal law, a damping law and a tangential law, combined at compile
// time and called in a fixed order, with the data each needs passed explicitly:
//
//   1. elastic  = normal.force(geometry)                               (F_n, S_n, a, R*)
//   2. damped   = damping.force(elastic, v_n, m_eff)                   (f_n = max(0, F_n + f_d))
//   3. friction = tangential.force(geometry, motion, state, elastic, f_n, m_eff, dt)
//
// Force on j: f_n n + F_t; force on i: its negative (n points from i to j). Both act at
// the contact point, so the torques lever x F on i and j conserve angular momentum exactly.
// A part is any type with a nested Params constructible from a ContactMaterialPair and the
// const force() above: a new law is one header and one alias, nothing else changes.
// The model is a value (no back-pointers, no shared state): one instance serves all pairs
// and all threads.
#pragma once

#include "contact/contact_geometry.h"
#include "contact/contact_material.h"
#include "contact/dissipation.h"
#include "contact/laws/kidokoro_normal.h"
#include "contact/laws/mindlin_tangential.h"
#include "contact/laws/tsuji_damping.h"
#include "contact/pair_state.h"
#include "contact/relative_motion.h"

namespace fiberdem {

struct ContactResult {
  Vec3 force_on_i = Vec3::Zero();   ///< N; the force on j is its negative
  Vec3 torque_on_i = Vec3::Zero();  ///< lever_i x force_on_i, N m
  Vec3 torque_on_j = Vec3::Zero();  ///< lever_j x (-force_on_i), N m
  PairState state;                  ///< history for the next step (zero when not touching)
  double normal_force = 0.0;        ///< f_n >= 0, N (total, damped and clipped)
  double normal_stiffness = 0.0;    ///< S_n, N/m (for time-step and wall-servo estimates)
  bool sliding = false;             ///< the Coulomb limit was active
  /// Energy the contact took out of the bodies' motion in this step, J (docs/physics.md,
  /// "Energy balance"): normal and tangential damping, and Coulomb slip.
  double damped = 0.0;
  double slipped = 0.0;
};

template <class Normal, class Damping, class Tangential>
struct ContactModel {
  Normal normal;
  Damping damping;
  Tangential tangential;

  ContactModel() = default;
  ContactModel(const Normal& n, const Damping& d, const Tangential& t)
      : normal(n), damping(d), tangential(t) {}
  explicit ContactModel(const ContactMaterialPair& m)
      : normal(typename Normal::Params(m)),
        damping(typename Damping::Params(m)),
        tangential(typename Tangential::Params(m)) {}

  /// mass_eff = m_i m_j/(m_i + m_j) (m_i against a wall); dt = the time step, s.
  /// Always inlined: at its few call sites (the pair, joint and wall passes) the geometry,
  /// motion and result then stay local to the loop instead of going through memory (for
  /// spheres, whose geometry is inline too, about a tenth of a contact's instructions); the
  /// arithmetic is the same, and so are the bits.
  /// With kEnergy the result also carries the energy the contact took in the step
  /// (ContactResult::damped, slipped); without, they stay 0 and cost nothing.
  template <bool kEnergy = false>
  [[gnu::always_inline]] inline ContactResult force(const ContactGeometry& g,
                                                    const RelativeMotion& motion,
                                                    const PairState& state, double mass_eff,
                                                    double dt) const {
    ContactResult r;
    if (!g.touching) return r;
    const NormalForce elastic = normal.force(g);
    const DampedNormal normal_total = damping.force(elastic, motion.normal_velocity, mass_eff);
    const TangentialForce friction = tangential.template force<kEnergy>(
        g, motion, state, elastic, normal_total.total, mass_eff, dt);
    const Vec3 on_j = normal_total.total * g.normal + friction.force;
    r.force_on_i = -on_j;
    r.torque_on_i = g.lever_i.cross(r.force_on_i);
    r.torque_on_j = g.lever_j.cross(on_j);
    r.state = friction.state;
    r.normal_force = normal_total.total;
    r.normal_stiffness = elastic.stiffness;
    r.sliding = friction.sliding;
    // The normal force beyond the elastic one, f_n - F_n (damping and the clip), does work
    // (f_n - F_n) v_n on the bodies.
    if constexpr (kEnergy) {
      r.damped =
          -(normal_total.total - elastic.force) * motion.normal_velocity * dt + friction.damped;
      r.slipped = friction.slipped;
    }
    return r;
  }

  /// Elastic energy stored in a contact of geometry g whose spring is `state` (the state
  /// force() returned for it), J: the normal law's potential plus the tangential spring's.
  double elastic_energy(const ContactGeometry& g, const PairState& state) const {
    if (!g.touching) return 0.0;
    const NormalForce elastic = normal.force(g);
    return normal.energy(elastic, g.overlap) + tangential.energy(elastic, state);
  }
};

/// The default fiber contact model (docs/contact-physics.md, "Composition").
using FiberContactModel = ContactModel<KidokoroNormal, TsujiDamping, MindlinTangential>;

}  // namespace fiberdem
