#include "boundary/triaxial_box.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "contact/laws/tsuji_damping.h"

namespace fiberdem {

std::vector<Wall> make_box_walls(const Vec3& lo, const Vec3& hi) {
  std::vector<Wall> w(6);
  w[static_cast<int>(BoxWall::bottom)].plane = {lo, Vec3::UnitZ()};
  w[static_cast<int>(BoxWall::top)].plane = {Vec3(lo.x(), lo.y(), hi.z()), -Vec3::UnitZ()};
  w[static_cast<int>(BoxWall::x_min)].plane = {lo, Vec3::UnitX()};
  w[static_cast<int>(BoxWall::x_max)].plane = {Vec3(hi.x(), lo.y(), lo.z()), -Vec3::UnitX()};
  w[static_cast<int>(BoxWall::y_min)].plane = {lo, Vec3::UnitY()};
  w[static_cast<int>(BoxWall::y_max)].plane = {Vec3(lo.x(), hi.y(), lo.z()), -Vec3::UnitY()};
  return w;
}

TriaxialBox::TriaxialBox(std::vector<Wall>& walls) : walls_(walls) {
  if (walls_.size() != 6) throw std::invalid_argument("a triaxial box has six walls");
  control_.fill(WallControl::servo);
  control_[static_cast<int>(BoxWall::bottom)] = WallControl::fixed;
}

Vec3 TriaxialBox::size() const {
  return Vec3(wall(BoxWall::x_max).plane.point.x() - wall(BoxWall::x_min).plane.point.x(),
              wall(BoxWall::y_max).plane.point.y() - wall(BoxWall::y_min).plane.point.y(),
              wall(BoxWall::top).plane.point.z() - wall(BoxWall::bottom).plane.point.z());
}

double TriaxialBox::area(BoxWall w) const {
  const Vec3 s = size();
  switch (w) {
    case BoxWall::bottom:
    case BoxWall::top:
      return s.x() * s.y();
    case BoxWall::x_min:
    case BoxWall::x_max:
      return s.y() * s.z();
    default:
      return s.x() * s.z();
  }
}

double TriaxialBox::normal_force(BoxWall w) const {
  const Wall& wl = wall(w);
  return -wl.force.dot(wl.plane.normal);  // elements push against the inward normal
}

double TriaxialBox::lateral_stress() const {
  double sum = 0.0;
  for (BoxWall w : kLateralWalls)
    sum += stress(w);
  return 0.25 * sum;
}

double servo_damping_factor(double restitution) {
  return 2.0 * std::sqrt(5.0 / 6.0) * std::abs(tsuji_beta_calibrated(restitution));
}

double TriaxialBox::contact_damping(BoxWall w, const ServoParams& servo) const {
  const Wall& wl = wall(w);
  if (!(wl.normal_stiffness > 0.0)) return 0.0;
  return servo.damping_factor *
         std::sqrt(static_cast<double>(wl.contacts) * servo.element_mass * wl.normal_stiffness);
}

double TriaxialBox::servo_gain(BoxWall w, const ServoParams& servo, double dt) const {
  const Wall& wl = wall(w);
  if (!(wl.normal_stiffness > 0.0)) return 0.0;
  return servo.gain / (wl.normal_stiffness * dt + contact_damping(w, servo));
}

void TriaxialBox::update_velocities(const ServoParams& servo, double dt) {
  for (int k = 0; k < 6; ++k) {
    Wall& wl = walls_[k];
    const BoxWall w = static_cast<BoxWall>(k);
    double outward = 0.0;
    switch (control_[k]) {
      case WallControl::fixed:
        integral_[k] = 0.0;
        break;
      case WallControl::prescribed:
        integral_[k] = 0.0;
        outward = -prescribed_[k];
        break;
      case WallControl::servo: {
        if (!(wl.normal_stiffness > 0.0)) {
          // Nothing to push against: close in at the cap, and forget the learnt drift.
          integral_[k] = 0.0;
          outward = -servo.max_speed;
          break;
        }
        const double error = normal_force(w) - servo.pressure * area(w);
        const double stiff = wl.normal_stiffness * dt;
        const double g = servo.gain / (stiff + contact_damping(w, servo));
        const double proportional = g * error;
        const double unclamped = proportional + integral_[k];
        outward = std::clamp(unclamped, -servo.max_speed, servo.max_speed);
        if (servo.integral_steps > 0.0 && outward == unclamped) {
          // The fraction of the error the proportional part closes per step, over n_I.
          const double closure = servo.gain * stiff / (stiff + contact_damping(w, servo));
          integral_[k] = std::clamp(integral_[k] + proportional * closure / servo.integral_steps,
                                    -servo.max_speed, servo.max_speed);
        }
        break;
      }
    }
    wl.velocity = -outward * wl.plane.normal;
  }
  // Opposite servo walls learn one integral, the mean of their two (triaxial_box.h): the
  // difference of their outward integrals is a drift of the box along the axis.
  constexpr std::array<std::pair<BoxWall, BoxWall>, 3> kOpposite{
      {{BoxWall::bottom, BoxWall::top},
       {BoxWall::x_min, BoxWall::x_max},
       {BoxWall::y_min, BoxWall::y_max}}};
  for (const auto& [a, b] : kOpposite) {
    const int i = static_cast<int>(a), j = static_cast<int>(b);
    if (control_[i] != WallControl::servo || control_[j] != WallControl::servo) continue;
    if (!(walls_[i].normal_stiffness > 0.0) || !(walls_[j].normal_stiffness > 0.0)) continue;
    const double shared = 0.5 * (integral_[i] + integral_[j]);
    integral_[i] = shared;
    integral_[j] = shared;
  }
}

}  // namespace fiberdem
