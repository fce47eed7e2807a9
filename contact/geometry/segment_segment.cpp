// Segment-segment contact geometry; the method is described in segment_segment.h and
// docs/contact-physics.md.
#include "contact/geometry/segment_segment.h"

#include <algorithm>
#include <cmath>

#include "contact/geometry/relative_curvature.h"

namespace fiberdem {
namespace {

// sin^2 of the angle below which two axes count as parallel. Only a guard against 0/0:
// with the cross-product form of the line parameter, any clamped choice is within
// h sin(theta) < 1e-12 h of the true distance there.
constexpr double kParallelSin2 = 1e-24;
// |Q - P| below this fraction of r_i + r_j: the axes meet and (Q - P) has no direction
// worth trusting (its round-off is ~1e-16 of the coordinates).
constexpr double kMeetingFraction = 1e-9;

struct AxisPoints {
  double u = 0.0, w = 0.0;  // metres along each axis from its centre
};

AxisPoints closest_on_axes(const Capsule& a, const Capsule& b, const Vec3& axis_cross,
                           double sin2) {
  const Vec3& d1 = a.axis;
  const Vec3& d2 = b.axis;
  const double h1 = a.half_length, h2 = b.half_length;
  const Vec3 ab = b.centre - a.centre;
  const double cosine = d1.dot(d2);
  const double foot_b_on_a = d1.dot(ab);   // axial coordinate on a of the centre of b
  const double foot_a_on_b = -d2.dot(ab);  // axial coordinate on b of the centre of a

  AxisPoints p;
  if (h1 == 0.0) {
    p.u = 0.0;
  } else if (sin2 > kParallelSin2) {
    // Closest points of the two lines, u = ((c_b - c_a) x d2).(d1 x d2) / |d1 x d2|^2.
    // The numerator's round-off is ~eps |ab| sin(theta), so u stays meaningful far below
    // the angles where 1 - cos^2 would have cancelled to nothing.
    p.u = std::clamp(ab.cross(d2).dot(axis_cross) / sin2, -h1, h1);
  } else {
    // Parallel: every point of the overlap of the projections is closest; take its middle.
    const double lo = std::max(-h1, foot_b_on_a - h2), hi = std::min(h1, foot_b_on_a + h2);
    p.u = lo <= hi ? 0.5 * (lo + hi) : (foot_b_on_a > 0.0 ? h1 : -h1);
  }
  p.w = foot_a_on_b + p.u * cosine;
  if (p.w < -h2 || p.w > h2) {
    p.w = std::clamp(p.w, -h2, h2);
    p.u = std::clamp(foot_b_on_a + p.w * cosine, -h1, h1);
  }
  return p;
}

// Unit normal when the two axes meet: normal to both axes, sign fixed by a rule that
// depends on the geometry only (towards the centre of b if that decides, else the largest
// component positive).
Vec3 normal_of_meeting_axes(const Capsule& a, const Capsule& b, const Vec3& axis_cross,
                            double sin2) {
  Vec3 n = sin2 > kParallelSin2 ? Vec3(axis_cross / std::sqrt(sin2)) : any_perpendicular(a.axis);
  const double towards_b = n.dot(b.centre - a.centre);
  if (std::abs(towards_b) > kMeetingFraction * (a.radius + b.radius)) {
    if (towards_b < 0.0) n = -n;
  } else {
    Eigen::Index k;
    n.cwiseAbs().maxCoeff(&k);
    if (n[k] < 0.0) n = -n;
  }
  return n;
}

// Depth sum g(X) = (r_a - dist(X, axis a)) + (r_b - dist(X, axis b)) along the chord
// X = x0 + lambda m, and its derivative in lambda. g is concave (a distance to a convex
// set is convex), g(0) >= delta > 0, so {g > 0} is one interval around lambda = 0.
struct ChordFunction {
  const Capsule& a;
  const Capsule& b;
  Vec3 x0, m;

  void evaluate(double lambda, double& g, double& slope) const {
    const Vec3 x = x0 + lambda * m;
    g = a.radius + b.radius;
    slope = 0.0;
    for (const Capsule* c : {&a, &b}) {
      const double u = std::clamp((x - c->centre).dot(c->axis), -c->half_length, c->half_length);
      const Vec3 away = x - (c->centre + u * c->axis);
      const double d = away.norm();
      g -= d;
      if (d > 0.0) slope -= away.dot(m) / d;
    }
  }

