// The sparse element-wall contact list (boundary/wall_contacts.h): history follows the
// (element, wall, end) contact across steps and reorderings, is dropped on lift-off, and
// the forces equal a plain reference (history in a map keyed by stable id, wall and end;
// the arithmetic of the pass in the same order) bit for bit on 1 and 2 threads.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "boundary/wall_contacts.h"
#include "contact/contact_material.h"
#include "contact/contact_model.h"
#include "core/reorder.h"
#include "tests/boundary/wall_reference.h"

using namespace fiberdem;

namespace {

constexpr double kE = 6.35e6, kNu = 0.45, kRho = 1261.0, kDt = 1e-5;

FiberContactModel wall_model() {
  return FiberContactModel(against_rigid_wall(kE, kNu, 0.5, 0.3));
}

// A cube [0, side]^3 of six walls, normals inwards.
std::vector<Wall> box(double side) {
  std::vector<Wall> w;
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 n = Vec3::Unit(axis);
    w.push_back(Wall{{Vec3::Zero(), n}, Vec3::Zero()});
    w.push_back(Wall{{side * n, -n}, Vec3::Zero()});
  }
  return w;
}

// Forces and torques accumulate: each pass starts from zero like the step's.
void clear(ElementStore& s) {
  s.clear_forces();
}

// One element per fiber.
void add(ElementStore& s, const Vec3& x, const Quat& q, double r, double half) {
  s.add_element(x, q, r, half, kRho);
  s.end_fiber();
}

// Tangential spring of the contact of element e with wall w at `end`, or none.
const WallContact* find(const WallContacts& wc, std::size_t e, std::size_t w, int end) {
  for (const WallContact& c : wc.contacts())
    if (c.element == e && c.wall == w && c.end == end) return &c;
  return nullptr;
}

}  // namespace

TEST_CASE("a capsule sliding on a wall keeps both springs across steps and a reordering",
          "[boundary][walls][history]") {
  const double r = 1e-3, half = 2e-3, delta = 1e-5, v = 0.01;
  std::vector<Wall> walls = {Wall{{Vec3::Zero(), Vec3::UnitZ()}, Vec3::Zero()}};
  const FiberContactModel model = wall_model();
  // Element 1 lies flat on the floor (axis along x, both ends touching) and slides along y;
  // elements 0 and 2 stand clear of it (0 touches with one end, 2 not at all).
  ElementStore s;
  const Quat flat = rotation_between(Vec3::UnitZ(), Vec3::UnitX());
  add(s, Vec3(-0.1, 0.0, half + r - delta), Quat::Identity(), r, half);
  add(s, Vec3(0.0, 0.0, r - delta), flat, r, half);
  add(s, Vec3(0.1, 0.0, 0.1), flat, r, half);
  s.velocity[1] = Vec3(0.0, v, 0.0);
  WallContacts wc;
  wc.reset(s.size(), walls.size());
  const int steps = 6;
  for (int k = 1; k <= steps; ++k) {
    clear(s);
    wc.compute(s, walls, model, kDt);
    REQUIRE(wc.active_count() == 3);
    for (int end = 0; end < 2; ++end) {
      const WallContact* c = find(wc, 1, 0, end);
      REQUIRE(c != nullptr);
      // Sticking (|F_t| = k_t |xi| far below mu f_n): xi = -k v dt along y, to round-off
      // of k additions (relative 1e-12 is far above k ulps, far below one step's v dt).
      CHECK(c->state.spring[1] == Approx(-k * v * kDt).epsilon(1e-12));
      CHECK(c->state.spring[0] == 0.0);
    }
  }
  // The same pass after a reordering (new k = old order[k]): the slider, now element 0,
  // continues with its springs; the forces equal those of the run without reordering.
  ElementStore p = s;
  WallContacts wp = wc;
  const std::vector<std::uint32_t> order = {1, 2, 0};
  permute_elements(p, order);
  wp.permute(order);
  REQUIRE(wp.active_count() == 3);
  REQUIRE(find(wp, 0, 0, 0) != nullptr);
  REQUIRE(find(wp, 2, 0, 0) != nullptr);  // the standing element's one end
  for (int k = 0; k < 3; ++k) {
    clear(s);
    clear(p);
    wc.compute(s, walls, model, kDt);
    const Vec3 wall_force = walls[0].force;
    wp.compute(p, walls, model, kDt);
    // Bit-identical: the same contacts with the same history, summed in the same order
    // (the wall total adds two elements' forces, a + b = b + a exactly, in either order).
    for (std::size_t e = 0; e < 3; ++e) {
      CHECK(p.force[e] == s.force[order[e]]);
      CHECK(p.torque[e] == s.torque[order[e]]);
    }
    CHECK(walls[0].force == wall_force);
    CHECK(find(wp, 0, 0, 1)->state.spring[1] == Approx(-(steps + 1 + k) * v * kDt).epsilon(1e-12));
  }
}

