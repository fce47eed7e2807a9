// The wall pass's sphere kernel (sphere_plane at the axis-aligned height, no axis, the whole
// mass) gives the values of the general capsule path: spheres near the six walls of a box
// and a tilted seventh wall, moving and spinning over many steps, against a plain reference
// with the general geometry (segment_plane with the element's axis, the full dot-product
// height, end_mass_shares) and the history in a map. Both make the contact with the same
// sphere_plane from the same overlap (the axis-aligned height is the dot product's value),
// so every force, torque and wall total is compared with ==, no tolerance (a zero may
// differ in sign only: -f against 0 - f).
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "boundary/wall_contacts.h"
#include "contact/contact_material.h"
#include "contact/contact_model.h"
#include "tests/boundary/wall_reference.h"

using namespace fiberdem;

namespace {

constexpr double kE = 6.35e6, kNu = 0.45, kRho = 1261.0, kDt = 1e-5;

}  // namespace

TEST_CASE("wall contacts of spheres equal those of the general capsule path",
          "[boundary][walls][sphere]") {
  const double side = 0.05, r = 6e-4;
  const std::size_t n = 600;
  const int steps = 60;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Six box walls with inward normals, and a tilted wall cutting the corner at the origin.
  std::vector<Wall> start_walls;
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 normal = Vec3::Unit(axis);
    start_walls.push_back(Wall{{Vec3::Zero(), normal}, Vec3::Zero()});
    start_walls.push_back(Wall{{side * normal, -normal}, Vec3::Zero()});
  }
  const Vec3 tilted = Vec3(1.0, 1.0, 1.0).normalized();
  start_walls.push_back(Wall{{0.1 * side * tilted, tilted}, Vec3::Zero()});
  std::vector<Vec3> x0(n), v(n), w(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 x(u(rng), u(rng), u(rng));
    x *= side;
    // Start between 0.6 r and 1.3 r from one wall (the tilted one for every seventh), so that
    // contacts begin and end during the run (at most 0.4 r of travel).
    const double height = r * (0.6 + 0.7 * u(rng));
    if (i % 7 == 6) {
      x = 0.1 * side * tilted + height * tilted +
          0.3 * side * (Vec3(u(rng), u(rng), u(rng)) - Vec3::Constant(0.5)).cross(tilted);
    } else {
      const int axis = static_cast<int>(i % 3);
      x[axis] = (i % 2 == 0) ? height : side - height;
    }
    x0[i] = x;
    v[i] = 0.4 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    w[i] = 100.0 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
  }
  const FiberContactModel model(against_rigid_wall(kE, kNu, 0.5, 0.3));
  auto run = [&](bool reference) {
    ElementStore s;
    for (std::size_t i = 0; i < n; ++i) {
      s.add_element(x0[i], Quat::Identity(), r, 0.0, kRho);  // a sphere: half length 0
      s.end_fiber();
    }
    std::vector<Wall> walls = start_walls;
    for (Wall& wall : walls)
      wall.velocity = 0.01 * wall.plane.normal;  // the walls move too
    WallContacts wc;
    wc.reset(s.size(), walls.size());
    // The general capsule path (the axis, the dot-product height, end_mass_shares).
    test::WallReference ref;
    std::vector<double> out;  // every force, torque and wall total of every step
    std::size_t touching = 0;
    for (int step = 0; step < steps; ++step) {
      move_walls(walls, kDt);
      for (std::size_t k = 0; k < n; ++k) {
        const double t = step * kDt;
        s.position[k] = x0[k] + t * v[k];
        s.orientation[k] = Quat(Eigen::AngleAxisd(t * w[k].norm(), w[k].normalized()));
        s.velocity[k] = v[k];
        s.angular_velocity[k] = w[k];
      }
      s.update_axes();
      s.clear_forces();
      if (reference) {
        ref.compute(s, walls, model);
      } else {
        wc.compute(s, walls, model, kDt);
      }
      for (std::size_t k = 0; k < n; ++k) {
        out.insert(out.end(), s.force[k].data(), s.force[k].data() + 3);
        out.insert(out.end(), s.torque[k].data(), s.torque[k].data() + 3);
      }
      for (const Wall& wall : walls) {
        out.insert(out.end(), wall.force.data(), wall.force.data() + 3);
        out.push_back(wall.normal_stiffness);
        out.push_back(wall.contacts);
        touching += static_cast<std::size_t>(wall.contacts);
      }
    }
    out.push_back(static_cast<double>(touching));
    return out;
  };
  const std::vector<double> pass = run(false), ref = run(true);
  // Hundreds of contacts per step (each sphere touches about half the time), on all walls.
  CHECK(ref.back() > 100.0 * steps);
  REQUIRE(pass.size() == ref.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < ref.size(); ++k)
    differ += pass[k] == ref[k] ? 0 : 1;
  CHECK(differ == 0);
}
