// The bond law (fiber/bond_law.h) called directly on hand-built pairs: zero in the rest state
// and under large rigid motions, the four springs against their closed forms, momentum
// balance to round-off, and the same physics whichever element is called i.
#include <omp.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "fiber/bond_law.h"
#include "fiber/bond_pass.h"
#include "fiber/bond_store.h"
#include "fiber/fiber_builder.h"

using namespace fiberdem;

namespace {

constexpr double kPi = std::numbers::pi;

// Two elements of unequal length (so nothing relies on symmetry): radius 0.5 mm,
// half lengths 2 mm and 3 mm, rest centre distance l_b = 5 mm.
constexpr double kRadius = 0.5e-3, kHalfI = 2e-3, kHalfJ = 3e-3, kRest = kHalfI + kHalfJ;
constexpr double kE = 1e7, kNu = 0.4;

struct Body {
  Vec3 x = Vec3::Zero();
  Quat q = Quat::Identity();
  Vec3 v = Vec3::Zero();
  Vec3 w = Vec3::Zero();
};

BondParams params(double beta = 0.0) {
  // Effective mass and inertia values only set the damping constants.
  return make_bond_params({kE, kNu, beta}, kRadius, kRest, 2e-6, 3e-12, 1e-13);
}

BondedPair pair(const Body& i, const Body& j, double hi = kHalfI, double hj = kHalfJ) {
  return {i.x, j.x, i.q, j.q, body_axis(i.q), body_axis(j.q), i.v, j.v, i.w, j.w, hi, hj};
}

// The straight rest state along z: i at the origin, j at l_b e_z.
std::pair<Body, Body> straight_rest() {
  Body i, j;
  j.x = Vec3(0.0, 0.0, kRest);
  return {i, j};
}

// A bent and twisted rest state (as_given): joints coincide, q0 = q_i^-1 q_j.
std::pair<Body, Body> bent_rest() {
  Body i, j;
  i.x = Vec3(1e-3, -2e-3, 0.5e-3);
  i.q = Quat(Eigen::AngleAxisd(0.9, Vec3(0.2, 1.0, -0.3).normalized()));
  j.q = i.q * Quat(Eigen::AngleAxisd(0.8, Vec3::UnitX())) *
        Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ()));
  const Vec3 joint = i.x + kHalfI * body_axis(i.q);
  j.x = joint + kHalfJ * body_axis(j.q);
  return {i, j};
}

Quat random_rotation(std::mt19937_64& rng, double min_angle, double max_angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), a(min_angle, max_angle);
  Vec3 axis(u(rng), u(rng), u(rng));
  while (axis.norm() < 0.1)
    axis = Vec3(u(rng), u(rng), u(rng));
  return Quat(Eigen::AngleAxisd(a(rng), axis.normalized()));
}

Vec3 random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return scale * Vec3(u(rng), u(rng), u(rng));
}

// Applies the rigid motion x -> R x + t and gives both bodies the velocity field of one
// rigid body: v = v0 + omega x (x - centre), angular velocity omega.
void move_rigidly(Body& i, Body& j, const Quat& r, const Vec3& t, const Vec3& v0,
                  const Vec3& omega) {
  for (Body* b : {&i, &j}) {
    b->x = r * b->x + t;
    b->q = r * b->q;
  }
  const Vec3 centre = 0.5 * (i.x + j.x);
  for (Body* b : {&i, &j}) {
    b->v = v0 + omega.cross(b->x - centre);
    b->w = omega;
  }
}

// Scales that make forces and moments comparable across the tests: the force of a stretch
// of l_b and the moment of a bend of 1 rad.
double force_scale(const BondParams& p) {
  return p.stiffness_normal * p.rest_length;
}
double moment_scale(const BondParams& p) {
  return p.stiffness_bend;
}
// The torque of that force on a lever of l_b: the size of the rho x F torques, 4 (l_b/r)^2
// = 400 times moment_scale here, so it sets their rounding.
double lever_moment_scale(const BondParams& p) {
  return force_scale(p) * p.rest_length;
}

}  // namespace

