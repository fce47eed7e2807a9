#include "core/integrator.h"
#include "core/parallel.h"

namespace fiberdem {

namespace {

// w = I_lab^-1 L for an axisymmetric body: L/I_t + (1/I_a - 1/I_t)(a.L) a.
inline Vec3 angular_velocity_from_momentum(const Vec3& a, const Vec3& l, double ia, double it) {
  return l / it + (1.0 / ia - 1.0 / it) * a.dot(l) * a;
}

inline Vec3 momentum_from_angular_velocity(const Vec3& a, const Vec3& w, double ia, double it) {
  return it * w + (ia - it) * a.dot(w) * a;
}

}  // namespace

void kick(ElementStore& s, double h) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (s.fixed[i]) continue;
    s.velocity[i] += (h / s.mass[i]) * s.force[i];
    const double ia = s.inertia_axial[i], it = s.inertia_transverse[i];
    if (ia == it) {  // isotropic (a sphere): w = L/I, no axis needed; the same bits
      s.angular_velocity[i] += (h * s.torque[i]) / it;
      continue;
    }
    const Vec3& a = s.axis[i];
    // w += I_lab^-1 (h T): the same as L += h T, w = I_lab^-1 L, but without the round trip
    // w -> L -> w, whose rounded constants (1/I_a - 1/I_t vs I_a - I_t) bias the axial
    // component by a fixed few ulps per step (a steady 3e-15/step energy drift when T = 0).
    s.angular_velocity[i] += angular_velocity_from_momentum(a, h * s.torque[i], ia, it);
  }
}

void drift(ElementStore& s, double dt) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (s.fixed[i]) continue;
    s.position[i] += dt * s.velocity[i];
    const Vec3& w = s.angular_velocity[i];
    if (w.squaredNorm() == 0.0) continue;
    const Quat& q = s.orientation[i];
    const double ia = s.inertia_axial[i], it = s.inertia_transverse[i];
    if (ia == it) {
      // Isotropic: L = I w is fixed in space and the body turns about it at |w|; the general
      // path below with its zero spin term, without the axis and the identity rotation.
      const Quat precession = quat_from_rotation_vector((dt / it) * (it * w));
      s.orientation[i] = (precession * q).normalized();
      s.axis[i] = body_axis(s.orientation[i]);
      s.angular_velocity[i] = precession * w;
      continue;
    }
    const Vec3 a = s.axis[i];  // of q, before the update below
    const Vec3 l = momentum_from_angular_velocity(a, w, ia, it);
    // Spin about the body axis, then rigid precession of the whole body about L.
    const Quat spin = quat_from_rotation_vector(((1.0 / ia - 1.0 / it) * a.dot(l) * dt) * a);
    const Quat precession = quat_from_rotation_vector((dt / it) * l);
    const Quat q_new = (precession * spin * q).normalized();
    s.orientation[i] = q_new;
    s.axis[i] = body_axis(q_new);
    // L is constant during the free flow and w = L/I_t + (1/I_a - 1/I_t)(a.L) a, so the new
    // w is the old one rotated by the precession (exact; recomputing it from L and the new
    // axis would add the biased round trip described in kick()).
    s.angular_velocity[i] = precession * w;
  }
}

void add_body_forces(ElementStore& s, const Vec3& gravity, double gamma) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  const bool loads = s.has_external_loads();
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    // Without loads, a zero vector in their place: the same arithmetic (and bits).
    Vec3 f = (loads ? s.external_force[i] : Vec3::Zero()) + s.mass[i] * gravity;
    Vec3 t = loads ? s.external_torque[i] : Vec3::Zero();
    if (gamma != 0.0) {
      f -= gamma * s.mass[i] * s.velocity[i];
      t -= gamma * spin_momentum(s, i);
    }
    s.force[i] += f;
    s.torque[i] += t;
  }
}

void hold_fixed(ElementStore& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.fixed[i]) continue;
    s.velocity[i].setZero();
    s.angular_velocity[i].setZero();
  }
}

}  // namespace fiberdem
