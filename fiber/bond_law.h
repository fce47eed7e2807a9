// The elastic bond between consecutive elements i and j = i+1 of one fiber,
// docs/physics.md, "Bonds" (Potyondy-Cundall parallel-bond stiffnesses, total form).
//
// Stiffnesses, with bond cross-section A = pi r^2, I = pi r^4/4, J = pi r^4/2 and
// rest centre distance l_b:
//   k_n = E A/l_b   k_t = G A/l_b   k_b = E I/l_b   k_tw = G J/l_b,   G = E/(2(1+nu))
// Damping per mode: c = 2 beta sqrt(m_eff k) (I_eff for the rotational modes).
//
// Deformation in total form from the rest state (exact under rigid motion, no drift):
//   joint points p_i = x_i + h_i a_i, p_j = x_j - h_j a_j   (h = Lc/2, a = unit axis)
//   gap g = p_j - p_i, bond axis n = (a_i + a_j)/|a_i + a_j|, d_n = g.n, d_t = g - d_n n
//   relative rotation q_dev = (q_i^-1 q_j) q0^-1, theta = its rotation vector in the
//   body frame of i; twist = the component along n (in that frame), bending = the rest
//   (evaluated in the lab frame, where theta is q_i theta and n is n: the same vectors
//   rotated, see bond_force).
// Force on i (on j the opposite) and moment on i (on j the opposite):
//   F = k_n d_n n + k_t d_t + c_n v_n + c_t v_t
//   M = q_i (k_b theta_b + k_tw theta_tw) + c_b w_t + c_tw w_n
// where v is the relative velocity of the joint points and w = w_j - w_i, split along
// and across n. F acts at the bond centre c = (p_i + p_j)/2 on both elements, so the
// torques rho x F with rho = c - x cancel exactly in the angular momentum balance
// (physics.md places them at p_i and p_j; the difference is O(|g|) and applying them at
// one point is what makes angular momentum conserved to round-off).
// Axial bond force f_b = F.n, positive in tension.
#pragma once

#include <cmath>
#include <numbers>

#include "core/vec.h"