TEST_CASE("bond stiffness and damping constants", "[fiber][bond_law]") {
  const double beta = 0.2, m = 2e-6, it = 3e-12, ia = 1e-13;
  const BondParams p = make_bond_params({kE, kNu, beta}, kRadius, kRest, m, it, ia);
  const double g = kE / (2.0 * (1.0 + kNu)), area = kPi * kRadius * kRadius;
  const double i_bend = kPi * std::pow(kRadius, 4) / 4.0;
  // Each constant is a product of a few rounded factors: 1e-14.
  CHECK(p.stiffness_normal == Approx(kE * area / kRest).epsilon(1e-14));
  CHECK(p.stiffness_shear == Approx(g * area / kRest).epsilon(1e-14));
  CHECK(p.stiffness_bend == Approx(kE * i_bend / kRest).epsilon(1e-14));
  CHECK(p.stiffness_twist == Approx(g * 2.0 * i_bend / kRest).epsilon(1e-14));
  CHECK(p.damping_normal == Approx(2.0 * beta * std::sqrt(m * p.stiffness_normal)).epsilon(1e-14));
  CHECK(p.damping_shear == Approx(2.0 * beta * std::sqrt(m * p.stiffness_shear)).epsilon(1e-14));
  CHECK(p.damping_bend == Approx(2.0 * beta * std::sqrt(it * p.stiffness_bend)).epsilon(1e-14));
  CHECK(p.damping_twist == Approx(2.0 * beta * std::sqrt(ia * p.stiffness_twist)).epsilon(1e-14));
  CHECK(p.rest_length == kRest);
}

TEST_CASE("bond: zero force and moment at rest and under large rigid motions",
          "[fiber][bond_law]") {
  const BondParams p = params(0.3);  // damping on: rigid velocities must not load it either
  std::mt19937_64 rng(2024);
  for (const bool bent : {false, true}) {
    INFO((bent ? "as_given (bent and twisted) rest" : "straight rest"));
    const auto [i0, j0] = bent ? bent_rest() : straight_rest();
    const Quat rest = bent ? Quat(i0.q.conjugate() * j0.q) : Quat::Identity();
    const BondResult at_rest = bond_force(p, rest, pair(i0, j0));
    // Rest state: the gap is the rounding of a few coordinates of size 5 mm (~1e-18 m)
    // and the relative rotation that of two quaternion products (~1e-16 rad).
    CHECK(at_rest.force_on_i.norm() < 1e-14 * force_scale(p));
    CHECK(at_rest.torque_on_i.norm() < 1e-14 * moment_scale(p));
    CHECK(at_rest.torque_on_j.norm() < 1e-14 * moment_scale(p));
    CHECK(at_rest.energy < 1e-28 * force_scale(p) * kRest);
    double worst_force = 0.0, worst_moment = 0.0;
    for (int trial = 0; trial < 50; ++trial) {
      Body i = i0, j = j0;
      const Quat r = random_rotation(rng, 1.0, 3.0);  // 1 to 3 rad about a random axis
      const Vec3 t = random_vector(rng, 0.05);        // up to 10 l_b away
      const Vec3 v0 = random_vector(rng, 2.0);        // m/s
      const Vec3 omega = random_vector(rng, 500.0);   // rad/s
      move_rigidly(i, j, r, t, v0, omega);
      const BondResult res = bond_force(p, rest, pair(i, j));
      worst_force = std::max(worst_force, res.force_on_i.norm() / force_scale(p));
      worst_moment =
          std::max(worst_moment, std::max(res.torque_on_i.norm(), res.torque_on_j.norm()) /
                                     lever_moment_scale(p));
    }
    INFO("worst force / (k_n l_b) = " << worst_force
                                      << ", worst torque / (k_n l_b^2) = " << worst_moment);
    // Rounding comes from coordinates of size |t| ~ 0.05 m (eps |t| ~ 1e-17 m, i.e.
    // 2e-15 l_b, times the stiffness), from the relative rotation (~1e-16 rad) and from the
    // damping of a rounded relative velocity. Measured: 1.4e-15 and 4.7e-16. The bound
    // 1e-14 (~50 eps) is far below a genuine rigid-motion error (a non-objective damping
    // term would give c_n |omega| l_b ~ 1e-2 of the scale here).
    CHECK(worst_force < 1e-14);
    CHECK(worst_moment < 1e-14);
  }
}

