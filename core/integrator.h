// Time integration, docs/physics.md, "Time integration".
//
// One step is the symmetric (Strang) splitting
//     kick(dt/2)  ->  drift(dt)  ->  forces  ->  kick(dt/2)
// Translation: velocity Verlet. Rotation: the kick adds dt/2 * torque to the lab-frame
// angular momentum L; the drift is the *exact* torque-free motion of an axisymmetric
// rigid body over dt (a symmetric top):
//     q(dt) = R(L_hat, |L| dt / I_t) * R(a, (1/I_a - 1/I_t)(a.L) dt) * q(0)
// Each piece is the exact flow of part of the Hamiltonian, so the composition is
// symplectic and time-reversible; torque-free rotation conserves L and the kinetic
// energy to round-off and precesses at exactly |L|/I_t. A sphere (I_a = I_t) just
// rotates about L. Fixed elements are skipped and keep zero velocity.
//
// Each piece is written once, for one element (kick_element, drift_element,
// add_body_forces_element): they read and write element i only, so a caller may run
// several of them in one loop over the elements (one parallel region) with the same
// result as in separate loops. kick(), drift() and add_body_forces() are those loops.
#pragma once

#include "core/element_store.h"

namespace fiberdem {

namespace detail {

// w = I_lab^-1 L for an axisymmetric body: L/I_t + (1/I_a - 1/I_t)(a.L) a.
inline Vec3 angular_velocity_from_momentum(const Vec3& a, const Vec3& l, double ia, double it) {
  return l / it + (1.0 / ia - 1.0 / it) * a.dot(l) * a;
}

inline Vec3 momentum_from_angular_velocity(const Vec3& a, const Vec3& w, double ia, double it) {
  return it * w + (ia - it) * a.dot(w) * a;
}

}  // namespace detail

/// v += h f/m and L += h T (then w = I_lab^-1 L) for element i if it is free.
inline void kick_element(ElementStore& s, std::ptrdiff_t i, double h) {
  if (s.fixed[i]) return;
  s.velocity[i] += (h / s.mass[i]) * s.force[i];
  const double ia = s.inertia_axial[i], it = s.inertia_transverse[i];
  if (ia == it) {  // isotropic (a sphere): w = L/I, no axis needed; the same bits
    s.angular_velocity[i] += (h * s.torque[i]) / it;
    return;
  }
  const Vec3& a = s.axis[i];
  // w += I_lab^-1 (h T): the same as L += h T, w = I_lab^-1 L, but without the round trip
  // w -> L -> w, whose rounded constants (1/I_a - 1/I_t vs I_a - I_t) bias the axial
  // component by a fixed few ulps per step (a steady 3e-15/step energy drift when T = 0).
  s.angular_velocity[i] += detail::angular_velocity_from_momentum(a, h * s.torque[i], ia, it);
}

/// x += dt v and the exact free rotation of q over dt for element i if it is free; the
/// stored axis follows the orientation.
inline void drift_element(ElementStore& s, std::ptrdiff_t i, double dt) {
  if (s.fixed[i]) return;
  s.position[i] += dt * s.velocity[i];
  const Vec3& w = s.angular_velocity[i];
  if (w.squaredNorm() == 0.0) return;
  const Quat& q = s.orientation[i];
  const double ia = s.inertia_axial[i], it = s.inertia_transverse[i];
  if (ia == it) {
    // Isotropic: L = I w is fixed in space and the body turns about it at |w|; the general
    // path below with its zero spin term, without the axis and the identity rotation.
    const Quat precession = quat_from_rotation_vector((dt / it) * (it * w));
    s.orientation[i] = (precession * q).normalized();
    s.axis[i] = body_axis(s.orientation[i]);
    s.angular_velocity[i] = precession * w;
    return;
  }
  const Vec3 a = s.axis[i];  // of q, before the update below
  const Vec3 l = detail::momentum_from_angular_velocity(a, w, ia, it);
  // Spin about the body axis, then rigid precession of the whole body about L.
  const Quat spin = quat_from_rotation_vector(((1.0 / ia - 1.0 / it) * a.dot(l) * dt) * a);
  const Quat precession = quat_from_rotation_vector((dt / it) * l);
  const Quat q_new = (precession * spin * q).normalized();
  s.orientation[i] = q_new;
  s.axis[i] = body_axis(q_new);
  // L is constant during the free flow and w = L/I_t + (1/I_a - 1/I_t)(a.L) a, so the new
  // w is the old one rotated by the precession (exact; recomputing it from L and the new
  // axis would add the biased round trip described in kick_element()).
  s.angular_velocity[i] = precession * w;
}

/// Adds element i's constant loads, gravity m g, and global viscous damping -gamma m v,
/// -gamma I_lab w (gamma in 1/s) to its force and torque.
inline void add_body_forces_element(ElementStore& s, std::ptrdiff_t i, const Vec3& gravity,
                                    double gamma) {
  const bool loads = s.has_external_loads();
  // Without loads, a zero vector in their place: the same arithmetic (and bits).
  Vec3 f = (loads ? s.external_force[i] : Vec3::Zero()) + s.mass[i] * gravity;
  Vec3 t = loads ? s.external_torque[i] : Vec3::Zero();
  if (gamma != 0.0) {
    f -= gamma * s.mass[i] * s.velocity[i];
    t -= gamma * spin_momentum(s, static_cast<std::size_t>(i));
  }
  s.force[i] += f;
  s.torque[i] += t;
}

/// kick_element() for every element.
void kick(ElementStore& store, double h);

/// drift_element() for every element.
void drift(ElementStore& store, double dt);

/// add_body_forces_element() for every element.
void add_body_forces(ElementStore& store, const Vec3& gravity, double global_damping);

/// Sets velocity and angular velocity of fixed elements to zero.
void hold_fixed(ElementStore& store);

}  // namespace fiberdem