TEST_CASE("a wall contact that lifts off loses its spring", "[boundary][walls][history]") {
  const double r = 1e-3, delta = 1e-5, v = 0.01;
  std::vector<Wall> walls = box(0.1);
  const FiberContactModel model = wall_model();
  ElementStore s;
  add(s, Vec3(0.05, 0.05, r - delta), Quat::Identity(), r, 0.0);  // a sphere on the floor
  s.velocity[0] = Vec3(v, 0.0, 0.0);
  WallContacts wc;
  wc.reset(s.size(), walls.size());
  for (int k = 0; k < 5; ++k) {
    clear(s);
    wc.compute(s, walls, model, kDt);
  }
  const Vec3 loaded = s.force[0];
  // Lifted clear for one step: no contact left.
  s.position[0].z() = 2.0 * r;
  clear(s);
  wc.compute(s, walls, model, kDt);
  REQUIRE(wc.active_count() == 0);
  REQUIRE(s.force[0] == Vec3::Zero());
  REQUIRE(walls[4].contacts == 0);  // the floor, z = 0
  // Back down: the force is that of a first touch (a fresh pass), bit for bit.
  s.position[0].z() = r - delta;
  clear(s);
  wc.compute(s, walls, model, kDt);
  ElementStore fresh_store = s;
  clear(fresh_store);
  WallContacts fresh;
  fresh.compute(fresh_store, walls, model, kDt);
  CHECK(s.force[0] == fresh_store.force[0]);
  CHECK(s.force[0].x() != loaded.x());  // the carried spring made a difference before
  CHECK(walls[4].contacts == 1);
}

