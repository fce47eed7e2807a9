#include "drivers/packing_generator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/capsule.h"
#include "fiber/fiber_builder.h"

namespace fiberdem {

namespace {

// Same tolerance as the config parser: an aspect ratio this close to 1 is a sphere.
constexpr double kSphereTolerance = 1e-12;

/// Uniform double in [0, 1) from the top 53 bits of one raw draw. Written out (instead of
/// std::uniform_real_distribution, whose algorithm is implementation-defined) so that the
/// same seed gives the same numbers with any standard library.
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Unit vector uniform on the sphere: a point uniform in the unit ball (rejection from the
/// cube [-1, 1)^3, 52 % accepted), normalised. Only + * / and sqrt, all correctly rounded,
/// so the result does not depend on the maths library.
Vec3 uniform_direction(std::mt19937_64& rng) {
  for (;;) {
    const double x = 2.0 * uniform01(rng) - 1.0;
    const double y = 2.0 * uniform01(rng) - 1.0;
    const double z = 2.0 * uniform01(rng) - 1.0;
    const double s = x * x + y * y + z * z;
    if (s > 0.0 && s <= 1.0) {
      const double inv = 1.0 / std::sqrt(s);
      return Vec3(x * inv, y * inv, z * inv);
    }
  }
}

/// Squared distance between the segments ci + s ai (|s| <= hi) and cj + t aj (|t| <= hj),
/// ai and aj unit. Clamped-parameter minimisation of the convex quadratic (Ericson,
/// Real-Time Collision Detection 5.1.9), exact up to round-off; parallel segments take
/// s = 0 first, which still ends at a minimum after the clamps. The sine is taken from the
/// cross product, which stays accurate for nearly parallel axes.
double segment_distance2(const Vec3& ci, const Vec3& ai, double hi, const Vec3& cj, const Vec3& aj,
                         double hj) {
  const Vec3 w = ci - cj;
  const double b = ai.dot(aj), d1 = ai.dot(w), e1 = aj.dot(w);
  const double sin2 = ai.cross(aj).squaredNorm();
  // Stationary point: s = (b e1 - d1) / (1 - b^2), t = e1 + s b.
  double s = sin2 > 1e-24 ? std::clamp((b * e1 - d1) / sin2, -hi, hi) : 0.0;
  double t = e1 + s * b;
  if (t < -hj || t > hj) {
    t = std::clamp(t, -hj, hj);
    s = std::clamp(t * b - d1, -hi, hi);
  }
  return (w + s * ai - t * aj).squaredNorm();
}

/// A placed fiber as the overlap test sees it: centre and unit axis of its axis segment.
struct PlacedFiber {
  Vec3 centre, axis;
};

/// Uniform cell grid over the fiber centres, cell edge >= reach (the largest centre
/// distance at which two fibers can be closer than the clearance), so a candidate meets
/// every possible neighbour in the 27 cells around its own. Each cell keeps copies of its
/// fibers contiguously, so a scan reads memory in order.
class CentreGrid {
 public:
  CentreGrid(double box_side, double reach, int fibers) {
    const double per_side = reach > 0.0 ? std::floor(box_side / reach) : 1e9;
    // Cap the cell count near the fiber count: more cells than fibers only cost memory.
    const double cap = std::ceil(std::cbrt(8.0 * fibers)) + 1.0;
    n_ = static_cast<int>(std::clamp(per_side, 1.0, cap));
    inv_edge_ = n_ / box_side;
    cells_.resize(static_cast<std::size_t>(n_) * n_ * n_);
  }

  void insert(const PlacedFiber& fiber) {
    const Vec3& x = fiber.centre;
    cells_[index(cell(x.x()), cell(x.y()), cell(x.z()))].push_back(fiber);
  }

  /// True when f(fiber) is true for some fiber in the 27 cells around x (stops there).
  /// The own cell comes first: it holds the likeliest overlaps, and near jamming almost
  /// every attempt ends at its first overlap.
  template <class F>
  bool any_near(const Vec3& x, F&& f) const {
    const int cx = cell(x.x()), cy = cell(x.y()), cz = cell(x.z());
    const std::size_t own = index(cx, cy, cz);
    for (const PlacedFiber& other : cells_[own])
      if (f(other)) return true;
    for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, n_ - 1); ++ix)
      for (int iy = std::max(cy - 1, 0); iy <= std::min(cy + 1, n_ - 1); ++iy)
        for (int iz = std::max(cz - 1, 0); iz <= std::min(cz + 1, n_ - 1); ++iz) {
          const std::size_t c = index(ix, iy, iz);
          if (c == own) continue;
          for (const PlacedFiber& other : cells_[c])
            if (f(other)) return true;
        }
    return false;
  }

