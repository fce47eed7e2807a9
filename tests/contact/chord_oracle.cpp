// The contact chord from its definition (docs/contact-physics.md, "The contact chord",
// "Cap weights", "Relative curvature"); see chord_oracle.h.
#include "tests/contact/chord_oracle.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace fiberdem::oracle {
namespace {

// n-point Gauss-Legendre nodes and weights on [-1, 1], by Newton's method on P_n from the
// Chebyshev guesses (converged to round-off: the step is checked against 1e-16).
struct GaussRule {
  std::array<double, 10> node{}, weight{};
  GaussRule() {
    constexpr int n = 10;
    for (int i = 0; i < n; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double derivative = 1.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0, p1 = x;  // P_0, P_1, then the recurrence up to P_n
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        derivative = n * (x * p1 - p0) / (x * x - 1.0);
        const double step = p1 / derivative;
        x -= step;
        if (std::abs(step) < 1e-16) break;
      }
      node[i] = x;
      weight[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
    }
  }
};

const GaussRule& gauss() {
  static const GaussRule rule;
  return rule;
}

// Distance from x to the axis segment of c: to the nearest point of the segment.
double distance_to_segment(const Capsule& c, const Vec3& x) {
  const double along = std::clamp((x - c.centre).dot(c.axis), -c.half_length, c.half_length);
  return (x - (c.centre + along * c.axis)).norm();
}

// The fraction of the axial window [zeta - r/4, zeta + r/4] that lies beyond [-h, h].
double cap_weight_of(const Capsule& c, const Vec3& x) {
  const double zeta = (x - c.centre).dot(c.axis), half_window = 0.25 * c.radius;
  const double inside = std::max(0.0, std::min(zeta + half_window, c.half_length) -
                                          std::max(zeta - half_window, -c.half_length));
  return 1.0 - inside / (2.0 * half_window);
}

struct Curvature {
  double min = 0.0, max = 0.0;
  Vec3 weakest = Vec3::UnitX();  // unit, in the tangent plane, along which K = min
};

// K = sum over both bodies of (1/r)(I - n n^T) - (1 - w)(1/r) p p^T, p = axis - (axis.n) n,
// restricted to the tangent plane and diagonalised.
Curvature relative_curvature_of(const Capsule& a, double w_a, const Capsule& b, double w_b,
                                const Vec3& n) {
  Eigen::Matrix3d k = Eigen::Matrix3d::Zero();
  for (const auto& [c, w] : {std::pair<const Capsule&, double>{a, w_a}, {b, w_b}}) {
    const Vec3 p = c.axis - c.axis.dot(n) * n;
    k += (Eigen::Matrix3d::Identity() - n * n.transpose()) / c.radius -
         (1.0 - w) / c.radius * p * p.transpose();
  }
  const Vec3 helper = std::abs(n.x()) < 0.5 ? Vec3::UnitX() : Vec3::UnitZ();
  const Vec3 e1 = n.cross(helper).normalized(), e2 = n.cross(e1);
  Eigen::Matrix2d plane;
  plane << e1.dot(k * e1), e1.dot(k * e2), e2.dot(k * e1), e2.dot(k * e2);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(plane);
  Curvature out;
  out.min = std::max(0.0, solver.eigenvalues()[0]);
  out.max = solver.eigenvalues()[1];
  out.weakest = (solver.eigenvectors()(0, 0) * e1 + solver.eigenvectors()(1, 0) * e2).normalized();
  return out;
}

}  // namespace

Chord contact_chord(const Capsule& a, const Capsule& b, const Vec3& p, const Vec3& normal,
                    double overlap, int pieces) {
  const double radius_sum = a.radius + b.radius;
  const Vec3 x0 = p + (a.radius - 0.5 * overlap) * normal;
  const Curvature k0 =
      relative_curvature_of(a, cap_weight_of(a, x0), b, cap_weight_of(b, x0), normal);
  const Vec3 m = k0.weakest;
  const auto depth = [&](double lambda) {
    const Vec3 x = x0 + lambda * m;
    return radius_sum - distance_to_segment(a, x) - distance_to_segment(b, x);
  };

  // Each end: bisection between lambda = 0 (depth delta > 0) and a distance beyond which
  // x is farther than r from both segments (depth < 0), down to 1e-15 of the radii.
  const double outside = 2.0 * std::max((x0 - a.centre).norm() + a.half_length + a.radius,
                                        (x0 - b.centre).norm() + b.half_length + b.radius);
  const auto end = [&](double direction) {
    double inside = 0.0, beyond = outside;
    while (beyond - inside > 1e-15 * radius_sum) {
      const double mid = 0.5 * (inside + beyond);
      if (mid <= inside || mid >= beyond) break;
      (depth(direction * mid) > 0.0 ? inside : beyond) = mid;
    }
    return 0.5 * (inside + beyond);
  };
  const double forward = end(1.0), backward = end(-1.0);

  // Integral and first moment of the depth over [-backward, forward], split where a foot
  // on an axis reaches a segment end (the depth is analytic between), each piece on
  // `pieces` equal sub-intervals.
  std::vector<double> cuts{-backward, forward};
  for (const Capsule* c : {&a, &b}) {
    const double start = (x0 - c->centre).dot(c->axis), along = m.dot(c->axis);
    if (along == 0.0) continue;
    for (const double e : {-c->half_length, c->half_length}) {
      const double cut = (e - start) / along;
      if (cut > -backward && cut < forward) cuts.push_back(cut);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  double integral = 0.0, moment = 0.0;
  const GaussRule& rule = gauss();
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double width = (cuts[i + 1] - cuts[i]) / pieces;
    for (int s = 0; s < pieces; ++s) {
      const double mid = cuts[i] + (s + 0.5) * width;
      for (std::size_t q = 0; q < rule.node.size(); ++q) {
        const double lambda = mid + 0.5 * width * rule.node[q];
        const double g = depth(lambda);
        integral += 0.5 * width * rule.weight[q] * g;
        moment += 0.5 * width * rule.weight[q] * g * lambda;
      }
    }
  }

  // The blend towards the isotropic chord below an anisotropy of 0.2.
  const double own = std::min(1.0, (k0.max - k0.min) / (k0.max + k0.min) / 0.2);
  const double isotropic_length = 2.0 * std::sqrt(2.0 * overlap / (0.5 * (k0.min + k0.max)));
  Chord out;
  out.line_length = own * (forward + backward) + (1.0 - own) * isotropic_length;
  out.line_depth_integral = own * integral + (1.0 - own) * (2.0 / 3.0) * isotropic_length * overlap;
  out.point = x0 + own * (moment / integral) * m;
  out.cap_weight_i = cap_weight_of(a, out.point);
  out.cap_weight_j = cap_weight_of(b, out.point);
  const Curvature k = relative_curvature_of(a, out.cap_weight_i, b, out.cap_weight_j, normal);
  out.curvature_min = k.min;
  out.curvature_max = k.max;
  return out;
}

}  // namespace fiberdem::oracle
