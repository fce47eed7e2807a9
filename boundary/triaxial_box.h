// The triaxial box: six planar walls around a cuboid sample (physics.md section 5).
//
// Axes: z is the axial (compression) direction — the paper's y — so the bottom wall is
// z = z_min with normal +z and the top wall (the platen) is z = z_max with normal -z;
// the four lateral walls are x_min, x_max, y_min, y_max with inward normals. Every wall
// moves only along its normal. The bottom is fixed. The other five are either servo
// controlled to a target pressure or moved at a prescribed speed (the top during
// compression).
//
// Servo (per wall, every step): the wall's normal speed outward is
//     u = G (F_n - p A),   G = alpha / (K_c dt),   |u| <= u_max,
// where F_n is the normal force the elements exert on the wall, A its current area, K_c
// the summed normal stiffness of its contacts and alpha the gain: each
// step closes the fraction alpha of the force error if the packing responds with
// stiffness K_c. With no contacts (K_c = 0) the wall moves inward at u_max.
// The default alpha = 0.01: with 0.5 the walls of a rubber-fiber packing chatter at the
// two-step period (contacts respond through element inertia, not instantly), sitting at the
// speed cap and 5 % off the target; 0.01 settles within 0.5 % (docs/physics.md).
#pragma once

#include <array>
#include <stdexcept>
#include <vector>

#include "boundary/wall.h"

namespace fiberdem {

enum class BoxWall : int { bottom = 0, top = 1, x_min = 2, x_max = 3, y_min = 4, y_max = 5 };
inline constexpr std::array<BoxWall, 4> kLateralWalls{BoxWall::x_min, BoxWall::x_max, BoxWall::y_min,
                                                     BoxWall::y_max};

struct ServoParams {
  double pressure = 0.0;   ///< target normal stress p, Pa
  double gain = 0.01;      ///< alpha, (0, 1]
  double max_speed = 0.0;  ///< u_max, m/s
};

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
};

}  // namespace fiberdem
