// Normal elastic force between capsules: Hertz by contact pattern (Kidokoro et al.),
// capped by the line contact of near-parallel cylinders. physics.md section 3.2.
//
// Hertz branch (published form; the radii are ours, see relative_curvature.h):
//   F_H = (4/3) E* sqrt(R*) delta^(3/2),   R* = 1/sqrt(K_min K_max)
// where K_min, K_max are the principal relative curvatures at the contact point. They
// reproduce the four patterns of physics.md exactly in their limits:
//   end cap - end cap         R* = r_i r_j/(r_i + r_j)
//   end cap - cylinder side   R* = sqrt(R' R''), R' = r_i r_j/(r_i + r_j), R'' = r_cap
//   side - side at angle th   R* = sqrt(r_i r_j)/sin(th)    (= r/sin(th) for equal radii)
// and blend between them continuously as the contact slides over a cap seam.
// Line branch, for cylinders near parallel, where R* grows without bound:
//   F_L = (pi/4) E* l delta,   l = ContactGeometry::line_length
// (the interpenetration chord: the overlap of the axes plus the cap ends, see
// segment_segment.h).
// The force is F_n = min(F_H, F_L). Both are continuous in the configuration, so the
// minimum is too: no jump as the crossing angle goes to zero or through zero, none when
// the contact changes pattern. The minimum picks the line branch only where the Hertz
// ellipse would be longer than the cylinders can hold it: for an untruncated ellipse
// F_L/F_H = (3 pi sqrt(2)/8)(K_max/K_min)^(1/4) >= 1.67, so the cap never acts on
// crossing, end-side or end-end contacts.
//
// Also returned, for the other laws:
//   S_n = dF_n/d(delta): 2 E* a on the Hertz branch, (pi/4) E* l on the line branch
//     (l taken as fixed; its own delta dependence is of order sqrt(r delta)/l);
//   a = 3 F_n/(4 E* delta): the Hertz contact radius sqrt(R* delta) on the Hertz branch,
//     (3 pi/16) l on the line branch. Defined from the force so that it is continuous at
//     the branch switch; Mindlin's k_t = 8 G* a is then continuous too.
// 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j (a rigid wall has E_j = infinity).
#pragma once

#include <cmath>
#include <limits>
#include <numbers>

#include "contact/contact_geometry.h"
#include "contact/contact_material.h"
#include "contact/laws/normal_force.h"

namespace fiberdem {

struct KidokoroNormal {
  struct Params {
    double effective_modulus = 0.0;  ///< E*, Pa

    Params() = default;
    explicit Params(const ContactMaterialPair& m)
        : effective_modulus(1.0 /
                            ((1.0 - m.poisson_ratio_i * m.poisson_ratio_i) / m.youngs_modulus_i +
                             (1.0 - m.poisson_ratio_j * m.poisson_ratio_j) / m.youngs_modulus_j)) {}
  };

  Params params;

  KidokoroNormal() = default;
  explicit KidokoroNormal(const Params& p) : params(p) {}

  /// Hertz effective radius R* of the contact, m; +infinity for exactly parallel cylinders.
  static double effective_radius(const ContactGeometry& g) {
    const double product = g.curvature_min * g.curvature_max;
    return product > 0.0 ? 1.0 / std::sqrt(product) : std::numeric_limits<double>::infinity();
  }

  NormalForce force(const ContactGeometry& g) const {
    NormalForce out;
    if (!g.touching || !(g.overlap > 0.0)) return out;
    const double e_star = params.effective_modulus, delta = g.overlap;
    const double line = 0.25 * std::numbers::pi * e_star * g.line_length * delta;
    const double product = g.curvature_min * g.curvature_max;
    // sqrt(R*) = (K_min K_max)^(-1/4); F_H compared with F_L without forming R*, which
    // is unbounded for parallel cylinders.
    const double hertz = product > 0.0 ? (4.0 / 3.0) * e_star * delta * std::sqrt(delta) /
                                             std::sqrt(std::sqrt(product))
                                       : std::numeric_limits<double>::infinity();
    if (hertz <= line) {
      out.force = hertz;
      out.contact_radius = std::sqrt(delta / std::sqrt(product));
      out.stiffness = 2.0 * e_star * out.contact_radius;
    } else {
      out.force = line;
      out.line_contact = true;
      out.contact_radius = 3.0 * std::numbers::pi / 16.0 * g.line_length;
      out.stiffness = 0.25 * std::numbers::pi * e_star * g.line_length;
    }
    out.effective_radius = out.contact_radius * out.contact_radius / delta;
    return out;
  }
};

}  // namespace fiberdem
