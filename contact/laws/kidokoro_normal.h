// Normal elastic force between capsules: Hertz by contact pattern (Kidokoro et al.),
// capped by the line contact of near-parallel cylinders. docs/contact-physics.md, "Normal elastic
// force".
//
// Hertz branch (published form; the radii are ours, see relative_curvature.h):
//   F_H = (4/3) E* sqrt(R*) delta^(3/2),   R* = c(q)^2 R_e,   R_e = 1/sqrt(K_min K_max)
// where K_min <= K_max are the principal relative curvatures at the contact point and
// c(q), q = K_max/K_min, is the elliptical-contact factor of elliptic_hertz.h (c = 1 for
// a circular contact; HertzForm::equivalent_sphere sets c = 1 always). R_e reproduces the
// patterns of physics.md exactly in their limits:
//   end cap - end cap         R_e = r_i r_j/(r_i + r_j)                       (q = 1)
//   end cap - cylinder side   R_e = sqrt(R' R''), R' = r_i r_j/(r_i + r_j), R'' = r_cap
//   side - side at angle th   R_e = sqrt(r_i r_j)/sin(th)   (= r/sin(th) for equal radii)
// and blends between them continuously as the contact slides over a cap seam.
// Line branch, for cylinders near parallel, where R_e grows without bound: a line load
// (pi/4) E* depth(x) per unit length, summed along the interpenetration chord,
//   F_L = (pi/4) E* int depth dx = (pi/4) E* l delta   for a uniform depth,
// int depth dx = ContactGeometry::line_depth_integral, l = line_length (the overlap of
// the axes plus what the caps add, see segment_segment.h). Integrating the depth instead
// of taking l times the largest depth keeps a slightly tilted pair (deeper at one end)
// from gaining force it does not have.
// The force is F_n = min(F_H, F_L). Both are continuous in the configuration, so the
// minimum is too: no jump as the crossing angle goes to zero or through zero, none when
// the contact changes pattern. For an ellipse that fits on the cylinders, the chord is
// its interpenetration length 2 sqrt(2 delta/K_min) with a parabolic depth, so
// F_L/F_H = (pi sqrt(2)/4) q^(1/4)/c(q) >= 1.11 (the minimum, at q = 1), and the minimum
// picks the line branch only where the ends cut the ellipse short. Why c(q): with c = 1
// the elongated Hertz force is so small (x1/3 at 1 degree) that for the paper's elements
// (Lc = 2.4 d, delta = 0.01 r) it stays below the cut-short line force down to 0.07
// degrees, although the ellipse overruns the element below 4.8 degrees; with c(q) the
// switch comes at 0.8 degrees (numbers in docs/contact-physics.md).
//
// Also returned, for the other laws:
//   S_n = dF_n/d(delta): (3/2) F_n/delta = 2 E* a on the Hertz branch, (pi/4) E* l on the
//     line branch (a uniform approach deepens every point of the chord by d(delta); the
//     chord's growth adds nothing to first order, the depth is zero at its ends);
//   a = 3 F_n/(4 E* delta): the Hertz contact radius sqrt(R* delta) on the Hertz branch,
//     (3 pi/16) l for a uniform line. Defined from the force so that it is continuous at
//     the branch switch; Mindlin's k_t = 8 G* a is then continuous too.
// 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j (a rigid wall has E_j = infinity).
#pragma once

#include <cmath>
#include <limits>
#include <numbers>

#include "contact/contact_geometry.h"
#include "contact/contact_material.h"
#include "contact/laws/elliptic_hertz.h"
#include "contact/laws/normal_force.h"

namespace fiberdem {

struct KidokoroNormal {
  enum class HertzForm {
    elliptical,         ///< Hertz's elliptical-contact solution (default)
    equivalent_sphere,  ///< the circle of radius R_e = sqrt(R' R'') (c = 1)
  };

  struct Params {
    double effective_modulus = 0.0;  ///< E*, Pa
    HertzForm form = HertzForm::elliptical;

    Params() = default;
    explicit Params(const ContactMaterialPair& m, HertzForm hertz_form = HertzForm::elliptical)
        : effective_modulus(1.0 /
                            ((1.0 - m.poisson_ratio_i * m.poisson_ratio_i) / m.youngs_modulus_i +
                             (1.0 - m.poisson_ratio_j * m.poisson_ratio_j) / m.youngs_modulus_j)),
          form(hertz_form) {}
  };

  Params params;

  KidokoroNormal() = default;
  explicit KidokoroNormal(const Params& p) : params(p) {}

  /// Hertz effective radius R* = c(q)^2 R_e of the contact, m; +infinity for exactly
  /// parallel cylinders.
  double effective_radius(const ContactGeometry& g) const {
    const double product = g.curvature_min * g.curvature_max;
    if (!(product > 0.0)) return std::numeric_limits<double>::infinity();
    // Isotropic K (spheres, end caps, walls): q = 1 gives c = 1 exactly (either form), and in
    // binary floating point the square root of a rounded square is the number itself
    // (sqrt(fl(K K)) = K for K > 0 whose square neither overflows nor underflows, i.e. any
    // radius between 1e-150 and 1e150 m), so c c / sqrt(K K) is 1/K: the same bits without
    // the ratio, the factor and the root (tested).
    if (g.curvature_min == g.curvature_max) return 1.0 / g.curvature_min;
    const double c = params.form == HertzForm::elliptical
                         ? elliptic_hertz_factor(g.curvature_max / g.curvature_min)
                         : 1.0;
    return c * c / std::sqrt(product);
  }

  /// Always inlined: it runs once per touching contact inside the pair, joint and wall loops
  /// (ContactModel::force, itself inlined there), where the geometry then stays in registers.
  [[gnu::always_inline]] inline NormalForce force(const ContactGeometry& g) const {
    NormalForce out;
    if (!g.touching || !(g.overlap > 0.0)) return out;
    const double e_star = params.effective_modulus, delta = g.overlap;
    const double line = 0.25 * std::numbers::pi * e_star * g.line_depth_integral;
    const double r_star = effective_radius(g);
    const double hertz = (4.0 / 3.0) * e_star * std::sqrt(r_star) * delta * std::sqrt(delta);
    if (hertz <= line) {
      out.force = hertz;
      out.contact_radius = std::sqrt(r_star * delta);
      out.stiffness = 2.0 * e_star * out.contact_radius;
    } else {
      out.force = line;
      out.line_contact = true;
      out.contact_radius = 3.0 * line / (4.0 * e_star * delta);
      out.stiffness = 0.25 * std::numbers::pi * e_star * g.line_length;
    }
    out.effective_radius = out.contact_radius * out.contact_radius / delta;
    return out;
  }

  /// Elastic energy stored at the overlap delta of force(): the potential of the branch
  /// that is active, (2/5) F_n delta on the Hertz branch ((8/15) E* sqrt(R*) delta^(5/2))
  /// and (1/2) F_n delta on the line branch (a linear spring at uniform depth). Exact while
  /// R* and the chord stay as they are; the energy balance (docs/physics.md) measures what
  /// their change with the configuration leaves over.
  static double energy(const NormalForce& f, double delta) {
    return (f.line_contact ? 0.5 : 0.4) * f.force * delta;
  }
};

}  // namespace fiberdem
