// Segment-segment contact geometry; the method is described in segment_segment.h and
// docs/contact-physics.md.
#include "contact/geometry/segment_segment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "contact/geometry/relative_curvature.h"

namespace fiberdem {
namespace {

// sin^2 of the angle below which two axes count as parallel. Only a guard against 0/0:
// with the cross-product form of the line parameter, any clamped choice is within
// h sin(theta) < 1e-12 h of the true distance there.
constexpr double kParallelSin2 = 1e-24;
// detail::kMeetingFraction (segment_segment.h): |Q - P| below this fraction of r_i + r_j:
// the axes meet and (Q - P) has no direction worth trusting (its round-off is ~1e-16 of the
// coordinates).
using detail::kMeetingFraction;
// detail::kIsotropyBlend: below this anisotropy (K_max - K_min)/(K_max + K_min) of the
// relative curvature (i.e. K_max/K_min < 1.5) the chord is blended towards the isotropic
// estimate (see below).
using detail::kIsotropyBlend;
// detail::kNegligibleAnisotropy: anisotropy below which the chord's blend weight
// (anisotropy / kIsotropyBlend) is taken as zero and the chord is not searched.
using detail::kNegligibleAnisotropy;

// sin^2 above which touching_geometry first tests the distance of the axis lines, and the
// relative margin of that test on the squared distance (see there).
constexpr double kLineTestSin2 = 1e-8;
constexpr double kLineTestMargin = 1.0 + 1e-6;

// Nodes and weights of 4-point Gauss-Legendre on [-1, 1] (exact to degree 7).
constexpr double kGaussNodes[2] = {0.3399810435848563, 0.8611363115940526};
constexpr double kGaussWeights[2] = {0.6521451548625461, 0.3478548451374538};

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

using detail::normal_of_meeting_axes;

// Integral of max(0, depth) over [lo, hi] and its first moment, by 4-point Gauss-Legendre,
// added to integral and moment (depth analytic on the piece).
template <class Depth>
void gauss_piece(const Depth& depth, double lo, double hi, double& integral, double& moment) {
  const double mid = 0.5 * (lo + hi);
  const double half = 0.5 * (hi - lo);
  if (!(half > 0.0)) return;
  for (int k = 0; k < 2; ++k) {
    for (const double side : {-1.0, 1.0}) {
      const double lambda = mid + side * half * kGaussNodes[k];
      const double g = std::max(0.0, depth(lambda));
      integral += half * kGaussWeights[k] * g;
      moment += half * kGaussWeights[k] * g * lambda;
    }
  }
}

struct Chord {
  double backward = 0.0, forward = 0.0;  // the chord is [-backward, forward] along m
  double integral = 0.0;                 // integral of the depth along it, m^2
  double centre = 0.0;                   // its depth-weighted centre, m from x0
};

// A quadratic in lambda: a squared distance along the chord on one piece (ChordAxis::piece).
struct Quadratic {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0;
  double at(double lambda) const { return c0 + lambda * (c1 + lambda * c2); }
  Quadratic flipped() const { return {c0, -c1, c2}; }  // in -lambda
};

// The depth sum on one piece, R - sqrt(A) - sqrt(B) (A, B: the squared distances there).
struct PieceDepth {
  Quadratic a, b;
  double radius_sum = 0.0;
  double operator()(double lambda) const {
    return radius_sum - std::sqrt(std::max(0.0, a.at(lambda))) -
           std::sqrt(std::max(0.0, b.at(lambda)));
  }
};

// The chord end on a piece: the larger root lambda* of g = R - sqrt(A) - sqrt(B), from a
// lambda_0 below it with g(lambda_0) > 0 (the start of the piece). A and B are squared
// distances to a line or a point for every lambda (not only on the piece), so sqrt(A) and
// sqrt(B) are convex and g is concave: lambda* is the upper end of {g > 0}. Each step solves a
// quadratic in closed form:
// - for any u, v > 0, sqrt(A) <= (A + u^2)/(2u) (AM-GM, equal at A = u^2), so g >= g_lin =
//   R - (A + u^2)/(2u) - (B + v^2)/(2v), a concave quadratic whose larger root is therefore
//   at most lambda*;
// - at the root u + v = R and u - v = (A - B)/R, so the step takes u + v = R and u - v = s =
//   (A - B)/R at the current lambda_k; then g_lin = 0 is P(lambda) = v A + u B - R u v = 0
//   (P = -2 u v g_lin), and at the root g_lin(lambda*) = -(s* - s)^2 R/(8 u v): the next
//   iterate's error is second order in s* - s = (D(lambda*) - D(lambda_k))/R, D = A - B
//   (D' ~ lambda), that is (lambda* - lambda_k)^2 times ~ (D'/R)^2/(2|g'|), smaller than
//   Newton's constant g''/(2|g'|) by ~ (lambda/R)^2 (the chord is short against the radii);
// - g_lin(lambda_k) = g(lambda_k) - O(g(lambda_k)^2 / rho) > 0 while g <= delta is small
//   against the distances (rho = r - delta/2), so the larger root is in (lambda_k, lambda*]:
//   the iterates rise monotonically to lambda*, the exact fixed point (there u, v are the
//   square roots themselves).
// It stops when the next iterate's error is bounded below tolerance: from the two facts above,
// lambda* - lambda_{k+1} <= |g_lin(lambda*)| / |g_lin'(lambda_{k+1})| = (s* - s)^2 R / (4 q) (g_lin
// concave; q = sqrt of the discriminant, |P'| at the root), and with D'' = 2 (a.c2 - b.c2) in
// [-2, 2] and the error below the step Delta (quadratic convergence), |s* - s| <= (|D'| +
// 2 Delta) 2 Delta / R, so the error is at most (|D'| + 2 Delta)^2 Delta^2 / (R q), D' at
// lambda_{k+1}. This saves the step that would only confirm convergence: from the start of a
// piece two or three steps reach 1e-12 of the radii at the overlaps of a packing (delta ~
// 1e-3 r, chord ~ 0.05 r). The larger root of c2 x^2 + c1 x + c0 (c2 >= 0) is taken in the
// form without cancellation for either sign of c1.
double piece_root(const Quadratic& a, const Quadratic& b, double radius_sum, double lambda,
                  double tolerance) {
  const Quadratic gap{a.c0 - b.c0, a.c1 - b.c1, a.c2 - b.c2};  // D = A - B
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double s = gap.at(lambda) / radius_sum;
    const double u = 0.5 * (radius_sum + s), v = 0.5 * (radius_sum - s);
    if (!(u > 0.0 && v > 0.0)) break;  // |s| < R inside the chord (|u - v| < u + v)
    const double c2 = v * a.c2 + u * b.c2, c1 = v * a.c1 + u * b.c1;
    const double c0 = v * a.c0 + u * b.c0 - radius_sum * u * v;
    const double q = std::sqrt(std::max(0.0, c1 * c1 - 4.0 * c2 * c0));
    const double next = c1 > 0.0 ? -2.0 * c0 / (c1 + q) : (q - c1) / (2.0 * c2);
    if (!std::isfinite(next)) break;
    const double step = std::abs(next - lambda);
    lambda = next;
    const double slope_gap = std::abs(gap.c1 + 2.0 * gap.c2 * lambda) + 2.0 * step;
    if (step <= tolerance || slope_gap * slope_gap * step * step <= tolerance * radius_sum * q)
      break;
  }
  return lambda;
}

// Half length L of the even chord g(lambda) = R - sqrt(rho_a^2 + sigma_a lambda^2) -
// sqrt(rho_b^2 + sigma_b lambda^2), R = r_a + r_b, rho = r - delta/2, in closed form. With
// u, v the two square roots at x = L^2: u + v = R, so u - v = (u^2 - v^2)/R and 2 R u =
// R^2 + A - B + (sigma_a - sigma_b) x (A = rho_a^2, B = rho_b^2); squared, with u^2 = A +
// sigma_a x, a quadratic in x:
//   k^2 x^2 - c x + c_0 = 0,  k = sigma_a - sigma_b,
//   c = 2 (sigma_a (R^2 - A + B) + sigma_b (R^2 + A - B)) > 0 (R > rho_a + rho_b),
//   c_0 = (R^2 + A - B)^2 - 4 R^2 A = ((R - rho_a)^2 - B)((R + rho_a)^2 - B)
//       = 4 r_a r_b delta (2 R - delta)   (R - rho_a - rho_b = delta: no cancellation).
// Squaring admits the branch |u - v| = R, whose root is the larger (|u - v| < u + v, both
// grow with x); the chord's is the smaller, x = 2 c_0 / (c + sqrt(c^2 - 4 k^2 c_0)), where
// 4 k^2 c_0 / c^2 ~ delta/R: no cancellation either.
double even_chord_reach(double r_a, double r_b, double overlap, double rho_a, double sigma_a,
                        double rho_b, double sigma_b) {
  const double radius_sum = r_a + r_b;
  const double r2 = radius_sum * radius_sum, a2 = rho_a * rho_a, b2 = rho_b * rho_b;
  const double k = sigma_a - sigma_b;
  const double c = 2.0 * (sigma_a * (r2 - a2 + b2) + sigma_b * (r2 + a2 - b2));
  const double c0 = 4.0 * r_a * r_b * overlap * (2.0 * radius_sum - overlap);
  return std::sqrt(2.0 * c0 / (c + std::sqrt(std::max(0.0, c * c - 4.0 * k * k * c0))));
}

// The depth along the chord in scalars. x0 lies on the line through P along n and on the
// line through Q: x0 - P = rho_a n, x0 - Q = -rho_b n, rho = r - delta/2 (where the axes
// meet, n is set by a rule and x0 - Q is off that by at most 2 |Q - P| < 2e-9 (r_i + r_j)).
// So for X = x0 + lambda m (m normal to n) and F = P or Q on an axis, |X - F|^2 = rho^2 +
// lambda^2, and the squared distance of X from the axis segment is
//   d^2 = rho^2 + lambda^2 + (t - clamp(t))^2 - (t - f)^2,
// t = z + lambda along the axial coordinate of X's foot on the axis line (z that of x0,
// along = m.axis), f that of F, clamp to [-h, h] (Pythagoras on the line, plus the part of
// the foot beyond the segment). Each evaluation is a few multiply-adds and a square root.
struct ChordAxis {
  double rho2 = 0.0;   // rho^2
  double z = 0.0;      // axial coordinate of x0's foot (f itself on a side)
  double f = 0.0;      // axial coordinate of F
  double along = 0.0;  // m.axis (0 for a sphere: it has no foot to move)
  double h = 0.0;      // half length
  double sigma = 1.0;  // d^2 = rho^2 + sigma lambda^2 while the foot keeps its piece
  bool cap = false;    // touched with an end sphere (F at an end)