 private:
  int cell(double coordinate) const {
    return std::clamp(static_cast<int>(coordinate * inv_edge_), 0, n_ - 1);
  }
  std::size_t index(int ix, int iy, int iz) const {
    return (static_cast<std::size_t>(ix) * n_ + iy) * n_ + iz;
  }

  int n_ = 1;
  double inv_edge_ = 1.0;
  std::vector<std::vector<PlacedFiber>> cells_;
};

/// Fit of the measured jamming fractions (docs/packing.md: AR 1 to 25, 10^5 attempts per
/// fiber, cubes 20 to 75 d wide), within 0.01 of each.
double typical_jamming_fraction(double aspect_ratio) {
  return 4.5 / (aspect_ratio + 12.0);
}

std::string fixed4(double x) {
  return fmt::format("{:.4g}", x);
}

void validate(const PackingSpec& s) {
  auto fail = [](const std::string& what) { throw PackingError("fiber packing: " + what); };
  if (!(s.diameter > 0.0) || !std::isfinite(s.diameter))
    fail("fibers.diameter must be > 0 (got " + fixed4(s.diameter) + ")");
  if (!(s.aspect_ratio >= 1.0) || !std::isfinite(s.aspect_ratio))
    fail("fibers.aspect_ratio must be >= 1 (got " + fixed4(s.aspect_ratio) + ")");
  if (s.elements_per_fiber < 1)
    fail("fibers.elements_per_fiber must be resolved to >= 1 (got " +
         std::to_string(s.elements_per_fiber) + ")");
  if (s.aspect_ratio - 1.0 <= kSphereTolerance && s.elements_per_fiber != 1)
    fail("a fiber of aspect ratio 1 is a sphere: fibers.elements_per_fiber must be 1");
  if (s.fiber_count < 1) fail("the fiber count must be >= 1");
  if (!(s.solid_fraction > 0.0 && s.solid_fraction < 0.74))
    fail("triaxial.initial_solid_fraction must be in (0, 0.74) (got " + fixed4(s.solid_fraction) +
         ")");
  if (!(s.density > 0.0) || !std::isfinite(s.density))
    fail("material.density must be > 0 (got " + fixed4(s.density) + ")");
  if (s.max_attempts_per_fiber < 1) fail("max_attempts_per_fiber must be >= 1");
  if (s.centres_per_direction < 1) fail("centres_per_direction must be >= 1");
}

/// Axis length of the whole fiber, tip-to-tip length minus the two cap radii (0 = sphere).
double fiber_axis_length(const PackingSpec& s) {
  return s.aspect_ratio - 1.0 <= kSphereTolerance ? 0.0 : (s.aspect_ratio - 1.0) * s.diameter;
}

double fiber_volume(const PackingSpec& s) {
  return fiber_solid_volume(0.5 * s.diameter, fiber_axis_length(s) / s.elements_per_fiber,
                            s.elements_per_fiber);
}

}  // namespace

int fiber_count_for(const FibersConfig& f, double density) {
  if (f.count) return std::max(1, *f.count);
  const int n =
      f.elements_per_fiber > 0 ? f.elements_per_fiber : auto_element_count(f.aspect_ratio);
  const double lc = std::max(0.0, (f.aspect_ratio - 1.0) * f.diameter / n);
  const double fiber_mass = density * fiber_solid_volume(0.5 * f.diameter, lc, n);
  const double total = f.total_mass.value_or(0.0);
  // Rounded to nearest, half away from zero (as `fiberdem check` reports it).
  const double count = std::round(total / fiber_mass);
  if (!(count < static_cast<double>(std::numeric_limits<int>::max())))
    throw PackingError("fiber packing: fibers.total_mass " + fixed4(total) +
                       " kg is too many fibers of " + fixed4(fiber_mass) + " kg each");
  return std::max(1, static_cast<int>(count));
}