  // lambda > 0 with g(direction * lambda) = 0, by Newton's method kept inside a bracket.
  // Started outside the interval (g < 0), Newton on a concave function approaches the
  // root monotonically from outside; bisection covers the flat parts (parallel overlap).
  double root(double direction, double guess, double outside, double tolerance) const {
    double inside_bound = 0.0, outside_bound = outside;
    double lambda = std::min(guess, outside);
    for (int iteration = 0; iteration < 80; ++iteration) {
      double g, slope;
      evaluate(direction * lambda, g, slope);
      slope *= direction;
      if (g > 0.0) {
        inside_bound = lambda;
      } else {
        outside_bound = lambda;
      }
      double next = slope < 0.0 ? lambda - g / slope : -1.0;
      if (!(next > inside_bound && next < outside_bound)) {
        next = 0.5 * (inside_bound + outside_bound);
      }
      const double step = std::abs(next - lambda);
      lambda = next;
      if (step <= tolerance || outside_bound - inside_bound <= tolerance) break;
    }
    return lambda;
  }
};

ContactPattern pattern_of(const Capsule& a, double u, const Capsule& b, double w) {
  const bool end_a = a.half_length == 0.0 || std::abs(u) == a.half_length;
  const bool end_b = b.half_length == 0.0 || std::abs(w) == b.half_length;
  if (end_a && end_b) return ContactPattern::end_end;
  if (end_a || end_b) return ContactPattern::end_side;
  return ContactPattern::side_side;
}

}  // namespace

double distance_to_axis(const Capsule& c, const Vec3& x) {
  const double u = std::clamp((x - c.centre).dot(c.axis), -c.half_length, c.half_length);
  return (x - (c.centre + u * c.axis)).norm();
}

AxisParameters closest_axis_parameters(const Capsule& a, const Capsule& b) {
  const Vec3 axis_cross = a.axis.cross(b.axis);
  const AxisPoints p = closest_on_axes(a, b, axis_cross, axis_cross.squaredNorm());
  return {a.half_length > 0.0 ? p.u / a.half_length : 0.0,
          b.half_length > 0.0 ? p.w / b.half_length : 0.0};
}

ContactGeometry segment_segment(const Capsule& a, const Capsule& b) {
  const Vec3 axis_cross = a.axis.cross(b.axis);
  const double sin2 = axis_cross.squaredNorm();
  const AxisPoints ax = closest_on_axes(a, b, axis_cross, sin2);
  const Vec3 p = a.centre + ax.u * a.axis;
  const Vec3 q = b.centre + ax.w * b.axis;
  const Vec3 pq = q - p;
  const double distance = pq.norm();
  const double radius_sum = a.radius + b.radius;

  ContactGeometry g;
  g.normal = distance > kMeetingFraction * radius_sum
                 ? Vec3(pq / distance)
                 : normal_of_meeting_axes(a, b, axis_cross, sin2);
  g.overlap = radius_sum - distance;
  g.touching = g.overlap > 0.0;
  g.s = a.half_length > 0.0 ? ax.u / a.half_length : 0.0;
  g.t = b.half_length > 0.0 ? ax.w / b.half_length : 0.0;
  g.pattern = pattern_of(a, ax.u, b, ax.w);
  g.crossing_sine = std::min(1.0, std::sqrt(sin2));

  const Vec3 x0 = p + (a.radius - 0.5 * g.overlap) * g.normal;
  g.point = x0;
  if (g.touching) {
    // The chord through x0 along the weakest relative curvature (cap weights taken at x0).
    const RelativeCurvature k0 = relative_curvature(
        g.normal, a.axis, a.radius,
        cap_weight((x0 - a.centre).dot(a.axis), a.half_length, a.radius), b.axis, b.radius,
        cap_weight((x0 - b.centre).dot(b.axis), b.half_length, b.radius));
    const ChordFunction chord{a, b, x0, k0.major_direction};
    // Beyond this distance x0 + lambda m is farther than r from both axes, so g <= 0.
    const double outside = std::max((x0 - a.centre).norm() + a.half_length + a.radius,
                                    (x0 - b.centre).norm() + b.half_length + b.radius);
    // First guess: a little beyond the Hertz ellipse, sqrt(2 delta / K_min).
    const double guess = k0.min > 0.0 ? 1.2 * std::sqrt(2.0 * g.overlap / k0.min) : outside;
    // 1e-12 of the radii: far below anything the force can resolve, and a few Newton
    // steps from any start (quadratic convergence).
    const double tolerance = 1e-12 * radius_sum;
    const double forward = chord.root(+1.0, guess, outside, tolerance);
    const double backward = chord.root(-1.0, guess, outside, tolerance);
    g.line_length = forward + backward;
    g.point = x0 + (0.5 * (forward - backward)) * k0.major_direction;

    g.cap_weight_i = cap_weight((g.point - a.centre).dot(a.axis), a.half_length, a.radius);
    g.cap_weight_j = cap_weight((g.point - b.centre).dot(b.axis), b.half_length, b.radius);
    const RelativeCurvature k = relative_curvature(g.normal, a.axis, a.radius, g.cap_weight_i,
                                                   b.axis, b.radius, g.cap_weight_j);
    g.curvature_min = k.min;
    g.curvature_max = k.max;
  }
  g.lever_i = g.point - a.centre;
  g.lever_j = g.point - b.centre;
  return g;
}

}  // namespace fiberdem
