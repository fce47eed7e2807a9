// Shared pieces of the validation tests: scene YAML text as a user writes it, a guard that
// runs the tiny validation scenes on one thread, and the closed forms of the discrete
// cantilever (a chain of rigid capsules joined by the bond springs of docs/physics.md, "Bonds").
//
// Geometry of the discrete cantilever (N elements of axis length h, element 0 fixed):
// the bond between elements k-1 and k sits at the joint s_k = (k - 1/2) h measured from the
// centre of element 0, and its bending spring k_b = EI/h stands for the beam segment
// [(k-1) h, k h] between the two element centres. So the clamp is at the centre of element 0
// and the N-1 springs span a = (N-1) h, the distance from that centre to the centre of the
// last element, where a tip load acts. The springs sample the bending moment at the joints:
// the midpoint rule of the integral of (a - s)^2, exact but for -a h^2/12, so
//   delta = F/(EI) (a^3/3 - a h^2/12) + F a/(G A)
// (the last term is the shear spring k_t = GA/h of each joint, Timoshenko with kappa = 1).
// Relative to Euler-Bernoulli F a^3/(3EI): -h^2/(4 a^2) + 3 EI/(G A a^2).
#pragma once

#include <omp.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <string>

#include "core/capsule.h"
#include "core/element_store.h"
#include "core/vec.h"

namespace fiberdem::validation {

/// Prints a measured figure when FIBERDEM_TEST_REPORT is set (docs/validation.md quotes them).
inline void report(const std::string& what, double value) {
  if (std::getenv("FIBERDEM_TEST_REPORT")) std::printf("[report] %s = %.6e\n", what.c_str(), value);
}

/// The validation scenes have 2 to 40 elements, where an OpenMP fork/join per step costs
/// more than the work. The kernels already run serially below their size threshold; this
/// guard keeps the scenes serial whatever that threshold becomes (thread invariance is
/// tested elsewhere). Restores the previous setting.
class SingleThread {
 public:
  SingleThread() : previous_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~SingleThread() { omp_set_num_threads(previous_); }
  SingleThread(const SingleThread&) = delete;
  SingleThread& operator=(const SingleThread&) = delete;

