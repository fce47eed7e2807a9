// Normal damping of Tsuji type, from the coefficient of restitution. physics.md 3.2.
//
//   f_d = 2 sqrt(5/6) beta sqrt(S_n m_eff) v_n,       beta < 0, v_n = v_rel . n
// (v_n < 0 while approaching, so f_d > 0 then: the damping opposes the normal relative
// velocity in both phases), and the total normal force on j is
//   f_n = max(0, F_n + f_d)            (no net attraction; on i it is -f_n n).
// With S_n = 2 E* sqrt(R* delta) the damping grows as delta^(1/4): Tsuji's form, for which
// the restitution of a Hertz impact does not depend on the impact speed.
//
// Which beta. The closed form beta_e = ln e / sqrt(ln^2 e + pi^2) gives the restitution e
// exactly for the *unclipped* damped Hertz spring (to ~1e-6, the closed form is what the
// sqrt(5/6) factor was fitted for). But near the end of an impact the damping term pulls
// (F_n + f_d < 0) and the clip removes that pull, so the bodies leave faster:
// with the closed form, e = 0.3 comes out 0.397, 0.5 -> 0.550, 0.9 -> 0.902. The default
// (Mapping::calibrated) therefore solves, once in the Params constructor, for the beta
// that gives the requested e *with* the clip: the impact in units of its own
// length and time scale is one universal ODE,
//   X'' = -max(0, X^(3/2) + 2 sqrt(5/6) |beta| sqrt(3/2) X^(1/4) X'),  X(0) = 0, X'(0) = 1,
// e = -X'(exit), integrated by RK4 and matched by a safeguarded secant iteration
// (|e(beta) - e| < 1e-9; the integration itself is good to ~3e-6). Mapping::closed_form
// keeps the textbook beta_e for comparison.
// On the line-contact branch the spring is nearly linear and the same beta gives a
// slightly higher restitution (parallel cylinders: 0.3 -> 0.326, 0.5 -> 0.527,
// 0.9 -> 0.908; see docs/contact-physics.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "contact/contact_material.h"
#include "contact/laws/normal_force.h"

namespace fiberdem {

/// Closed-form Tsuji/EDEM coefficient beta_e = ln e / sqrt(ln^2 e + pi^2) (<= 0).
double tsuji_beta_closed_form(double restitution);

/// beta (<= 0) for which a Hertz impact with the clipped damping has restitution e.
double tsuji_beta_calibrated(double restitution);

/// Restitution of a Hertz impact under f_d = 2 sqrt(5/6) beta sqrt(S_n m) v_n, with or
/// without the no-attraction clip (the universal ODE above). For tests and docs.
double hertz_restitution(double beta, bool clip_attraction);

struct DampedNormal {
  double elastic = 0.0;  ///< F_n, N
  double damping = 0.0;  ///< f_d, N (positive = repulsive)
  double total = 0.0;    ///< f_n = max(0, F_n + f_d), N
};

struct TsujiDamping {
  enum class Mapping { calibrated, closed_form };

  struct Params {
    double restitution = 1.0;  ///< e, in (0, 1]
    double beta = 0.0;         ///< the damping coefficient beta (<= 0; 0 for e = 1)

    Params() = default;
    explicit Params(double e, Mapping mapping = Mapping::calibrated)
        : restitution(e),
          beta(mapping == Mapping::calibrated ? tsuji_beta_calibrated(e)
                                              : tsuji_beta_closed_form(e)) {}
    explicit Params(const ContactMaterialPair& m, Mapping mapping = Mapping::calibrated)
        : Params(m.restitution, mapping) {}
  };

  Params params;

  TsujiDamping() = default;
  explicit TsujiDamping(const Params& p) : params(p) {}

  /// Damping and clipped total normal force; normal_velocity = v_rel . n (m/s).
  DampedNormal force(const NormalForce& elastic, double normal_velocity, double mass_eff) const {
    DampedNormal out;
    out.elastic = elastic.force;
    out.damping = 2.0 * std::sqrt(5.0 / 6.0) * params.beta *
                  std::sqrt(elastic.stiffness * mass_eff) * normal_velocity;
    out.total = std::max(0.0, out.elastic + out.damping);
    return out;
  }
};

}  // namespace fiberdem