  ChordAxis(const Capsule& c, double f_of_f, double z_of_x0, double rho, const Vec3& m)
      : rho2(rho * rho), f(f_of_f), h(c.half_length) {
    cap = h > 0.0 && std::abs(f) == h;
    along = h > 0.0 ? m.dot(c.axis) : 0.0;
    // On a side the foot of x0 is F's (x0 - F is normal to the axis).
    z = cap ? z_of_x0 : f;
    sigma = cap ? 1.0 : (1.0 - along) * (1.0 + along);
  }
  // Whether the foot of x0 + lambda m keeps x0's piece: inside the segment on a side, beyond
  // the end on an end sphere (the foot is linear in lambda: checking chord ends suffices).
  // There d^2 = rho^2 + sigma lambda^2.
  bool keeps(double lambda) const {
    const double t = z + lambda * along;
    return cap ? (f > 0.0 ? t >= h : t <= -h) : std::abs(t) <= h;
  }
  // d^2 on the piece of the line that holds lambda (the foot of x0 + lambda m inside the
  // segment, or beyond one end of it), a quadratic in lambda there (t = z + lambda along):
  //   inside:     rho^2 + lambda^2 - (t - f)^2
  //             = rho^2 - e^2 - 2 e along lambda + (1 - along^2) lambda^2,  e = z - f,
  //   beyond +-h: rho^2 + lambda^2 + (t -+ h)^2 - (t - f)^2
  //             = rho^2 + (f -+ h)(2 z -+ h - f) + 2 along (f -+ h) lambda + lambda^2
  // (the distance to the axis line, and to the end point). On x0's piece it is rho^2 +
  // sigma lambda^2 (z = f on a side, f = +-h on an end sphere).
  Quadratic piece(double lambda) const {
    const double t = z + lambda * along;
    if (t > h || t < -h) {
      const double end = t > h ? h : -h;
      return {rho2 + (f - end) * (2.0 * z - end - f), 2.0 * along * (f - end), 1.0};
    }
    const double e = z - f;
    return {rho2 - e * e, -2.0 * e * along, (1.0 - along) * (1.0 + along)};
  }
};

// The chord of the depth sum g(lambda) = R - d_a - d_b, R = r_a + r_b, along m through x0 (u,
// w: axial coordinates of P and Q; z_a, z_b: those of x0). g is concave (a distance to a
// convex set is convex), g(0) = delta > 0, so {g > 0} is one interval around lambda = 0.
// - While both feet keep their pieces (each body a sphere, touched on its side with the
//   foot inside, or touched with an end sphere with the foot beyond that end) g is even,
//   R - sqrt(rho_a^2 + sigma_a lambda^2) - sqrt(rho_b^2 + sigma_b lambda^2), and its root
//   is even_chord_reach. When the feet keep their pieces there, that is the chord (the
//   Hertz patch of a crossing: a sphere, an element across a joint, a single-element sphere
//   on a cylinder side); its point is x0.
// - Else, on each side where a foot leaves its piece before the even reach (an end sphere's
//   foot crossing the end's plane: the partner lies along the element near its end, most
//   chords near joints; a side's foot leaving its segment), the line is cut at the points
//   where a foot crosses a segment end. On each piece both squared distances are quadratics
//   (ChordAxis::piece); the pieces are walked outwards to the first whose far end is outside,
//   and the chord end is the root there (piece_root). Without an even reach (parallel sides:
//   sigma_a + sigma_b ~ 0) the walk starts the same way, at x0.
// The integral of g and its first moment: the 4-point rule on each piece between the points
// where a foot on an axis crosses a segment end (g is analytic inside a piece: square roots
// of quadratics whose curvature scale, ~r, is much longer than the chord across the axes),
// on each half of an even chord.
Chord chord_of(const Capsule& a, double u, double z_a, const Capsule& b, double w, double z_b,
               double overlap, const Vec3& m) {
  const double rho_a = a.radius - 0.5 * overlap, rho_b = b.radius - 0.5 * overlap;
  const ChordAxis ca(a, u, z_a, rho_a, m), cb(b, w, z_b, rho_b, m);
  const double radius_sum = a.radius + b.radius;
  const bool has_reach = rho_a > 0.0 && rho_b > 0.0 && ca.sigma + cb.sigma > 1e-12;
  const double reach =
      has_reach ? even_chord_reach(a.radius, b.radius, overlap, rho_a, ca.sigma, rho_b, cb.sigma)
                : 0.0;
  const bool forward_even = has_reach && ca.keeps(reach) && cb.keeps(reach);
  const bool backward_even = has_reach && ca.keeps(-reach) && cb.keeps(-reach);
  if (forward_even && backward_even) {
    const auto even_depth = [&](double lambda) {
      return radius_sum - std::sqrt(ca.rho2 + ca.sigma * lambda * lambda) -
             std::sqrt(cb.rho2 + cb.sigma * lambda * lambda);
    };
    double integral = 0.0, moment = 0.0;
    gauss_piece(even_depth, 0.0, reach, integral, moment);
    return Chord{reach, reach, 2.0 * integral, 0.0};  // even: twice the half, centred on x0
  }
  // The points where a foot crosses a segment end, sorted: the pieces of the line.
  std::array<double, 4> cuts{};
  int count = 0;
  for (const ChordAxis* c : {&ca, &cb}) {
    if (std::abs(c->along) < 1e-12) continue;  // the chord crosses this axis: one foot only
    for (const double bound : {-c->h, c->h})
      cuts[count++] = (bound - c->z) / c->along;
  }
  for (int i = 1; i < count; ++i) {  // insertion sort of at most 4 values
    for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; --j)
      std::swap(cuts[j], cuts[j - 1]);
  }
  const auto piece_at = [&](double lambda) {
    return PieceDepth{ca.piece(lambda), cb.piece(lambda), radius_sum};
  };
  // 1e-12 of the radii: far below anything the force can resolve.
  const double tolerance = 1e-12 * radius_sum;
  // The chord end in a direction: the even reach where both feet keep x0's piece up to it;
  // else the pieces are walked outwards from x0 to the first whose far end is outside (g <= 0,
  // or the last, unbounded piece), and the end is the root on that piece (piece_root, from the
  // piece's start, where g > 0).
  const auto end = [&](double direction, bool even) {
    if (even) return reach;
    double lo = 0.0;  // start of the current piece, along direction
    for (int k = 0; k <= count; ++k) {
      const bool last = k == count;
      const double hi = last ? lo : direction * cuts[direction > 0.0 ? k : count - 1 - k];
      if (hi < lo) continue;  // behind x0
      const PieceDepth g = piece_at(direction * (last ? lo + radius_sum : 0.5 * (lo + hi)));
      if (!last && g(direction * hi) > 0.0) {
        lo = hi;
        continue;
      }
      return direction > 0.0 ? piece_root(g.a, g.b, radius_sum, lo, tolerance)
                             : piece_root(g.a.flipped(), g.b.flipped(), radius_sum, lo, tolerance);
    }
    return lo;  // not reached: the last piece always returns
  };
  Chord chord;
  chord.forward = end(1.0, forward_even);
  chord.backward = end(-1.0, backward_even);
  // The 4-point rule on each piece inside the chord.
  double moment = 0.0, lo = -chord.backward;
  for (int k = 0; k <= count; ++k) {
    const double hi = k < count ? std::min(cuts[k], chord.forward) : chord.forward;
    if (!(hi > lo)) continue;
    gauss_piece(piece_at(0.5 * (lo + hi)), lo, hi, chord.integral, moment);
    lo = hi;
  }
  chord.centre =
      chord.integral > 0.0 ? moment / chord.integral : 0.5 * (chord.forward - chord.backward);
  return chord;
}