PackingSpec packing_spec(const ExperimentConfig& c) {
  PackingSpec s;
  s.diameter = c.fibers.diameter;
  s.aspect_ratio = c.fibers.aspect_ratio;
  s.elements_per_fiber = c.fibers.elements_per_fiber > 0
                             ? c.fibers.elements_per_fiber
                             : auto_element_count(c.fibers.aspect_ratio);
  s.fiber_count = fiber_count_for(c.fibers, c.material.density);
  s.solid_fraction = c.triaxial.initial_solid_fraction;
  s.density = c.material.density;
  s.seed = c.seed;
  return s;
}

double packing_box_side(const PackingSpec& s) {
  return std::cbrt(s.fiber_count * fiber_volume(s) / s.solid_fraction);
}

double packing_solid_fraction(const ElementStore& e, double box_side) {
  const double pi = std::numbers::pi;
  double volume = 0.0;
  for (std::size_t f = 0; f < e.fiber_count(); ++f) {
    const double r = e.radius[e.first[f]];
    double fiber = 4.0 / 3.0 * pi * r * r * r;
    for (std::size_t i = e.first[f]; i < e.first[f + 1]; ++i)
      fiber += pi * e.radius[i] * e.radius[i] * (2.0 * e.half_length[i]);
    volume += fiber;
  }
  return volume / (box_side * box_side * box_side);
}

