#include "fiber/fiber_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fiberdem {

int auto_element_count(double aspect_ratio) {
  return std::max(1, static_cast<int>(std::lround((aspect_ratio - 1.0) / 2.4)));
}

std::size_t add_polyline_fiber(ElementStore& store, const std::vector<Vec3>& nodes,
                               double diameter, double density) {
  if (nodes.size() < 2) throw std::invalid_argument("a fiber needs at least two cap centres");
  const std::size_t fiber = store.fiber_count();
  const double r = 0.5 * diameter;
  const std::size_t n = nodes.size() - 1;
  Quat q = Quat::Identity();
  Vec3 previous_axis = kBodyAxis;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 seg = nodes[k + 1] - nodes[k];
    const double lc = seg.norm();
    if (lc == 0.0 && n > 1)
      throw std::invalid_argument("consecutive cap centres coincide in a multi-element fiber");
    const Vec3 axis = lc > 0.0 ? Vec3(seg / lc) : previous_axis;
    // Parallel transport: shortest rotation of the previous axis onto this one.
    q = (rotation_between(previous_axis, axis) * q).normalized();
    previous_axis = axis;
    store.add_element(0.5 * (nodes[k] + nodes[k + 1]), q, r, 0.5 * lc, density);
  }
  store.end_fiber();
  return fiber;
}

std::size_t add_straight_fiber(ElementStore& store, const Vec3& start, const Vec3& end,
                               double diameter, int elements, double density) {
  if (elements < 1) throw std::invalid_argument("a fiber needs at least one element");
  const double length = (end - start).norm();
  const double r = 0.5 * diameter;
  // Round-off tolerance: a sphere given as start == end +- d must not be rejected.
  if (length < diameter * (1.0 - 1e-12))
    throw std::invalid_argument("fiber shorter than its diameter");
  const double lc = std::max(0.0, (length - diameter) / elements);
  if (lc == 0.0 && elements > 1)
    throw std::invalid_argument("a fiber of length equal to its diameter can have one element only");
  const Vec3 axis = length > 0.0 ? Vec3((end - start) / length) : kBodyAxis;
  std::vector<Vec3> nodes(static_cast<std::size_t>(elements) + 1);
  for (int k = 0; k <= elements; ++k) nodes[k] = start + (r + k * lc) * axis;
  if (lc == 0.0) {
    // A sphere: one element at the centre, oriented along the given direction.
    const std::size_t fiber = store.fiber_count();
    store.add_element(start + r * axis, rotation_between(kBodyAxis, axis), r, 0.0, density);
    store.end_fiber();
    return fiber;
  }
  return add_polyline_fiber(store, nodes, diameter, density);
}

}  // namespace fiberdem
