// A plain reference for the wall pass (boundary/wall_contacts.h), shared by the tests
// that compare the pass with it bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "boundary/wall_contacts.h"
#include "contact/contact_model.h"

namespace fiberdem::test {

// The reference: the same contact evaluation as the pass (near test, end_mass_shares,
// contact model, sums in wall then end order, wall totals in element order), with the
// history in a map keyed by (stable id, wall, end).
struct WallReference {
  using Key = std::tuple<std::int64_t, std::size_t, int>;
  std::map<Key, PairState> history;
  std::size_t started = 0, ended = 0;  // contacts that began or lifted off after a step
  double dt = 1e-5;                    // time step, s

  void compute(ElementStore& s, std::vector<Wall>& walls, const FiberContactModel& model) {
    std::map<Key, PairState> next;
    struct Touch {
      std::size_t wall;
      Vec3 on_wall;
      std::vector<double> stiffness;
    };
    std::vector<Touch> touches;  // in element, then wall order
    for (std::size_t e = 0; e < s.size(); ++e) {
      const Capsule c{s.position[e], body_axis(s.orientation[e]), s.half_length[e], s.radius[e]};
      Vec3 f = Vec3::Zero(), t = Vec3::Zero();
      for (std::size_t w = 0; w < walls.size(); ++w) {
        const double height = (c.centre - walls[w].plane.point).dot(walls[w].plane.normal);
        if (!(height <= c.half_length + c.radius)) continue;
        const PlaneContacts pc = segment_plane(c, walls[w].plane);
        if (pc.count == 0) continue;
        const std::array<double, 2> mass = end_mass_shares(model, pc, s.mass[e]);
        Touch touch{w, Vec3::Zero(), {}};
        for (int k = 0; k < pc.count; ++k) {
          const Key key{s.id[e], w, pc.end[k]};
          const auto old = history.find(key);
          const RelativeMotion motion = relative_motion(
              pc.contact[k], s.velocity[e], s.angular_velocity[e], walls[w].velocity, Vec3::Zero());
          const auto r = model.force(pc.contact[k], motion,
                                     old == history.end() ? PairState{} : old->second, mass[k], dt);
          next[key] = r.state;
          f += r.force_on_i;
          t += r.torque_on_i;
          touch.on_wall -= r.force_on_i;
          touch.stiffness.push_back(r.normal_stiffness);
        }
        touches.push_back(touch);
      }
      s.force[e] += f;
      s.torque[e] += t;
    }
    for (const auto& [key, state] : next)
      started += history.count(key) == 0 ? 1 : 0;
    for (const auto& [key, state] : history)
      ended += next.count(key) == 0 ? 1 : 0;
    history.swap(next);
    for (Wall& wall : walls) {
      wall.force.setZero();
      wall.normal_stiffness = 0.0;
      wall.contacts = 0;
    }
    for (const Touch& touch : touches) {
      walls[touch.wall].force += touch.on_wall;
      for (double k : touch.stiffness) {
        walls[touch.wall].normal_stiffness += k;
        ++walls[touch.wall].contacts;
      }
    }
  }
};

}  // namespace fiberdem::test