ContactPattern pattern_of(const Capsule& a, double u, const Capsule& b, double w) {
  const bool end_a = a.half_length == 0.0 || std::abs(u) == a.half_length;
  const bool end_b = b.half_length == 0.0 || std::abs(w) == b.half_length;
  if (end_a && end_b) return ContactPattern::end_end;
  if (end_a || end_b) return ContactPattern::end_side;
  return ContactPattern::side_side;
}

// Step 1 of segment_segment: the closest points of the axes and their distance.
struct AxisStep {
  Vec3 axis_cross;
  double sin2;
  AxisPoints ax;
  Vec3 p, pq;  // P, and Q - P
  double distance, radius_sum;
};

AxisStep axis_step(const Capsule& a, const Capsule& b, const Vec3& axis_cross, double sin2) {
  AxisStep st;
  st.axis_cross = axis_cross;
  st.sin2 = sin2;
  st.ax = closest_on_axes(a, b, st.axis_cross, st.sin2);
  st.p = a.centre + st.ax.u * a.axis;
  const Vec3 q = b.centre + st.ax.w * b.axis;
  st.pq = q - st.p;
  st.distance = st.pq.norm();
  st.radius_sum = a.radius + b.radius;
  return st;
}

AxisStep axis_step(const Capsule& a, const Capsule& b) {
  const Vec3 axis_cross = a.axis.cross(b.axis);
  return axis_step(a, b, axis_cross, axis_cross.squaredNorm());
}