TEST_CASE("bond: stretch gives k_n delta along the axis", "[fiber][bond_law]") {
  const BondParams p = params();
  for (const double stretch : {1e-3 * kRest, 0.3 * kRest, -0.2 * kRest}) {
    auto [i, j] = straight_rest();
    j.x.z() += stretch;
    const double delta = j.x.z() - kRest;  // the stretch as represented (exact difference)
    const BondResult r = bond_force(p, Quat::Identity(), pair(i, j));
    // The axis stays e_z exactly, so the spring is linear for any stretch; the gap is
    // rounded at eps l_b, so the force to ~1e-15 k_n l_b.
    CHECK((r.force_on_i - p.stiffness_normal * delta * Vec3::UnitZ()).norm() <
          1e-14 * force_scale(p));
    CHECK(r.axial_force == Approx(p.stiffness_normal * delta).margin(1e-14 * force_scale(p)));
    // Force along the lever arms: no torque beyond rounding.
    CHECK(r.torque_on_i.norm() < 1e-14 * lever_moment_scale(p));
    CHECK(r.torque_on_j.norm() < 1e-14 * lever_moment_scale(p));
    CHECK(r.energy == Approx(0.5 * p.stiffness_normal * delta * delta)
                          .margin(1e-14 * force_scale(p) * std::abs(delta)));
  }
}

TEST_CASE("bond: shear gives k_t delta and the balancing couple", "[fiber][bond_law]") {
  const BondParams p = params();
  const double delta = 1e-3 * kRest;
  auto [i, j] = straight_rest();
  j.x.x() += delta;
  const BondResult r = bond_force(p, Quat::Identity(), pair(i, j));
  CHECK((r.force_on_i - p.stiffness_shear * delta * Vec3::UnitX()).norm() < 1e-14 * force_scale(p));
  CHECK(r.axial_force == 0.0);
  // Forces act at the bond centre: torques h_i k_t delta and h_j k_t delta about +y, which
  // together cancel the couple l_b k_t delta of the force pair.
  CHECK((r.torque_on_i - kHalfI * p.stiffness_shear * delta * Vec3::UnitY()).norm() <
        1e-14 * moment_scale(p));
  CHECK((r.torque_on_j - kHalfJ * p.stiffness_shear * delta * Vec3::UnitY()).norm() <
        1e-14 * moment_scale(p));
  CHECK(r.energy == Approx(0.5 * p.stiffness_shear * delta * delta).epsilon(1e-14));
}

TEST_CASE("bond: pure twist gives k_tw theta about the axis", "[fiber][bond_law]") {
  const BondParams p = params();
  for (const double theta : {1e-3, 0.4, 2.0}) {
    auto [i, j] = straight_rest();
    j.q = Quat(Eigen::AngleAxisd(theta, Vec3::UnitZ()));
    const BondResult r = bond_force(p, Quat::Identity(), pair(i, j));
    INFO("theta = " << theta);
    // Twist about the own axis does not move the joint point: no force at all.
    CHECK(r.force_on_i.norm() < 1e-14 * force_scale(p));
    // The spring on i pulls it along with j (+z), the one on j pulls it back (-z).
    CHECK((r.torque_on_i - p.stiffness_twist * theta * Vec3::UnitZ()).norm() <
          1e-14 * p.stiffness_twist);
    CHECK((r.torque_on_j + p.stiffness_twist * theta * Vec3::UnitZ()).norm() <
          1e-14 * p.stiffness_twist);
    CHECK(r.energy == Approx(0.5 * p.stiffness_twist * theta * theta).epsilon(1e-13));
  }
}