TEST_CASE("wall contacts of many elements on six walls match the reference on 1 and 2 threads",
          "[boundary][walls][determinism]") {
  // 1500 capsules (above parallel_worth's threshold, so 2 threads split the loop) placed
  // near the six walls of a box, moving on prescribed straight paths and spinning, so that
  // contacts start, slide and end during the run; two reorderings in between.
  const double side = 0.05, r = 5e-4, half = 1e-3;
  const std::size_t n = 1500;
  const int steps = 120;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x0(n), v(n), w(n);
  std::vector<Quat> q0(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 x(u(rng), u(rng), u(rng));
    x *= side;
    // One coordinate within one element length of its wall (low or high side): the end
    // centres start at least 0.8 r from the wall, and the paths (at most 0.5 r of
    // translation and 0.12 r of end motion by the spin over the run) keep every overlap
    // below the radius.
    const int axis = static_cast<int>(i % 3);
    const double height = half + r * (0.8 + 0.6 * u(rng));
    x[axis] = (i % 2 == 0) ? height : side - height;
    x0[i] = x;
    v[i] = 0.4 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    w[i] = 100.0 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    q0[i] = Quat(Eigen::AngleAxisd(6.0 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
  }
  // Places element k (stable id s.id[k]) on its path at step `step`.
  auto place = [&](ElementStore& s, int step) {
    for (std::size_t k = 0; k < s.size(); ++k) {
      const std::size_t i = static_cast<std::size_t>(s.id[k]);
      const double t = step * kDt;
      s.position[k] = x0[i] + t * v[i];
      s.orientation[k] = Quat(Eigen::AngleAxisd(t * w[i].norm(), w[i].normalized())) * q0[i];
      s.velocity[k] = v[i];
      s.angular_velocity[k] = w[i];
    }
    s.update_axes();
  };
  const std::vector<Wall> start_walls = box(side);
  const FiberContactModel model = wall_model();
  const int saved = omp_get_max_threads();
  struct Run {
    std::vector<std::vector<Vec3>> force, torque, wall_force;  // per step, by stable id
    std::vector<std::vector<double>> wall_stiffness;
    std::vector<std::vector<int>> wall_contacts;
    std::vector<std::size_t> active;
    std::size_t started = 0, ended = 0;  // after the first step (reference run only)
  };
  auto run = [&](int threads, bool reference) {
    omp_set_num_threads(threads);
    ElementStore s;
    for (std::size_t i = 0; i < n; ++i)
      add(s, x0[i], q0[i], r, half);
    std::vector<Wall> walls = start_walls;
    for (std::size_t k = 0; k < walls.size(); ++k)  // the walls move too
      walls[k].velocity = 0.01 * walls[k].plane.normal;
    WallContacts wc;
    wc.reset(s.size(), walls.size());
    test::WallReference ref;
    Run out;
    std::mt19937 shuffle(11);
    for (int step = 0; step < steps; ++step) {
      if (step == 40 || step == 80) {
        std::vector<std::uint32_t> order(n);
        for (std::size_t k = 0; k < n; ++k)
          order[k] = static_cast<std::uint32_t>(k);
        std::shuffle(order.begin(), order.end(), shuffle);
        permute_elements(s, order);
        wc.permute(order);
      }
      move_walls(walls, kDt);
      place(s, step);
      clear(s);
      if (reference)
        ref.compute(s, walls, model);
      else
        wc.compute(s, walls, model, kDt);
      std::vector<Vec3> f(n), t(n), wf;
      for (std::size_t k = 0; k < n; ++k) {
        f[static_cast<std::size_t>(s.id[k])] = s.force[k];
        t[static_cast<std::size_t>(s.id[k])] = s.torque[k];
      }
      out.force.push_back(f);
      out.torque.push_back(t);
      std::vector<double> stiff;
      std::vector<int> touching;
      for (const Wall& wall : walls) {
        wf.push_back(wall.force);
        stiff.push_back(wall.normal_stiffness);
        touching.push_back(wall.contacts);
      }
      out.wall_force.push_back(wf);
      out.wall_stiffness.push_back(stiff);
      out.wall_contacts.push_back(touching);
      out.active.push_back(reference ? ref.history.size() : wc.active_count());
      if (step == 0) ref.started = 0;
    }
    out.started = ref.started;
    out.ended = ref.ended;
    omp_set_num_threads(saved);
    return out;
  };
  const Run one = run(1, false), two = run(2, false), ref = run(1, true);
  // The run is not trivial: hundreds of contacts on all walls, some starting, some ending.
  INFO("contacts " << ref.active.front() << " at the start, " << ref.active.back()
                   << " at the end; " << ref.started << " started, " << ref.ended << " ended");
  CHECK(ref.active.front() > 100);
  CHECK(ref.started > 20);
  CHECK(ref.ended > 10);
  // Everything bit-identical: one arithmetic in one order on any thread count; the
  // reference sums the walls' force in element order of the permuted store like the pass.
  for (int step = 0; step < steps; ++step) {
    INFO("step " << step);
    CHECK(one.active[step] == two.active[step]);
    CHECK(one.active[step] == ref.active[step]);
    CHECK((one.force[step] == two.force[step]));
    CHECK((one.torque[step] == two.torque[step]));
    CHECK((one.wall_force[step] == two.wall_force[step]));
    CHECK((one.wall_stiffness[step] == two.wall_stiffness[step]));
    CHECK((one.wall_contacts[step] == two.wall_contacts[step]));
    CHECK((one.force[step] == ref.force[step]));
    CHECK((one.torque[step] == ref.torque[step]));
    CHECK((one.wall_force[step] == ref.wall_force[step]));
    CHECK((one.wall_stiffness[step] == ref.wall_stiffness[step]));
    CHECK((one.wall_contacts[step] == ref.wall_contacts[step]));
  }
}
