// The structure-of-arrays element store: every per-element quantity is its own
// contiguous array, declared here once. Kernels take these arrays (spans), never
// the store itself where they can avoid it.
//
// Fibers are contiguous index ranges: fiber f owns elements [first[f], first[f+1]),
// and elements i and i+1 of one fiber are bonded. Reordering moves whole fibers.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.h"

namespace fiberdem {

struct ElementStore {
  // Dynamic state, lab frame, SI.
  std::vector<Vec3> position;     ///< centre of the element, m
  std::vector<Quat> orientation;  ///< body -> lab; the body z axis is the element axis
  /// body_axis(orientation[i]), the lab-frame unit axis, bit for bit: derived, stored so that
  /// the kernels of a step (integration, rebuild test, bonds, contacts, walls) read it
  /// instead of rotating e_z by the quaternion each. drift() keeps it with the orientation;
  /// whoever else writes orientation calls update_axes().
  std::vector<Vec3> axis;
  std::vector<Vec3> velocity;          ///< m/s
  std::vector<Vec3> angular_velocity;  ///< rad/s, lab frame
  std::vector<Vec3> force;             ///< N, accumulated each step
  std::vector<Vec3> torque;            ///< N m, accumulated each step, lab frame

  // Per-element constants.
  std::vector<double> radius;              ///< m
  std::vector<double> half_length;         ///< half of the axis segment Lc, m (0 = sphere)
  std::vector<double> mass;                ///< kg
  std::vector<double> inertia_axial;       ///< kg m^2
  std::vector<double> inertia_transverse;  ///< kg m^2
  std::vector<std::int32_t> fiber;         ///< owning fiber index
  std::vector<std::int64_t> id;            ///< stable identity, unchanged by reordering
  std::vector<std::uint8_t> fixed;         ///< 1 = held in place and orientation
  /// Constant applied force (N) and torque (N m). Empty (48 bytes an element saved) until
  /// enable_external_loads(): almost no packing has any.
  std::vector<Vec3> external_force;
  std::vector<Vec3> external_torque;

  /// Fiber ranges: fiber f owns [first[f], first[f+1]). Always holds fiber_count()+1 entries.
  std::vector<std::size_t> first{0};

  std::size_t size() const { return position.size(); }
  std::size_t fiber_count() const { return first.size() - 1; }
  std::size_t fiber_size(std::size_t f) const { return first[f + 1] - first[f]; }

  /// Appends one element with zero velocity and no external load; returns its index.
  /// Elements added after the last end_fiber() form the next fiber; end_fiber() closes it.
  std::size_t add_element(const Vec3& x, const Quat& q, double radius, double half_length,
                          double density);
  void end_fiber();
  /// Room for n elements in every array, before a set-up adds them (no growth copies, no
  /// spare capacity).
  void reserve(std::size_t n);

  bool has_external_loads() const { return !external_force.empty(); }
  /// Sizes external_force/torque to the store, zero-filled, if they are not yet.
  void enable_external_loads();

  /// Sets axis from orientation for every element (after orientations were written other
  /// than by drift(): a loaded checkpoint, a test).
  void update_axes();

  /// Zeroes force and torque of every element.
  void clear_forces();
};

/// Kinetic energy, translational plus rotational, J.
double kinetic_energy(const ElementStore& store);
/// Total linear momentum, kg m/s.
Vec3 linear_momentum(const ElementStore& store);
/// Total angular momentum about the origin (orbital plus spin), kg m^2/s.
Vec3 angular_momentum(const ElementStore& store);
/// Lab-frame angular momentum of element i about its centre: I_lab w.
Vec3 spin_momentum(const ElementStore& store, std::size_t i);

}  // namespace fiberdem