TEST_CASE("bond: pure bend gives k_b theta", "[fiber][bond_law]") {
  const BondParams p = params();
  for (const double theta : {1e-3, 0.5, 1.5}) {
    // Both elements turned by -theta/2 and +theta/2 about x through the joint point: the
    // joints stay together, the bisector stays e_z, the relative rotation is theta e_x.
    auto [i, j] = straight_rest();
    const Vec3 joint(0.0, 0.0, kHalfI);
    i.q = Quat(Eigen::AngleAxisd(-0.5 * theta, Vec3::UnitX()));
    j.q = Quat(Eigen::AngleAxisd(0.5 * theta, Vec3::UnitX()));
    i.x = joint - kHalfI * body_axis(i.q);
    j.x = joint + kHalfJ * body_axis(j.q);
    const BondResult r = bond_force(p, Quat::Identity(), pair(i, j));
    INFO("theta = " << theta);
    CHECK(r.force_on_i.norm() < 1e-14 * force_scale(p));
    // The rho x F torques carry the rounding of F (~eps k_n l_b) times the lever arm.
    const double tol = 1e-14 * (moment_scale(p) + lever_moment_scale(p));
    CHECK((r.torque_on_i - p.stiffness_bend * theta * Vec3::UnitX()).norm() < tol);
    CHECK((r.torque_on_j + p.stiffness_bend * theta * Vec3::UnitX()).norm() < tol);
    CHECK(r.energy == Approx(0.5 * p.stiffness_bend * theta * theta).epsilon(1e-13));
  }
}

TEST_CASE("bond: damping of each mode is c = 2 beta sqrt(m k)", "[fiber][bond_law]") {
  const BondParams p = params(0.25);
  auto [i, j] = straight_rest();
  SECTION("axial") {
    j.v = Vec3(0.0, 0.0, 0.3);
    const BondResult r = bond_force(p, Quat::Identity(), pair(i, j));
    CHECK((r.force_on_i - p.damping_normal * 0.3 * Vec3::UnitZ()).norm() <
          1e-14 * p.damping_normal);
    CHECK(r.energy == 0.0);
  }
  SECTION("twist rate") {
    j.w = Vec3(0.0, 0.0, 40.0);
    const BondResult r = bond_force(p, Quat::Identity(), pair(i, j));
    CHECK(r.force_on_i.norm() == 0.0);
    CHECK((r.torque_on_i - p.damping_twist * 40.0 * Vec3::UnitZ()).norm() <
          1e-14 * p.damping_twist * 40.0);
  }
  SECTION("bending rate (moment part, after removing the lever-arm torque)") {
    j.w = Vec3(40.0, 0.0, 0.0);
    const BondResult r = bond_force(p, Quat::Identity(), pair(i, j));
    const Vec3 c = 0.5 * ((i.x + kHalfI * Vec3::UnitZ()) + (j.x - kHalfJ * Vec3::UnitZ()));
    const Vec3 moment = r.torque_on_i - (c - i.x).cross(r.force_on_i);
    CHECK((moment - p.damping_bend * 40.0 * Vec3::UnitX()).norm() < 1e-13 * p.damping_bend * 40.0);
  }
}

TEST_CASE("bond: linear and angular momentum balance to round-off in deformed states",
          "[fiber][bond_law]") {
  std::mt19937_64 rng(7);
  const BondParams p = params(0.4);
  for (const bool bent : {false, true}) {
    const auto [i0, j0] = bent ? bent_rest() : straight_rest();
    const Quat rest = bent ? Quat(i0.q.conjugate() * j0.q) : Quat::Identity();
    double worst = 0.0;
    for (int trial = 0; trial < 200; ++trial) {
      Body i = i0, j = j0;
      // Large deformations: 20 % of l_b in position, up to 0.6 rad in orientation.
      i.x += random_vector(rng, 0.2 * kRest);
      j.x += random_vector(rng, 0.2 * kRest);
      i.q = random_rotation(rng, 0.0, 0.6) * i.q;
      j.q = random_rotation(rng, 0.0, 0.6) * j.q;
      i.v = random_vector(rng, 1.0);
      j.v = random_vector(rng, 1.0);
      i.w = random_vector(rng, 300.0);
      j.w = random_vector(rng, 300.0);
      const BondResult r = bond_force(p, rest, pair(i, j));
      // Force on j is -F by construction; the angular balance is the real check:
      // x_i x F + x_j x (-F) + T_i + T_j = 0.
      const Vec3 net =
          i.x.cross(r.force_on_i) - j.x.cross(r.force_on_i) + r.torque_on_i + r.torque_on_j;
      const double scale = r.force_on_i.norm() * (i.x.norm() + j.x.norm()) + r.torque_on_i.norm() +
                           r.torque_on_j.norm();
      worst = std::max(worst, net.norm() / scale);
    }
    INFO((bent ? "bent rest" : "straight rest") << ": worst relative residual " << worst);
    // The terms cancel pairwise ((x_i + rho_i) x F = c x F twice); their rounding is a few
    // eps of the largest term: 1e-14 of the sum of magnitudes is ~50 eps.
    CHECK(worst < 1e-14);
  }
}

