// Local shape of the gap between two capsule surfaces at a contact point, for Hertz.
//
// Near a contact point the gap between two smooth surfaces is h = x^T K x / 2 in the
// tangent plane, K = K_i + K_j the sum of their curvature tensors (Johnson, Contact
// Mechanics, ch. 4). Hertz theory then gives F = (4/3) E* sqrt(R*) delta^(3/2) with
// R* = 1/sqrt(det K) (the equivalent-sphere radius sqrt(R' R'') of the contact ellipse).
//
// A capsule surface has curvature 1/r across its axis everywhere, and along its axis
// 0 on the cylinder and 1/r on an end cap. Its tensor at a point with unit normal n is
//   K = (1/r) P - (1 - w)(1/r) p p^T,   P = I - n n^T,  p = axis - (axis.n) n,
// with w the cap weight: 0 on the cylinder side, 1 on a cap (there p no longer matters,
// the cap is a sphere). Evaluated with w in between, the tensor blends continuously from
// the cylinder to the cap, which is what keeps the normal force continuous when a
// contact slides over the seam. The four contact patterns of Kidokoro et al. are the
// limits of det K:
//   end-end   (w_i = w_j = 1):     R* = r_i r_j / (r_i + r_j)
//   end-side  (w_i = 1, w_j = 0):  R* = sqrt(R' r_i), R' = r_i r_j / (r_i + r_j)
//   side-side (w = 0, axes at theta): R* = sqrt(r_i r_j) / sin(theta)  (r/sin(theta) for equal r)
#pragma once

#include <algorithm>
#include <cmath>

#include "core/vec.h"

namespace fiberdem {

/// Half-width of the axial window over which the cap weight blends, as a fraction of the
/// radius. A Hertz patch on these elements has a semi-axis sqrt(R* delta) of a few percent
/// to ~10 % of r at the overlaps of a packing; r/4 spans that with some room, so that
/// the stiffness change at the seam is spread over more than one patch width.
inline constexpr double kCapBlendWidth = 0.25;

/// Cap weight of a capsule (half_length h, radius r) at axial coordinate zeta of the
/// contact point (measured from the centre along the axis): the fraction of the window
/// [zeta - b, zeta + b], b = kCapBlendWidth r, that lies beyond the cylinder [-h, h].
/// 0 well inside the cylinder, 1/2 on the seam, 1 on the cap and for a sphere (h = 0).
inline double cap_weight(double zeta, double half_length, double radius) {
  const double b = kCapBlendWidth * radius;
  if (zeta - b >= -half_length && zeta + b <= half_length) return 0.0;  // exactly, not ~1e-16
  const double inside =
      std::max(0.0, std::min(zeta + b, half_length) - std::max(zeta - b, -half_length));
  return std::clamp(1.0 - inside / (2.0 * b), 0.0, 1.0);
}

struct RelativeCurvature {
  double min = 0.0, max = 0.0;           ///< principal values of K, 1/m (0 <= min <= max)
  Vec3 major_direction = Vec3::UnitX();  ///< unit, in the tangent plane, along which K = min
};

/// Any unit vector normal to the unit vector n, chosen by a fixed rule (deterministic).
inline Vec3 any_perpendicular(const Vec3& n) {
  const Vec3 helper = std::abs(n.x()) < 0.7 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(helper).normalized();
}

/// The parts of K that do not depend on the cap weights (the normal, the axes, the radii):
/// set up once per contact, evaluated at the cap weights of x0 and, when they differ, of the
/// contact point (relative_curvature below, the same arithmetic in the same order).
///
/// No tangent basis is needed: M = c_i p_i p_i^T + c_j p_j p_j^T (below) acts on the plane
/// spanned by p_i and p_j, where in coefficients (alpha, beta) of alpha p_i + beta p_j it is
/// the 2x2 matrix [[A, c_i P_ij], [c_j P_ij, B]], A = c_i P_ii, B = c_j P_jj, with the Gram
/// entries P_ii = |p_i|^2 = 1 - (axis_i.n)^2, P_jj, P_ij = p_i.p_j = axis_i.axis_j - (axis_i.n)
/// (axis_j.n). Its trace is A + B, its determinant c_i c_j (P_ii P_jj - P_ij^2) = c_i c_j
/// ((axis_i x axis_j).n)^2, and the gap of its eigenvalues is
///   spread = sqrt((A + B)^2 - 4 det) = sqrt((A - B)^2 + 4 c_i c_j P_ij^2),
/// a sum of squares (no cancellation near isotropy, where A = B and P_ij = 0). The eigenvector
/// of the larger eigenvalue mu = (A + B + spread)/2 is, from either row of the matrix,
/// (c_i P_ij) p_i + (mu - A) p_j or (mu - B) p_i + (c_j P_ij) p_j.
struct CurvatureFrame {
  double k_i = 0.0, k_j = 0.0, k_sum = 0.0;
  double a_i = 0.0, a_j = 0.0;                  // axis.n
  double p_ii = 0.0, p_jj = 0.0, p_ij = 0.0;    // Gram entries of p_i, p_j
  double cross_n = 0.0;                         // (axis_i x axis_j).n
  Vec3 p_i = Vec3::Zero(), p_j = Vec3::Zero();  // the axes projected on the tangent plane
  Vec3 normal = Vec3::UnitZ();