 private:
  int previous_;
};

/// A vector as YAML flow text, full precision.
inline std::string yaml(const Vec3& v) {
  std::ostringstream o;
  o.precision(17);
  o << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return o.str();
}

inline std::string yaml(double x) {
  std::ostringstream o;
  o.precision(17);
  o << x;
  return o.str();
}

/// The nodes of a gently bent free fiber: 10 elements (d = 1 mm, 41 mm long) on the 3-D
/// curve y = s^2/2, z = 0.3 s^2 + s^3 (s in m, centred), bends of ~0.004 rad per joint in
/// two planes. Released with rest: straight it vibrates; free-free first bending mode ~40 Hz.
inline std::string bent_fiber_nodes() {
  std::string nodes;
  const int n = 10;
  const double h = 0.004, r = 0.0005;
  for (int k = 0; k <= n; ++k) {
    const double s = r + k * h - 0.0205;
    nodes += (k ? ", " : "") + yaml(Vec3(s, 0.5 * s * s, 0.3 * s * s + s * s * s));
  }
  return nodes;
}

/// A number for messages, %g.
inline std::string label(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

/// Material and numerics of the validation scenes.
struct SceneMaterial {
  double density = 1261.0;
  double youngs_modulus = 6.35e6;
  double poisson_ratio = 0.45;
  double bond_damping = 0.0;
  double time_step_safety = 0.2;  ///< written as both safeties, bond and contact
};

/// The top of a scene file: experiment, duration, damping, material, numerics, then
/// "scene:\n  fibers:\n" ready for fiber entries.
inline std::string scene_header(const SceneMaterial& m, double duration, double global_damping) {
  return "experiment: scene\nduration: " + yaml(duration) + "\ngravity: [0, 0, 0]\n" +
         "global_damping: " + yaml(global_damping) + "\nmaterial:\n  density: " + yaml(m.density) +
         "\n  youngs_modulus: " + yaml(m.youngs_modulus) +
         "\n  poisson_ratio: " + yaml(m.poisson_ratio) +
         "\n  restitution: 0.5\n  bond_damping: " + yaml(m.bond_damping) +
         "\nnumerics:\n  time_step: auto\n  time_step_safety: " + yaml(m.time_step_safety) +
         "\n  bond_time_step_safety: " + yaml(m.time_step_safety) + "\nscene:\n  fibers:\n";
}

/// The discrete cantilever of N elements, tip-to-tip length L and diameter d (see the top
/// of this file), with the element mass and inertia of core/capsule.h.
struct DiscreteCantilever {
  int elements;
  double length, diameter;
  double youngs_modulus, poisson_ratio, density;

  double radius() const { return 0.5 * diameter; }
  double h() const { return (length - diameter) / elements; }             ///< element axis length
  double a() const { return (elements - 1) * h(); }                       ///< clamp to load point
  double area() const { return std::numbers::pi * radius() * radius(); }  ///< A
  double second_moment() const { return std::numbers::pi * std::pow(radius(), 4) / 4.0; }
  double polar_moment() const { return 2.0 * second_moment(); }
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  double ei() const { return youngs_modulus * second_moment(); }
  /// Mass properties of one element as fiber_builder sets them: the cylinder plus an equal
  /// share of the fiber's two end caps, with the capsule's inertia scaled to that mass.
  CapsuleMass element() const {
    const CapsuleMass c = capsule_mass(density, radius(), h());
    const double cap = 4.0 / 3.0 * std::numbers::pi * std::pow(radius(), 3) / elements;
    const double m = density * (area() * h() + cap);
    return {m, c.inertia_axial * m / c.mass, c.inertia_transverse * m / c.mass};
  }
  /// Mass per unit length of the chain: rho A (1 + 4 r/(3 N h)) (the end caps spread out).
  double line_density() const { return element().mass / h(); }
  /// Length of the continuous beam the chain vibrates like: from the clamp to the end-cap
  /// centre of the last element, (N - 1/2) h (stiffness over a, mass over a + h/2).
  double vibrating_length() const { return a() + 0.5 * h(); }

  double euler_bernoulli_deflection(double force) const {
    return force * std::pow(a(), 3) / (3.0 * ei());
  }
  /// The exact small-load deflection of the chain (midpoint rule plus shear springs).
  double chain_deflection(double force) const {
    return force / ei() * (std::pow(a(), 3) / 3.0 - a() * h() * h() / 12.0) +
           force * a() / (shear_modulus() * area());
  }
  /// Euler-Bernoulli first frequency with the chain's length and line density, Hz.
  double euler_bernoulli_frequency() const {
    const double beta_l = 1.8751040687119611;
    return beta_l * beta_l / (2.0 * std::numbers::pi) *
           std::sqrt(ei() / (line_density() * std::pow(vibrating_length(), 4)));
  }
  /// First bending frequency of the linearised chain, Hz: planar DOFs (deflection y_k,
  /// rotation phi_k) of elements 1..N-1, shear gap g_k = y_k - y_{k-1} - (phi_k + phi_{k-1}) h/2
  /// and bend phi_k - phi_{k-1} at each joint, lumped masses m and rotary inertias I_t.
  double chain_frequency() const {
    const int n = elements - 1;
    const double kb = ei() / h(), kt = shear_modulus() * area() / h();
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(2 * n, 2 * n), m = k;
    for (int j = 1; j < elements; ++j) {
      Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * n), t = g;
      const int y = 2 * (j - 1), p = y + 1;
      g(y) += 1.0;
      g(p) -= 0.5 * h();
      t(p) += 1.0;
      if (j >= 2) {
        g(y - 2) -= 1.0;
        g(p - 2) -= 0.5 * h();
        t(p - 2) -= 1.0;
      }
      k += kt * g * g.transpose() + kb * t * t.transpose();
      m(y, y) = element().mass;
      m(p, p) = element().inertia_transverse;
    }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(k, m, Eigen::EigenvaluesOnly);
    return std::sqrt(solver.eigenvalues()(0)) / (2.0 * std::numbers::pi);
  }
  /// First transverse angular frequency used to set damping and durations, rad/s.
  double omega1() const { return 2.0 * std::numbers::pi * euler_bernoulli_frequency(); }
};

/// A cantilever scene entry: start at the origin along +x, element 0 fixed.
inline std::string cantilever_fiber(const DiscreteCantilever& c, const Vec3& tip_force,
                                    const Vec3& tip_torque = Vec3::Zero()) {
  std::string s = "    - start: [0, 0, 0]\n      end: " + yaml(Vec3(c.length, 0.0, 0.0)) +
                  "\n      diameter: " + yaml(c.diameter) +
                  "\n      elements: " + std::to_string(c.elements) + "\n      fixed: [0]\n";
  const std::string last = std::to_string(c.elements - 1);
  if (tip_force != Vec3::Zero())
    s += "      forces:\n        - {element: " + last + ", force: " + yaml(tip_force) + "}\n";
  if (tip_torque != Vec3::Zero())
    s += "      torques:\n        - {element: " + last + ", torque: " + yaml(tip_torque) + "}\n";
  return s;
}

/// Contact keys of a contact validation scene (tests/validation/test_contact_*.cpp).
struct ContactSceneSettings {
  double duration = 1.0;                    ///< s
  Vec3 gravity = Vec3::Zero();              ///< m/s^2
  double global_damping = 0.0;              ///< 1/s
  double restitution = 0.5;                 ///< material.restitution
  double friction = 0.0;                    ///< contact.friction (fiber-fiber)
  double wall_friction = 0.0;               ///< contact.wall_friction
  std::string wall_friction_walls = "all";  ///< contact.wall_friction_walls
  double impact_speed = 0.0;                ///< numerics.impact_speed, m/s; 0 = auto
};

/// The top of a contact scene file, up to and including "scene:\n"; the caller appends
/// "  walls:\n" with wall_entry() lines and "  fibers:\n" with fiber_entry() lines.
inline std::string contact_scene_header(const SceneMaterial& m, const ContactSceneSettings& c) {
  std::string s =
      "experiment: scene\nduration: " + yaml(c.duration) + "\ngravity: " + yaml(c.gravity) +
      "\nglobal_damping: " + yaml(c.global_damping) + "\nmaterial:\n  density: " + yaml(m.density) +
      "\n  youngs_modulus: " + yaml(m.youngs_modulus) +
      "\n  poisson_ratio: " + yaml(m.poisson_ratio) + "\n  restitution: " + yaml(c.restitution) +
      "\n  bond_damping: " + yaml(m.bond_damping) + "\ncontact:\n  friction: " + yaml(c.friction) +
      "\n  wall_friction: " + yaml(c.wall_friction) +
      "\n  wall_friction_walls: " + c.wall_friction_walls +
      "\nnumerics:\n  time_step: auto\n  time_step_safety: " + yaml(m.time_step_safety) +
      "\n  bond_time_step_safety: " + yaml(m.time_step_safety) + "\n";
  if (c.impact_speed > 0.0) s += "  impact_speed: " + yaml(c.impact_speed) + "\n";
  return s + "scene:\n";
}

/// One entry of scene.walls.
inline std::string wall_entry(const Vec3& point, const Vec3& normal,
                              const Vec3& velocity = Vec3::Zero()) {
  return "    - {point: " + yaml(point) + ", normal: " + yaml(normal) +
         ", velocity: " + yaml(velocity) + "}\n";
}

/// One straight entry of scene.fibers (start/end are the tips; |end - start| = diameter and
/// one element make a sphere). `extra` holds further keys of the entry, each line indented
/// by six spaces ("      fixed: [0]\n").
inline std::string fiber_entry(const Vec3& start, const Vec3& end, double diameter, int elements,
                               const Vec3& velocity = Vec3::Zero(),
                               const Vec3& angular_velocity = Vec3::Zero(),
                               const std::string& extra = "") {
  return "    - start: " + yaml(start) + "\n      end: " + yaml(end) +
         "\n      diameter: " + yaml(diameter) + "\n      elements: " + std::to_string(elements) +
         "\n      velocity: " + yaml(velocity) +
         "\n      angular_velocity: " + yaml(angular_velocity) + "\n" + extra;
}

/// Material and contact settings of the momentum tests: friction, restitution and bond
/// damping all on, so that every dissipative force is exercised.
inline SceneMaterial dissipative_material() {
  SceneMaterial m;
  m.bond_damping = 0.1;
  return m;
}
inline ContactSceneSettings dissipative_contacts() {
  ContactSceneSettings c;
  c.restitution = 0.5;
  c.friction = 0.5;
  return c;
}

/// Largest change of linear and angular momentum since construction, relative to
/// sum |m v| and to sum |x m v| + |I w| (the scales round-off is measured against).
class MomentumWatch {
 public:
  explicit MomentumWatch(const ElementStore& s)
      : s_(s), p0_(linear_momentum(s)), l0_(angular_momentum(s)) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      p_scale_ += s.mass[i] * s.velocity[i].norm();
      l_scale_ +=
          s.position[i].cross(s.mass[i] * s.velocity[i]).norm() + spin_momentum(s, i).norm();
    }
  }
  void update() {
    linear = std::max(linear, (linear_momentum(s_) - p0_).norm() / p_scale_);
    angular = std::max(angular, (angular_momentum(s_) - l0_).norm() / l_scale_);
  }
  double linear = 0.0, angular = 0.0;

 private:
  const ElementStore& s_;
  Vec3 p0_, l0_;
  double p_scale_ = 0.0, l_scale_ = 0.0;
};

}  // namespace fiberdem::validation