TEST_CASE("bond pass: momentum balance over a deformed fiber", "[fiber][bond_pass]") {
  std::mt19937_64 rng(99);
  ElementStore s;
  add_straight_fiber(s, Vec3::Zero(), Vec3(0.03, 0.01, -0.02), 1e-3, 6, 1000.0);
  add_polyline_fiber(s, {Vec3(0, 0.01, 0), Vec3(0.004, 0.012, 0.001), Vec3(0.007, 0.01, 0.004)},
                     1e-3, 1000.0);
  const BondStore rest_bonds = make_bonds(s, {kE, kNu, 0.3}, {1, 0});
  REQUIRE(rest_bonds.bond_count() == 5 + 1);
  for (int trial = 0; trial < 20; ++trial) {
    ElementStore d = s;
    BondStore b = rest_bonds;
    for (std::size_t k = 0; k < d.size(); ++k) {
      d.position[k] += random_vector(rng, 3e-4);
      d.orientation[k] = random_rotation(rng, 0.0, 0.3) * d.orientation[k];
      d.velocity[k] = random_vector(rng, 0.5);
      d.angular_velocity[k] = random_vector(rng, 100.0);
    }
    d.update_axes();
    d.clear_forces();
    compute_bonds(d, b);
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    double f_scale = 0.0, m_scale = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k) {
      force += d.force[k];
      moment += d.position[k].cross(d.force[k]) + d.torque[k];
      f_scale += d.force[k].norm();
      m_scale += d.position[k].norm() * d.force[k].norm() + d.torque[k].norm();
    }
    INFO("trial " << trial);
    // Each bond's contributions cancel pairwise; rounding of the sums: a few eps.
    CHECK(force.norm() < 1e-14 * f_scale);
    CHECK(moment.norm() < 1e-14 * m_scale);
    CHECK(bond_energy(d, b) > 0.0);
  }
}

TEST_CASE("bond: swapping which element is i gives the same physics", "[fiber][bond_law]") {
  // Calling j the lower element needs its axis to point towards the other one: the swapped
  // pair has orientations q_j R and q_i R with R a half turn about the body x axis, and the
  // rest rotation (q_j0 R)^-1 (q_i0 R). The forces and torques on each physical element
  // must be the same.
  const Quat flip(Eigen::AngleAxisd(kPi, Vec3::UnitX()));
  const BondParams p = params(0.3);
  std::mt19937_64 rng(31);
  for (const bool bent : {false, true}) {
    const auto [i0, j0] = bent ? bent_rest() : straight_rest();
    const Quat rest = bent ? Quat(i0.q.conjugate() * j0.q) : Quat::Identity();
    const Quat rest_swapped = bent ? Quat((j0.q * flip).conjugate() * (i0.q * flip)) : rest;
    for (int trial = 0; trial < 100; ++trial) {
      Body i = i0, j = j0;
      i.x += random_vector(rng, 0.1 * kRest);
      j.x += random_vector(rng, 0.1 * kRest);
      i.q = random_rotation(rng, 0.0, 0.5) * i.q;
      j.q = random_rotation(rng, 0.0, 0.5) * j.q;
      i.v = random_vector(rng, 1.0);
      j.v = random_vector(rng, 1.0);
      i.w = random_vector(rng, 300.0);
      j.w = random_vector(rng, 300.0);
      Body i_swapped = j, j_swapped = i;
      i_swapped.q = j.q * flip;
      j_swapped.q = i.q * flip;
      const BondResult r = bond_force(p, rest, pair(i, j));
      const BondResult s = bond_force(p, rest_swapped, pair(i_swapped, j_swapped, kHalfJ, kHalfI));
      INFO((bent ? "bent" : "straight") << " rest, trial " << trial);
      const double fs = r.force_on_i.norm(), ms = r.torque_on_i.norm() + r.torque_on_j.norm();
      // Same expressions in other frames: rounding of a few eps of the magnitudes.
      CHECK((s.force_on_i + r.force_on_i).norm() < 1e-12 * fs);  // on physical j
      CHECK((s.torque_on_i - r.torque_on_j).norm() < 1e-12 * ms);
      CHECK((s.torque_on_j - r.torque_on_i).norm() < 1e-12 * ms);
      CHECK(s.axial_force == Approx(r.axial_force).epsilon(1e-12).margin(1e-12 * fs));
      CHECK(s.energy == Approx(r.energy).epsilon(1e-12));
    }
  }
}