Packing generate_packing(const PackingSpec& spec) {
  validate(spec);
  const double d = spec.diameter, r = 0.5 * d;
  const double axis = fiber_axis_length(spec), h = 0.5 * axis;  // whole-fiber axis segment
  const double tip_to_tip = axis + d;
  const double volume = fiber_volume(spec);
  const double side = packing_box_side(spec);
  const double gap = kPackingClearance * d;
  const double min_distance = d + gap;  // between axis segments of two fibers
  // The axis ends must stay in [margin, side - margin]^3: the hull is then inside the
  // cube with the clearance to every face.
  const double margin = r + gap;
  const double inner = side - 2.0 * margin;

  // A straight segment fits in a cube of side `inner` iff it is no longer than its diagonal.
  if (inner < 0.0 || axis > std::sqrt(3.0) * inner)
    throw PackingError(fmt::format(
        "fiber packing: a straight fiber of length {} m (fibers.aspect_ratio {} x "
        "fibers.diameter {} m) does not fit in the initial cube of side {} m, not even "
        "along its diagonal: {} fibers at triaxial.initial_solid_fraction {} make the cube "
        "too small; use more fibers (fibers.count or fibers.total_mass) or a lower "
        "triaxial.initial_solid_fraction",
        fixed4(tip_to_tip), fixed4(spec.aspect_ratio), fixed4(d), fixed4(side), spec.fiber_count,
        fixed4(spec.solid_fraction)));

  const auto count = static_cast<std::size_t>(spec.fiber_count);
  std::vector<Vec3> centre, direction;
  centre.reserve(count);
  direction.reserve(count);
  const double reach = axis + min_distance;  // centres farther apart than this cannot overlap
  CentreGrid grid(side, reach, spec.fiber_count);
  std::mt19937_64 rng(spec.seed);
  Packing packing;
  packing.box_side = side;

  for (std::size_t f = 0; f < count; ++f) {
    bool placed = false;
    std::uint64_t misfits = 0;  // attempts whose direction does not fit in the cube at all
    // The direction is kept for several centre attempts. Redrawing it after every overlap
    // would favour the directions that find room more easily (near the walls, those
    // parallel to a face: at the paper's case E|a_z| came out 0.493 instead of 1/2, 6
    // standard errors off over 40 packings). With a fixed direction the accepted ones are
    // uniform unless a direction fails centres_per_direction times, i.e. only near jamming.
    Vec3 a = Vec3::Zero(), lo = Vec3::Zero(), hi = Vec3::Zero();
    std::uint64_t centres_left = 0;  // centre attempts left for the current direction
    for (std::uint64_t attempt = 0; attempt < spec.max_attempts_per_fiber && !placed; ++attempt) {
      ++packing.attempts;
      if (centres_left == 0) {
        a = uniform_direction(rng);
        // Centre range along each axis that keeps both axis ends within the margins.
        bool fits = true;
        for (int k = 0; k < 3; ++k) {
          const double half_extent = h * std::abs(a[k]);
          lo[k] = margin + half_extent;
          hi[k] = side - margin - half_extent;
          fits = fits && lo[k] <= hi[k];
        }
        if (!fits) {
          ++misfits;
          continue;
        }
        centres_left = spec.centres_per_direction;
      }
      --centres_left;
      Vec3 c;
      for (int k = 0; k < 3; ++k)
        c[k] = lo[k] + uniform01(rng) * (hi[k] - lo[k]);
      const bool overlaps = grid.any_near(c, [&](const PlacedFiber& other) {
        if ((c - other.centre).squaredNorm() >= reach * reach) return false;
        return segment_distance2(c, a, h, other.centre, other.axis, h) <
               min_distance * min_distance;
      });
      if (overlaps) continue;
      grid.insert({c, a});
      centre.push_back(c);
      direction.push_back(a);
      placed = true;
    }
    if (placed) continue;

    const double reached = static_cast<double>(f) * volume / (side * side * side);
    if (2 * misfits > spec.max_attempts_per_fiber)
      throw PackingError(fmt::format(
          "fiber packing: fibers of length {} m fit in the initial cube of side {} m only in "
          "a narrow cone of directions near its diagonal; placed {} of {} fibers (solid "
          "fraction {}) before one found no place in {} attempts. Use more fibers "
          "(fibers.count or fibers.total_mass) or a lower triaxial.initial_solid_fraction "
          "(requested {})",
          fixed4(tip_to_tip), fixed4(side), f, count, fixed4(reached), spec.max_attempts_per_fiber,
          fixed4(spec.solid_fraction)));
    // A cube narrower than a fiber jams early whatever the fraction: say so.
    const std::string confined =
        tip_to_tip > side
            ? fmt::format(
                  " The fibers ({} m) are longer than the cube side ({} m), which leaves "
                  "them few directions: more fibers (fibers.count or fibers.total_mass) "
                  "make the cube larger.",
                  fixed4(tip_to_tip), fixed4(side))
            : std::string();
    throw PackingError(fmt::format(
        "fiber packing: triaxial.initial_solid_fraction {} cannot be reached: placed {} of {} "
        "fibers (solid fraction {}) before fiber {} found no free place in {} attempts. Random "
        "placement of straight fibers of aspect ratio {} jams near this fraction (typically "
        "about {} in a cube a few fibers wide, docs/packing.md); use a lower "
        "triaxial.initial_solid_fraction (the preparation compresses the packing to the "
        "confining pressure anyway).{}",
        fixed4(spec.solid_fraction), f, count, fixed4(reached), f + 1, spec.max_attempts_per_fiber,
        fixed4(spec.aspect_ratio),
        fmt::format("{:.2f}", typical_jamming_fraction(spec.aspect_ratio)), confined));
  }

  // Tips at c -+ (L/2) a: the builder puts the axis ends at c -+ h a and the elements on it.
  ElementStore& store = packing.elements;
  store.reserve(count * static_cast<std::size_t>(axis == 0.0 ? 1 : spec.elements_per_fiber));
  const double half_tip = 0.5 * tip_to_tip;
  for (std::size_t f = 0; f < count; ++f) {
    if (axis == 0.0) {
      // A sphere, as add_straight_fiber builds it, but with Lc exactly 0: the tips c -+ r a
      // would be d apart only to round-off, and the builder would make a capsule of Lc ~ 1e-19.
      store.add_element(centre[f], rotation_between(kBodyAxis, direction[f]), r, 0.0, spec.density);
      store.end_fiber();
      continue;
    }
    add_straight_fiber(store, centre[f] - half_tip * direction[f],
                       centre[f] + half_tip * direction[f], d, spec.elements_per_fiber,
                       spec.density);
  }
  packing.solid_fraction = static_cast<double>(count) * volume / (side * side * side);
  return packing;
}

}  // namespace fiberdem
