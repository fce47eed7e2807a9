// The triaxial box: six planar walls around a cuboid sample (docs/physics.md, "The triaxial test").
//
// Axes: z is the axial (compression) direction — the paper's y — so the bottom wall is
// z = z_min with normal +z and the top wall (the platen) is z = z_max with normal -z;
// the four lateral walls are x_min, x_max, y_min, y_max with inward normals. Every wall
// moves only along its normal. The bottom is fixed. The other five are either servo
// controlled to a target pressure or moved at a prescribed speed (the top during
// compression).
//
// Servo (per wall, every step): a proportional-integral controller of the wall's outward
// normal speed,
//     u = G e + v_I,   e = F_n - p A,   G = alpha / (K_c dt + C_c),   |u| <= u_max,
//     v_I <- v_I + (alpha K_c dt / (K_c dt + C_c)) G e / n_I      (integral, |v_I| <= u_max)
// where F_n is the normal force the elements exert on the wall, A its current area, K_c the
// summed normal stiffness dF/d(delta) of its contacts and C_c their summed normal damping
// coefficient dF/d(v). Why this G: moving the wall outward at u for one step changes the
// contact force at once by -(K_c dt + C_c) u (the overlap shrinks by u dt, and the Tsuji
// damping answers the wall speed immediately), so G closes the fraction alpha of the error
// in one step if the elements behind do not move. A gain G = alpha/(K_c dt) that ignores C_c,
// which for rubber at the automatic time step is ~10 K_c dt, gives the loop gain alpha (1 + r)
// with r = C_c/(K_c dt), unstable (two-step chatter) above alpha ~ 2/(1 + 2r) ~ 0.1.
// With C_c in G every alpha in (0, 1] is stable for a wall on a rigid
// backing (characteristic roots of e_{n+1} = (1 - alpha) e_n + alpha r/(1 + r) e_{n-1}:
// |z| < 1), and elements that must move for the wall to come to rest slow the loop down but
// do not destabilise it (tests/boundary/test_triaxial_servo.cpp).
// The integral term is what makes the wall hold p while it has to move: during compression
// the lateral walls move out at a steady speed u_s, which a proportional servo only gets from
// a steady error e = u_s/G (8 % of p on the smoke test at 2/s); v_I learns u_s over n_I
// loop time constants (default 50: slow against the loop, so it adds no oscillation) and the
// error averages to zero. The integral is reset while a wall has no contact (it then moves in
// at u_max) and is not updated while u is at the cap (no wind-up).
// Two opposite servo walls (x_min and x_max, y_min and y_max) share one integral, the mean
// of the two they learn: the integral is for the box's change of size, and the difference
// of two outward integrals is a rigid drift of the box along the axis, which no wall's
// stress measures (the sample rides along and only the global damping's push on it, a
// few 1e-4 of the wall force, tells the walls). Learnt by separate integrals such a drift
// persists for the integral's time over the small factor kappa G M (kappa the integral's
// rate, M the sample's mass), ~1 s: a sample carried sideways at mm/s after the
// confinement, its kinetic energy in the rest criterion. Shared, the integral cannot hold
// a drift, and the proportional part alone, which only damps it, lets it stop.
// C_c is not summed by the wall pass; it is estimated from K_c: a wall contact of stiffness
// S on an element of mass m has c = c_d sqrt(S m), c_d = 2 sqrt(5/6) |beta| (Tsuji), so for
// n contacts of one element mass sum c = c_d sqrt(m) sum sqrt(S) <= c_d sqrt(n m K_c)
// (Cauchy-Schwarz; equality when the stiffnesses are equal) -- an upper bound, which only
// makes the servo slightly gentler.
#pragma once

#include <array>
#include <stdexcept>
#include <vector>

#include "boundary/wall.h"

namespace fiberdem {

enum class BoxWall : int { bottom = 0, top = 1, x_min = 2, x_max = 3, y_min = 4, y_max = 5 };
inline constexpr std::array<BoxWall, 4> kLateralWalls{BoxWall::x_min, BoxWall::x_max,
                                                      BoxWall::y_min, BoxWall::y_max};

struct ServoParams {
  double pressure = 0.0;         ///< target normal stress p, Pa
  double gain = 0.5;             ///< alpha, (0, 1]
  double max_speed = 0.0;        ///< u_max, m/s
  double damping_factor = 0.0;   ///< c_d = 2 sqrt(5/6) |beta| of the wall contacts, -
  double element_mass = 0.0;     ///< m of the elements (one size in a packing), kg
  double integral_steps = 50.0;  ///< n_I, loop time constants of the integral; 0 = off
};

/// c_d of ServoParams for Tsuji damping of restitution e: 2 sqrt(5/6) |beta(e)|.
double servo_damping_factor(double restitution);

enum class WallControl { fixed, servo, prescribed };

/// The six walls on the faces of the cuboid [lo, hi], in BoxWall order.
std::vector<Wall> make_box_walls(const Vec3& lo, const Vec3& hi);

/// Controls six box walls held elsewhere (the simulation owns them; the box steers them).
/// All are servo-controlled at first except the bottom, which is fixed.
class TriaxialBox {
 public:
  explicit TriaxialBox(std::vector<Wall>& walls);

  Wall& wall(BoxWall w) { return walls_[static_cast<int>(w)]; }
  const Wall& wall(BoxWall w) const { return walls_[static_cast<int>(w)]; }

  void set_control(BoxWall w, WallControl c) { control_[static_cast<int>(w)] = c; }
  WallControl control(BoxWall w) const { return control_[static_cast<int>(w)]; }
  /// Prescribed inward speed of a wall under WallControl::prescribed, m/s.
  void set_prescribed_speed(BoxWall w, double inward_speed) {
    prescribed_[static_cast<int>(w)] = inward_speed;
  }

  /// Sets every wall's velocity for the coming step from the forces of the last pass.
  void update_velocities(const ServoParams& servo, double dt);
  /// The proportional gain G = alpha/(K_c dt + C_c) of a wall now, (m/s)/N; 0 without contact.
  double servo_gain(BoxWall w, const ServoParams& servo, double dt) const;
  /// Estimated summed normal damping coefficient C_c of a wall's contacts now, N s/m.
  double contact_damping(BoxWall w, const ServoParams& servo) const;
  double prescribed_speed(BoxWall w) const { return prescribed_[static_cast<int>(w)]; }
  /// The integral part v_I of a servo wall's speed (outward), m/s.
  double integral_speed(BoxWall w) const { return integral_[static_cast<int>(w)]; }
  /// Sets v_I (a run continued from a checkpoint), m/s.
  void set_integral_speed(BoxWall w, double v) { integral_[static_cast<int>(w)] = v; }

  /// Current extent of the box along x, y, z (distance between opposite walls), m.
  Vec3 size() const;
  double volume() const { return size().prod(); }
  /// Area of a wall from the current positions of the walls across it, m^2.
  double area(BoxWall w) const;
  /// Normal force the elements exert on a wall (outward positive), N.
  double normal_force(BoxWall w) const;
  /// Normal stress on a wall: normal_force / area, Pa.
  double stress(BoxWall w) const { return normal_force(w) / area(w); }
  /// Mean normal stress of the four lateral walls, Pa.
  double lateral_stress() const;

 private:
  std::vector<Wall>& walls_;
  std::array<WallControl, 6> control_{};
  std::array<double, 6> prescribed_{};
  std::array<double, 6> integral_{};
};

}  // namespace fiberdem