  /// axis_cross = axis_i x axis_j.
  CurvatureFrame(const Vec3& n, const Vec3& axis_i, double radius_i, const Vec3& axis_j,
                 double radius_j, const Vec3& axis_cross)
      : normal(n) {
    k_i = 1.0 / radius_i;
    k_j = 1.0 / radius_j;
    k_sum = k_i + k_j;
    a_i = axis_i.dot(normal);
    a_j = axis_j.dot(normal);
    p_i = axis_i - a_i * normal;
    p_j = axis_j - a_j * normal;
    p_ii = (1.0 - a_i) * (1.0 + a_i);
    p_jj = (1.0 - a_j) * (1.0 + a_j);
    p_ij = axis_i.dot(axis_j) - a_i * a_j;
    cross_n = axis_cross.dot(normal);
  }

  /// K at cap weights w_i, w_j; with_direction = false leaves major_direction at its
  /// default (for the second evaluation, which needs min and max only).
  [[gnu::always_inline]] RelativeCurvature at(double cap_weight_i, double cap_weight_j,
                                              bool with_direction = true) const {
    // Curvature removed along each axis: K = k_sum P - M, M = c_i p_i p_i^T + c_j p_j p_j^T.
    const double c_i = (1.0 - cap_weight_i) * k_i, c_j = (1.0 - cap_weight_j) * k_j;
    const double a = c_i * p_ii, b = c_j * p_jj;
    const double spread = std::sqrt((a - b) * (a - b) + 4.0 * c_i * c_j * p_ij * p_ij);

    // det K = k_sum (k_sum - tr M) + det M, with k_sum - tr M = sum(w k + c (axis.n)^2) and
    // det M = c_i c_j ((axis_i x axis_j).n)^2: every term >= 0, no cancellation.
    const double trace_gap =
        cap_weight_i * k_i + c_i * a_i * a_i + cap_weight_j * k_j + c_j * a_j * a_j;
    const double det = k_sum * trace_gap + c_i * c_j * cross_n * cross_n;

    RelativeCurvature k;
    k.max = k_sum - 0.5 * (a + b - spread);       // >= k_sum/2 > 0
    k.min = std::clamp(det / k.max, 0.0, k.max);  // round-off can push it past max at q = 1
    if (!with_direction) return k;
    // Of the two eigenvector forms (see above) the longer (the other can vanish); M ~ 0 or
    // isotropic (every direction is principal): any_perpendicular(n), by its fixed rule.
    const double mu = 0.5 * (a + b + spread);
    const double x1 = c_i * p_ij, y1 = mu - a, x2 = mu - b, y2 = c_j * p_ij;
    const double n1 = x1 * x1 * p_ii + 2.0 * x1 * y1 * p_ij + y1 * y1 * p_jj;
    const double n2 = x2 * x2 * p_ii + 2.0 * x2 * y2 * p_ij + y2 * y2 * p_jj;
    if (std::max(n1, n2) > 1e-30 * k_sum * k_sum) {
      k.major_direction = n1 >= n2 ? Vec3((x1 * p_i + y1 * p_j) / std::sqrt(n1))
                                   : Vec3((x2 * p_i + y2 * p_j) / std::sqrt(n2));
    } else {
      k.major_direction = any_perpendicular(normal);
    }
    return k;
  }
};

/// K of two capsule surfaces (radii r_i, r_j, unit axes, cap weights w) at a contact
/// point with unit normal n. Written so that no difference of nearly equal numbers
/// appears in det K: for near-parallel cylinders min ~ sin^2(theta)/r stays accurate.
inline RelativeCurvature relative_curvature(const Vec3& normal, const Vec3& axis_i, double radius_i,
                                            double cap_weight_i, const Vec3& axis_j,
                                            double radius_j, double cap_weight_j) {
  return CurvatureFrame(normal, axis_i, radius_i, axis_j, radius_j, axis_i.cross(axis_j))
      .at(cap_weight_i, cap_weight_j);
}

}  // namespace fiberdem