// Steps 2-4 from step 1, written into g: every field when the capsules touch; else the
// fields of a pair apart (segment_segment), the chord's left as they were.
void segment_segment_from(const Capsule& a, const Capsule& b, const AxisStep& step,
                          ContactGeometry& g);

}  // namespace

// Unit normal when the two axes meet: normal to both axes, sign fixed by a rule that
// depends on the geometry only (towards the centre of b if that decides, else the largest
// component positive).
Vec3 detail::normal_of_meeting_axes(const Capsule& a, const Capsule& b, const Vec3& axis_cross,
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

bool touching_geometry_general(const Capsule& a, const Capsule& b, ContactGeometry& out) {
  const Vec3 axis_cross = a.axis.cross(b.axis);
  const double sin2 = axis_cross.squaredNorm();
  // The distance of the axis lines, |(c_b - c_a).(d_a x d_b)| / |d_a x d_b|, is at most that
  // of the segments: lines farther apart than r_a + r_b mean no contact, decided before the
  // closest points. The line normal's round-off is ~eps/sin(theta) in angle, so the test is
  // kept to sin^2 > kLineTestSin2 (an error <= 1e-12 |c_b - c_a|) and given a relative margin
  // kLineTestMargin far above that (|c_b - c_a| below 1e5 (r_a + r_b), the pairs of any
  // neighbour list): a pair it rejects is apart by more than round-off, so the decision and
  // the geometry of touching pairs are those of segment_segment.
  if (sin2 > kLineTestSin2) {
    const double across = (b.centre - a.centre).dot(axis_cross);
    const double radius_sum = a.radius + b.radius;
    if (across * across > kLineTestMargin * radius_sum * radius_sum * sin2) return false;
  }
  const AxisStep step = axis_step(a, b, axis_cross, sin2);
  if (!(step.radius_sum - step.distance > 0.0)) return false;
  segment_segment_from(a, b, step, out);
  return true;
}

ContactGeometry segment_segment(const Capsule& a, const Capsule& b) {
  ContactGeometry g;
  if (a.half_length == 0.0 && b.half_length == 0.0 && touching_spheres(a, b, g)) return g;
  return segment_segment_general(a, b);
}

ContactGeometry segment_segment_general(const Capsule& a, const Capsule& b) {
  ContactGeometry g;
  segment_segment_from(a, b, axis_step(a, b), g);
  return g;
}

namespace {

void segment_segment_from(const Capsule& a, const Capsule& b, const AxisStep& step,
                          ContactGeometry& g) {
  const Vec3& axis_cross = step.axis_cross;
  const double sin2 = step.sin2;
  const AxisPoints& ax = step.ax;
  const Vec3& p = step.p;
  const Vec3& pq = step.pq;
  const double distance = step.distance;
  const double radius_sum = step.radius_sum;

  // Step 2: the normal from P to Q (or by the fixed rule where the axes meet), the overlap.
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
    const double z_a = (x0 - a.centre).dot(a.axis), z_b = (x0 - b.centre).dot(b.axis);
    const double w_a = cap_weight(z_a, a.half_length, a.radius);
    const double w_b = cap_weight(z_b, b.half_length, b.radius);
    // The weight-independent part of K, shared by its evaluation at x0 and at the point.
    const CurvatureFrame frame(g.normal, a.axis, a.radius, b.axis, b.radius, axis_cross);
    const RelativeCurvature k0 = frame.at(w_a, w_b);
    // One chord, along direction m with curvature k_m there: closed form for a crossing
    // inside both cylinders, else the bracketed search and the piecewise quadrature.
    const auto chord_along = [&](const Vec3& m) {
      return chord_of(a, ax.u, z_a, b, ax.w, z_b, g.overlap, m);
    };
    const Vec3& major = k0.major_direction;
    // At (or within 1e-12 of) isotropy the chord's weight in the blend below is nil: skip
    // its search (spheres against spheres and caps, the costliest path: a bracketed root
    // search per end and a piecewise quadrature). Its share is then below 1e-12 of the
    // result: round-off.
    const double anisotropy = (k0.max - k0.min) / (k0.max + k0.min);
    const bool chord_counts = anisotropy >= kNegligibleAnisotropy;
    const Chord chord = chord_counts ? chord_along(major) : Chord{};
    g.line_length = chord.forward + chord.backward;
    g.line_depth_integral = chord.integral;
    // The contact point is the depth-weighted centre of the chord (the centre of the line
    // load): x0 itself for a crossing, the middle of the overlap for parallel cylinders.
    Vec3 shift = chord.centre * major;
    // Near an isotropic K the weakest direction is ill-defined: where K passes through
    // isotropy (equal rods crossing at right angles, say) it swaps by 90 degrees, and a
    // truncated chord would move the point and the line force with it. So below an
    // anisotropy of kIsotropyBlend the chord is blended with what an isotropic contact
    // implies in any direction: no shift from x0, and the parabolic interpenetration
    // chord of K, length 2 sqrt(2 delta/K) with depth integral (2/3) l delta (its line
    // force is then 1.11 F_H: the Hertz branch). The blend weight goes to 0 with the
    // anisotropy, so the result no longer depends on the direction there.
    if (anisotropy < kIsotropyBlend) {
      const double own = anisotropy / kIsotropyBlend;
      const double isotropic_length = 2.0 * std::sqrt(2.0 * g.overlap / (0.5 * (k0.min + k0.max)));
      g.line_length = own * g.line_length + (1.0 - own) * isotropic_length;
      g.line_depth_integral =
          own * g.line_depth_integral + (1.0 - own) * (2.0 / 3.0) * isotropic_length * g.overlap;
      shift *= own;
    }
    g.point = x0 + shift;

    // A centred chord (every even one) leaves the point at x0, and its weights at x0's.
    const bool moved = chord.centre != 0.0;
    g.cap_weight_i =
        moved ? cap_weight((g.point - a.centre).dot(a.axis), a.half_length, a.radius) : w_a;
    g.cap_weight_j =
        moved ? cap_weight((g.point - b.centre).dot(b.axis), b.half_length, b.radius) : w_b;
    const RelativeCurvature k = g.cap_weight_i == w_a && g.cap_weight_j == w_b
                                    ? k0
                                    : frame.at(g.cap_weight_i, g.cap_weight_j, false);
    g.curvature_min = k.min;
    g.curvature_max = k.max;
  }
  g.lever_i = g.point - a.centre;
  g.lever_j = g.point - b.centre;
}

}  // namespace

}  // namespace fiberdem
