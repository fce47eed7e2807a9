// Tangential force: Mindlin's no-slip stiffness with a history spring and a Coulomb
// limit. docs/contact-physics.md, "Tangential force".
//
//   1/G* = 2 (2 - nu_i)(1 + nu_i)/E_i + 2 (2 - nu_j)(1 + nu_j)/E_j
//   k_t  = 8 G* a,    a = NormalForce::contact_radius (sqrt(R* delta) on the Hertz branch;
//          on the line branch (3 pi/16) l, which makes k_t = (3 pi/2) G* l there. physics.md
//          suggests pi G* l; that value is 4 (G*/E*) S_n, the same ratio Hertz has, but it
//          jumps by 3/2 where F_n switches branches, and a jump of k_t at a stretched
//          spring creates energy. Our a is continuous wherever F_n is.)
// Each step, with xi the spring (displacement of j relative to i, PairState):
//   1. xi <- transport_spring(xi, n)      (into the current tangent plane, same length)
//   2. xi <- xi + v_t dt                 (v_t from relative_motion.h)
//   3. F_t = -k_t xi                     (force on j; on i it is the opposite)
//   4. if |F_t| > mu f_n: slip. F_t <- mu f_n F_t/|F_t| and xi <- -F_t/k_t, so that the
//      spring holds exactly the force it transmits and a reversal starts elastic again.
//      Otherwise stick: add the damping -2 sqrt(5/6) |beta_e| sqrt(k_t m_eff) v_t and keep
//      the total within mu f_n (scaled back, spring unchanged, if the damping pushes it over).
// f_n is the total (damped, clipped) normal force passed in by ContactModel; beta_e is the
// closed-form Tsuji coefficient of the restitution, unclipped: the clip calibration of
// TsujiDamping fits the normal restitution, which the tangential damping does not set.
// The law returns the new PairState; it never mutates its inputs.
#pragma once

#include <cmath>

#include "contact/contact_geometry.h"
#include "contact/contact_material.h"
#include "contact/laws/normal_force.h"
#include "contact/laws/tsuji_damping.h"
#include "contact/pair_state.h"
#include "contact/relative_motion.h"
#include "contact/spring_transport.h"

namespace fiberdem {

struct TangentialForce {
  Vec3 force = Vec3::Zero();  ///< F_t on j, N (in the tangent plane)
  PairState state;            ///< the spring after this step
  double stiffness = 0.0;     ///< k_t, N/m
  bool sliding = false;       ///< the Coulomb limit was reached
  /// Energy taken out of the contact in this step, J (>= 0 but for the rescaled stick case):
  double damped = 0.0;   ///< by the tangential damping, -F_d . v_t dt
  double slipped = 0.0;  ///< by Coulomb slip: the work in less the spring's gain
};

struct MindlinTangential {
  struct Params {
    double effective_shear_modulus = 0.0;  ///< G*, Pa
    double friction = 0.0;                 ///< mu
    double beta = 0.0;                     ///< closed-form Tsuji beta_e of the restitution (<= 0)

    Params() = default;
    explicit Params(const ContactMaterialPair& m)
        : effective_shear_modulus(
              1.0 /
              (2.0 * (2.0 - m.poisson_ratio_i) * (1.0 + m.poisson_ratio_i) / m.youngs_modulus_i +
               2.0 * (2.0 - m.poisson_ratio_j) * (1.0 + m.poisson_ratio_j) / m.youngs_modulus_j)),
          friction(m.friction),
          beta(tsuji_beta_closed_form(m.restitution)) {}
  };

  Params params;

  MindlinTangential() = default;
  explicit MindlinTangential(const Params& p) : params(p) {}

  /// normal_force: the total normal force f_n >= 0 (N) that bounds friction. With kEnergy
  /// the result also carries the energy it took (damped, slipped); without, those stay 0
  /// and cost nothing. Always inlined, as KidokoroNormal::force: called out of line, the
  /// geometry, motion and normal force it reads must first be stored to memory (for a
  /// sphere contact, about a third of its instructions).
  template <bool kEnergy = false>
  [[gnu::always_inline]] inline TangentialForce force(
      const ContactGeometry& g, const RelativeMotion& motion, const PairState& state,
      const NormalForce& elastic, double normal_force, double mass_eff, double dt) const {
    TangentialForce out;
    const double k_t = 8.0 * params.effective_shear_modulus * elastic.contact_radius;
    out.stiffness = k_t;
    if (!(k_t > 0.0)) return out;  // no contact area: no spring (state reset)

    const Vec3 carried = transport_spring(state.spring_vector(), g.normal);
    const Vec3 spring = carried + motion.tangential_velocity * dt;
    const Vec3 elastic_force = -k_t * spring;
    const double limit = params.friction * normal_force;
    const double magnitude = elastic_force.norm();
    if (magnitude > limit) {
      out.sliding = true;
      out.force = magnitude > 0.0 ? Vec3(elastic_force * (limit / magnitude)) : Vec3::Zero();
      const Vec3 cut = -out.force / k_t;
      out.state = PairState::with_spring(cut);
      // What the relative motion put in, -F_t . v_t dt, less what the spring gained. (Not the
      // trial spring's energy less the cut one's: a trial step k_t v_t dt far above the limit
      // would count energy that no force ever delivered.)
      if constexpr (kEnergy)
        out.slipped = -out.force.dot(motion.tangential_velocity) * dt -
                      0.5 * k_t * (cut.squaredNorm() - carried.squaredNorm());
      return out;
    }
    out.state = PairState::with_spring(spring);
    const double damping = -2.0 * std::sqrt(5.0 / 6.0) * params.beta * std::sqrt(k_t * mass_eff);
    out.force = elastic_force - damping * motion.tangential_velocity;
    const double total = out.force.norm();
    if (total > limit) out.force *= limit / total;
    // The force on j beyond the spring's does work (F_t - F_e) . v_t on the bodies.
    if constexpr (kEnergy)
      out.damped = -(out.force - elastic_force).dot(motion.tangential_velocity) * dt;
    return out;
  }

  /// Elastic energy of the spring of `state` at the contact radius of `elastic`,
  /// k_t |xi|^2 / 2, J.
  double energy(const NormalForce& elastic, const PairState& state) const {
    const double k_t = 8.0 * params.effective_shear_modulus * elastic.contact_radius;
    return k_t > 0.0 ? 0.5 * k_t * state.spring_vector().squaredNorm() : 0.0;
  }
};

}  // namespace fiberdem
