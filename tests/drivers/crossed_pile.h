// The scene of the reorder and thread-invariance tests, as scene YAML: straight fibers of
// d = 2.4 mm in layers crossed at right angles (even layers along x, odd along y), 0.97 d
// apart so that contacts start at once, on a floor wall at z = 0.
#pragma once

#include <fmt/format.h>

#include <functional>
#include <string>

namespace fiberdem::test {

/// What varies from fiber to fiber: its row across the layer (in units of the 2.6 mm
/// spacing), the height of its end above its start, and the YAML after `elements:` (its
/// velocity, spin and loads, without the closing brace).
struct PileFiber {
  double row = 0.0, end_rise = 0.0;
  std::string motion;
};

/// `top` holds the top-level keys before `scene:` (experiment, name, duration, ...).
inline std::string crossed_pile_yaml(const std::string& top, int layers, int per_layer,
                                     int elements, double length,
                                     const std::function<PileFiber(int layer, int k)>& fiber) {
  std::string s = top + R"(scene:
  walls:
    - {point: [0, 0, 0], normal: [0, 0, 1]}
  fibers:
)";
  const double d = 2.4e-3, gap = 2.6e-3;
  for (int layer = 0; layer < layers; ++layer) {
    const double z = 1.25e-3 + layer * 0.97 * d;
    const bool along_x = layer % 2 == 0;
    for (int k = 0; k < per_layer; ++k) {
      const PileFiber f = fiber(layer, k);
      const double u = f.row * gap;
      s += fmt::format(
          "    - {{start: [{}, {}, {}], end: [{}, {}, {}], diameter: {}, elements: {},\n"
          "       {}}}\n",
          along_x ? 0.0 : u, along_x ? u : 0.0, z, along_x ? length : u, along_x ? u : length,
          z + f.end_rise, d, elements, f.motion);
    }
  }
  return s;
}

/// The loaded pile of the thread-invariance and energy tests: 5 layers of 20 fibers of 12
/// elements, 60 mm long (1200 elements, above the size at which loops go parallel), each
/// with its own velocity, spin, a force on its last element and a torque on its middle one,
/// falling for 0.008 s under gravity onto a frictional floor with global, bond and contact
/// damping and friction. `extra` adds top-level lines (e.g. an output section).
inline std::string loaded_pile_yaml(const std::string& name, const std::string& extra = "") {
  const std::string top = "experiment: scene\nname: " + name + R"(
duration: 0.008
gravity: [0, 0, -9.81]
global_damping: 0.5
material: {bond_damping: 0.2, restitution: 0.6}
contact: {friction: 0.8, wall_friction: 0.4}
numerics: {neighbor_skin: 2.0e-6}
)" + extra;
  return crossed_pile_yaml(top, 5, 20, 12, 0.06, [](int layer, int k) {
    return PileFiber{static_cast<double>(k), 1e-4 * ((k * 7 + layer * 3) % 5 - 2),
                     fmt::format("velocity: [0.01, 0, {}], angular_velocity: [{}, 0.5, 0],\n"
                                 "       forces: [{{element: 11, force: [0, 1.0e-4, -2.0e-4]}}],\n"
                                 "       torques: [{{element: 6, torque: [1.0e-6, 0, 0]}}]",
                                 -0.02 * (k % 3), 2.0 * (k % 4))};
  });
}

}  // namespace fiberdem::test