namespace fiberdem {

struct BondMaterial {
  double youngs_modulus;  ///< Pa
  double poisson_ratio;   ///< -
  double damping_ratio;   ///< beta, 0..1, the same for every mode
};

struct BondParams {
  double stiffness_normal, stiffness_shear;  ///< N/m
  double stiffness_bend, stiffness_twist;    ///< N m/rad
  double damping_normal, damping_shear;      ///< N s/m
  double damping_bend, damping_twist;        ///< N m s/rad
  double rest_length;                        ///< l_b, m
};

/// Stiffness and damping of a bond of radius r and rest length l_b between elements of
/// effective mass m_eff and effective transverse/axial inertia.
inline BondParams make_bond_params(const BondMaterial& mat, double radius, double rest_length,
                                   double mass_eff, double inertia_transverse_eff,
                                   double inertia_axial_eff) {
  const double pi = std::numbers::pi;
  const double e = mat.youngs_modulus, g = e / (2.0 * (1.0 + mat.poisson_ratio));
  const double area = pi * radius * radius;
  const double i_bend = pi * std::pow(radius, 4) / 4.0, j_polar = 2.0 * i_bend;
  BondParams p{};
  p.rest_length = rest_length;
  p.stiffness_normal = e * area / rest_length;
  p.stiffness_shear = g * area / rest_length;
  p.stiffness_bend = e * i_bend / rest_length;
  p.stiffness_twist = g * j_polar / rest_length;
  const double b2 = 2.0 * mat.damping_ratio;
  p.damping_normal = b2 * std::sqrt(mass_eff * p.stiffness_normal);
  p.damping_shear = b2 * std::sqrt(mass_eff * p.stiffness_shear);
  p.damping_bend = b2 * std::sqrt(inertia_transverse_eff * p.stiffness_bend);
  p.damping_twist = b2 * std::sqrt(inertia_axial_eff * p.stiffness_twist);
  return p;
}

/// Kinematic state of the two bonded elements.
struct BondedPair {
  Vec3 position_i, position_j;
  Quat orientation_i, orientation_j;
  Vec3 axis_i, axis_j;  ///< body_axis of the orientations
  Vec3 velocity_i, velocity_j;
  Vec3 angular_velocity_i, angular_velocity_j;
  double half_length_i, half_length_j;
};

struct BondResult {
  Vec3 force_on_i;     ///< N; the force on j is its negative
  Vec3 torque_on_i;    ///< N m, including rho_i x F
  Vec3 torque_on_j;    ///< N m, including rho_j x (-F)
  double axial_force;  ///< f_b = F.n, N, positive in tension
  double energy;       ///< elastic energy stored in the four springs, J
  /// Power the four dampers take out of the relative motion, W (>= 0):
  /// c_n v_n^2 + c_t |v_t|^2 + c_b |w_t|^2 + c_tw |w_n|^2.
  double damping_power;
};

/// Evaluates the bond. rest_rotation is q0 = q_i^-1 q_j in the rest state. With kPower the
/// result also carries damping_power; without, it stays 0 and costs nothing.
template <bool kPower = false>
inline BondResult bond_force(const BondParams& p, const Quat& rest_rotation, const BondedPair& s) {
  const Vec3 &ai = s.axis_i, &aj = s.axis_j;
  const Vec3 pi = s.position_i + s.half_length_i * ai;
  const Vec3 pj = s.position_j - s.half_length_j * aj;
  const Vec3 c = 0.5 * (pi + pj);
  const Vec3 rho_i = c - s.position_i, rho_j = c - s.position_j;
  const Vec3 bisector = ai + aj;
  const double bn = bisector.norm();
  // A joint folded back by 180 degrees has no bisector; the axis of i is then as good as any.
  const Vec3 n = bn > 1e-12 ? Vec3(bisector / bn) : ai;

  const Vec3 gap = pj - pi;
  const double dn = gap.dot(n);
  const Vec3 dt = gap - dn * n;
  const Vec3 v_rel = (s.velocity_j + s.angular_velocity_j.cross(rho_j)) -
                     (s.velocity_i + s.angular_velocity_i.cross(rho_i));
  const double vn = v_rel.dot(n);
  const Vec3 vt = v_rel - vn * n;
  const Vec3 f = (p.stiffness_normal * dn + p.damping_normal * vn) * n + p.stiffness_shear * dt +
                 p.damping_shear * vt;

  // The relative rotation from the rest state, as a lab-frame rotation vector: q_i q_dev
  // q_i^-1 = q_j q0^-1 q_i^-1, whose logarithm is q_i theta (the log map commutes with the
  // rotation of frames). Its split along the lab-frame n and the moment it gives are those
  // of the body-frame theta rotated by q_i, without rotating n into the body frame and the
  // moment back. A rest rotation of exactly 1 (straight rest) multiplies nothing.
  const Quat qj_rest = rest_rotation.coeffs() == Quat::Identity().coeffs()
                           ? s.orientation_j
                           : Quat(s.orientation_j * rest_rotation.conjugate());
  const Vec3 theta = rotation_vector(qj_rest * s.orientation_i.conjugate());
  const Vec3 theta_twist = theta.dot(n) * n;
  const Vec3 theta_bend = theta - theta_twist;
  const Vec3 w_rel = s.angular_velocity_j - s.angular_velocity_i;
  const Vec3 w_n = w_rel.dot(n) * n;
  const Vec3 m = p.stiffness_bend * theta_bend + p.stiffness_twist * theta_twist +
                 p.damping_bend * (w_rel - w_n) + p.damping_twist * w_n;

  BondResult r;
  r.force_on_i = f;
  r.torque_on_i = rho_i.cross(f) + m;
  r.torque_on_j = -rho_j.cross(f) - m;
  r.axial_force = f.dot(n);
  r.energy = 0.5 * (p.stiffness_normal * dn * dn + p.stiffness_shear * dt.squaredNorm() +
                    p.stiffness_bend * theta_bend.squaredNorm() +
                    p.stiffness_twist * theta_twist.squaredNorm());
  r.damping_power = 0.0;
  if constexpr (kPower)
    r.damping_power = p.damping_normal * vn * vn + p.damping_shear * vt.squaredNorm() +
                      p.damping_bend * (w_rel - w_n).squaredNorm() +
                      p.damping_twist * w_n.squaredNorm();
  return r;
}

}  // namespace fiberdem
