#include "core/element_store.h"

#include <algorithm>

#include "core/capsule.h"

namespace fiberdem {

std::size_t ElementStore::add_element(const Vec3& x, const Quat& q, double r, double half,
                                      double density) {
  const CapsuleMass m = capsule_mass(density, r, 2.0 * half);
  position.push_back(x);
  orientation.push_back(q.normalized());
  axis.push_back(body_axis(orientation.back()));
  velocity.push_back(Vec3::Zero());
  angular_velocity.push_back(Vec3::Zero());
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  radius.push_back(r);
  half_length.push_back(half);
  mass.push_back(m.mass);
  inertia_axial.push_back(m.inertia_axial);
  inertia_transverse.push_back(m.inertia_transverse);
  fiber.push_back(static_cast<std::int32_t>(fiber_count()));
  id.push_back(static_cast<std::int64_t>(position.size() - 1));
  fixed.push_back(0);
  if (has_external_loads()) {
    external_force.push_back(Vec3::Zero());
    external_torque.push_back(Vec3::Zero());
  }
  return position.size() - 1;
}

void ElementStore::reserve(std::size_t n) {
  position.reserve(n);
  orientation.reserve(n);
  axis.reserve(n);
  velocity.reserve(n);
  angular_velocity.reserve(n);
  force.reserve(n);
  torque.reserve(n);
  radius.reserve(n);
  half_length.reserve(n);
  mass.reserve(n);
  inertia_axial.reserve(n);
  inertia_transverse.reserve(n);
  fiber.reserve(n);
  id.reserve(n);
  fixed.reserve(n);
}

void ElementStore::enable_external_loads() {
  if (has_external_loads()) return;
  external_force.assign(size(), Vec3::Zero());
  external_torque.assign(size(), Vec3::Zero());
}

void ElementStore::end_fiber() {
  if (size() > first.back()) first.push_back(size());
}

void ElementStore::update_axes() {
  axis.resize(orientation.size());
  for (std::size_t i = 0; i < orientation.size(); ++i)
    axis[i] = body_axis(orientation[i]);
}

void ElementStore::clear_forces() {
  std::fill(force.begin(), force.end(), Vec3::Zero());
  std::fill(torque.begin(), torque.end(), Vec3::Zero());
}

Vec3 spin_momentum(const ElementStore& s, std::size_t i) {
  // I_lab w = I_t w + (I_a - I_t)(a.w) a for an axisymmetric body with axis a.
  const Vec3& a = s.axis[i];
  const Vec3& w = s.angular_velocity[i];
  return s.inertia_transverse[i] * w +
         (s.inertia_axial[i] - s.inertia_transverse[i]) * a.dot(w) * a;
}

double kinetic_energy(const ElementStore& s) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    e += 0.5 * s.mass[i] * s.velocity[i].squaredNorm();
    e += 0.5 * s.angular_velocity[i].dot(spin_momentum(s, i));
  }
  return e;
}

Vec3 linear_momentum(const ElementStore& s) {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < s.size(); ++i)
    p += s.mass[i] * s.velocity[i];
  return p;
}

Vec3 angular_momentum(const ElementStore& s) {
  Vec3 l = Vec3::Zero();
  for (std::size_t i = 0; i < s.size(); ++i)
    l += s.position[i].cross(s.mass[i] * s.velocity[i]) + spin_momentum(s, i);
  return l;
}

}  // namespace fiberdem