TEST_CASE("bonds built as_given are stress-free in their given shape", "[fiber][bond_store]") {
  ElementStore s;
  add_polyline_fiber(
      s,
      {Vec3(0, 0, 0), Vec3(0.004, 0.001, 0), Vec3(0.007, 0.004, 0.002), Vec3(0.008, 0.008, 0.003)},
      1e-3, 1000.0);
  BondStore b = make_bonds(s, {kE, kNu, 0.1}, {0});
  compute_bonds(s, b);
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    INFO("bond " << k);
    // l_b is the centre distance of the bent pair, the joints coincide, q0 is the present
    // relative rotation: only round-off remains.
    CHECK(b.params(k).rest_length == Approx((s.position[k + 1] - s.position[k]).norm()));
    const BondResult r = bond_result(s, b, k);
    CHECK(r.force_on_i.norm() < 1e-14 * force_scale(b.params(k)));
    CHECK(r.torque_on_i.norm() < 1e-14 * moment_scale(b.params(k)));
  }
  // The same shape with a straight rest is strongly loaded (the test can fail).
  BondStore straight = make_bonds(s, {kE, kNu, 0.1}, {1});
  s.clear_forces();
  compute_bonds(s, straight);
  CHECK(bond_result(s, straight, 0).torque_on_i.norm() > 0.1 * moment_scale(straight.params(0)));
}

TEST_CASE("bond pass: any thread count gives the per-bond sum bit for bit", "[fiber][bond_pass]") {
  // compute_bonds evaluates each bond once while walking a thread's range of elements and
  // evaluates the bond below a range's first element again; 1 200 elements (above the
  // parallel threshold) split into 2 and 3 ranges put range starts inside fibers, at
  // fiber starts, and next to the unused entry of a fiber's last element.
  std::mt19937_64 rng(7);
  ElementStore s;
  for (int f = 0; f < 120; ++f) {
    const Vec3 start = random_vector(rng, 0.05);
    add_straight_fiber(s, start, start + Vec3(0.02, 0.003 * f / 120.0, 0.001), 1e-3, 10, 1000.0);
  }
  for (std::size_t k = 0; k < s.size(); ++k) {
    s.position[k] += random_vector(rng, 2e-4);
    s.orientation[k] = random_rotation(rng, 0.0, 0.2) * s.orientation[k];
    s.velocity[k] = random_vector(rng, 0.5);
    s.angular_velocity[k] = random_vector(rng, 100.0);
  }
  s.update_axes();
  BondStore b = make_bonds(s, {kE, kNu, 0.3});
  // The reference: every bond evaluated on its own, each element adding the bond below
  // and then the bond above, as the pass documents.
  std::vector<Vec3> force(s.size(), Vec3::Zero()), torque(s.size(), Vec3::Zero());
  for (std::size_t i = 0; i < s.size(); ++i) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    if (i > 0 && b.active[i - 1]) {
      const BondResult r = bond_result(s, b, i - 1);
      f -= r.force_on_i;
      t += r.torque_on_j;
    }
    if (b.active[i]) {
      const BondResult r = bond_result(s, b, i);
      f += r.force_on_i;
      t += r.torque_on_i;
    }
    force[i] = f;
    torque[i] = t;
  }
  const int saved = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    ElementStore d = s;
    d.clear_forces();
    compute_bonds(d, b);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (d.force[i] != force[i] || d.torque[i] != torque[i] ||
          (b.active[i] && b.axial_force[i] != bond_result(s, b, i).axial_force))
        ++differ;
    INFO(threads << " threads");
    CHECK(differ == 0);  // bit for bit: the same arithmetic in the same order
  }
  omp_set_num_threads(saved);
}
