#include "core/reorder.h"

#include <algorithm>
#include <numeric>

namespace fiberdem {

namespace {

// Spreads the low 21 bits of v so that there are two zero bits between each.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

template <class T>
void permute_in_place(std::vector<T>& values, const std::vector<std::uint32_t>& order) {
  std::vector<T> scratch;
  permute(values, order, scratch);
}

}  // namespace

std::vector<std::uint32_t> fiber_morton_order(const ElementStore& s) {
  const std::size_t fibers = s.fiber_count();
  std::vector<Vec3> centre(fibers, Vec3::Zero());
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t f = 0; f < fibers; ++f) {
    for (std::size_t i = s.first[f]; i < s.first[f + 1]; ++i)
      centre[f] += s.position[i];
    centre[f] /= static_cast<double>(s.fiber_size(f));
    lo = lo.cwiseMin(centre[f]);
    hi = hi.cwiseMax(centre[f]);
  }
  // 2^21 cells per axis over the box of the centroids: far finer than any fiber, so the
  // key orders the fibers along the curve (equal keys only for coincident centroids).
  const double cells = 2097151.0;
  const Vec3 scale = (hi - lo).cwiseMax(Vec3::Constant(1e-300)).cwiseInverse() * cells;
  std::vector<std::uint64_t> key(fibers);
  for (std::size_t f = 0; f < fibers; ++f) {
    const Vec3 u = (centre[f] - lo).cwiseProduct(scale);
    key[f] = spread_bits(static_cast<std::uint64_t>(u.x())) |
             spread_bits(static_cast<std::uint64_t>(u.y())) << 1 |
             spread_bits(static_cast<std::uint64_t>(u.z())) << 2;
  }
  std::vector<std::uint32_t> fiber_order(fibers);
  std::iota(fiber_order.begin(), fiber_order.end(), 0u);
  std::stable_sort(fiber_order.begin(), fiber_order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  std::vector<std::uint32_t> order;
  order.reserve(s.size());
  for (std::uint32_t f : fiber_order)
    for (std::size_t i = s.first[f]; i < s.first[f + 1]; ++i)
      order.push_back(static_cast<std::uint32_t>(i));
  return order;
}

void permute_elements(ElementStore& s, const std::vector<std::uint32_t>& order) {
  permute_in_place(s.position, order);
  permute_in_place(s.orientation, order);
  permute_in_place(s.axis, order);
  permute_in_place(s.velocity, order);
  permute_in_place(s.angular_velocity, order);
  permute_in_place(s.force, order);
  permute_in_place(s.torque, order);
  permute_in_place(s.radius, order);
  permute_in_place(s.half_length, order);
  permute_in_place(s.mass, order);
  permute_in_place(s.inertia_axial, order);
  permute_in_place(s.inertia_transverse, order);
  permute_in_place(s.id, order);
  permute_in_place(s.fixed, order);
  if (s.has_external_loads()) {
    permute_in_place(s.external_force, order);
    permute_in_place(s.external_torque, order);
  }
  // New fiber numbers in the new order; a fiber starts where the old fiber index changes.
  std::vector<std::int32_t> old_fiber = s.fiber;
  s.first.assign(1, 0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0 && old_fiber[order[k]] != old_fiber[order[k - 1]]) s.first.push_back(k);
    s.fiber[k] = static_cast<std::int32_t>(s.first.size() - 1);
  }
  if (!order.empty()) s.first.push_back(order.size());
}

}  // namespace fiberdem
