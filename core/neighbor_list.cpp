#include "core/neighbor_list.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include "core/headroom.h"
#include "core/parallel.h"
#include "core/segment_distance.h"

namespace fiberdem {

namespace {

inline double bound_radius(const ElementStore& s, std::size_t i) {
  return s.half_length[i] + s.radius[i];
}

// Axis end of element i (sign -1: lower end, +1: upper end).
inline Vec3 axis_end(const ElementStore& s, std::size_t i, double sign) {
  return s.position[i] + (sign * s.half_length[i]) * s.axis[i];
}

// Whether a pair is a candidate: axis segments closer than r_i + r_j + skin. The
// relative margin 1e-6 covers the error of segment_distance_squared for nearly parallel
// segments (< L sqrt(eps) ~ 1e-8 L, core/segment_distance.h); a pair admitted in excess
// costs only a geometry call.
inline bool within_reach(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1,
                         double reach) {
  const double limit = reach * (1.0 + 1e-6);
  return segment_distance_squared(a0, a1, b0, b1) <= limit * limit;
}

}  // namespace

std::vector<std::uint32_t> contact_exclusion_end(const ElementStore& s) {
  std::vector<std::uint32_t> end;
  contact_exclusion_end(s, end);
  return end;
}

void contact_exclusion_end(const ElementStore& s, std::vector<std::uint32_t>& end) {
  end.resize(s.size());
  for (std::size_t f = 0; f < s.fiber_count(); ++f) {
    const std::size_t last = s.first[f + 1];
    for (std::size_t i = s.first[f]; i < last; ++i) {
      // Consecutive elements always excluded; further ones while the straight gap between
      // the axes (the axis lengths of the elements in between) is below r_i + r_j.
      std::size_t j = i + 1;
      double gap = 0.0;
      while (j < last && (j == i + 1 || gap < s.radius[i] + s.radius[j])) {
        gap += 2.0 * s.half_length[j];
        ++j;
      }
      end[i] = static_cast<std::uint32_t>(j);
    }
  }
}

std::vector<ElementPair> all_pairs_within(const ElementStore& s, double skin) {
  const std::vector<std::uint32_t> excl = contact_exclusion_end(s);
  std::vector<Vec3> lower(s.size()), upper(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    lower[i] = axis_end(s, i, -1.0);
    upper[i] = axis_end(s, i, 1.0);
  }
  std::vector<ElementPair> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      if (s.fiber[i] == s.fiber[j] && j < excl[i]) continue;
      if (within_reach(lower[i], upper[i], lower[j], upper[j], s.radius[i] + s.radius[j] + skin))
        out.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
    }
  return out;
}

void NeighborList::build(const ElementStore& s, double skin) {
  skin_ = skin;
  stale_ = false;
  ++builds_;
  const std::size_t n = s.size();
  end_a_.resize(n);
  end_b_.resize(n);
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  double max_bound = 0.0, max_end = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 a = axis_end(s, i, -1.0), b = axis_end(s, i, 1.0);
    end_a_[i] = a.cast<float>();
    end_b_[i] = b.cast<float>();
    max_end = std::max({max_end, a.norm(), b.norm()});
    lo = lo.cwiseMin(s.position[i]);
    hi = hi.cwiseMax(s.position[i]);
    max_bound = std::max(max_bound, bound_radius(s, i));
  }
  // Rounding to float moves each coordinate by at most 2^-24 of itself (round to nearest),
  // so a stored end is within 2^-24 |end| of the true one; twice that covers the double
  // arithmetic of the comparison too.
  end_error_ = 2.0 * std::ldexp(max_end, -24);
  pairs_.clear();
  element_slot_offsets_.assign(n + 1, 0);
  element_slots_.clear();
  if (n == 0) return;

  // Cell grid over the centres; edge >= 2 max(b) + skin, at most ~8 cells per element.
  double edge = 2.0 * max_bound + skin;
  const Vec3 span = (hi - lo).cwiseMax(Vec3::Constant(edge));
  const double max_cells = std::max<double>(27.0, 8.0 * static_cast<double>(n));
  while ((span / edge).array().ceil().prod() > max_cells)
    edge *= 1.26;
  std::array<long, 3> dims{};
  for (int d = 0; d < 3; ++d)
    dims[d] = std::max(1L, static_cast<long>(std::ceil(span[d] / edge)));
  const std::size_t cells = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  auto cell_coord = [&](const Vec3& x, int d) {
    return std::clamp(static_cast<long>((x[d] - lo[d]) / edge), 0L, dims[d] - 1);
  };

  // Counting sort of elements into cells (element order inside a cell is ascending).
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = s.position[i];
    cell_of_[i] = static_cast<std::uint32_t>(
        (cell_coord(x, 2) * dims[1] + cell_coord(x, 1)) * dims[0] + cell_coord(x, 0));
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c)
    cell_start_[c + 1] += cell_start_[c];
  cell_elements_.resize(n);
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    cell_elements_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);

  contact_exclusion_end(s, excl_);  // into the kept array: no allocation at a rebuild
  const std::vector<std::uint32_t>& excl = excl_;
  const int threads = parallel_worth(static_cast<std::ptrdiff_t>(n)) ? omp_get_max_threads() : 1;
  thread_pairs_.resize(static_cast<std::size_t>(threads));
  thread_found_.resize(static_cast<std::size_t>(threads));
  thread_counts_.resize(static_cast<std::size_t>(threads));
  // Each thread takes a contiguous block of elements i (static schedule), so concatenating
  // the thread buffers in thread order gives pairs sorted by i on any thread count.
#pragma omp parallel num_threads(threads)
  {
    // Thread 0's block comes first: it writes into the list itself (no copy of it is kept
    // in a scratch buffer; on one thread there is no scratch at all).
    const int tid = omp_get_thread_num();
    std::vector<ElementPair>& mine =
        tid == 0 ? pairs_ : thread_pairs_[static_cast<std::size_t>(tid)];
    mine.clear();
    std::vector<std::uint32_t>& found =
        thread_found_[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static) nowait
    for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const Vec3& xi = s.position[i];
      // The axis ends in double, as the contact geometry sees them (the stored float ends
      // only decide when to rebuild).
      const Vec3 ai = axis_end(s, i, -1.0), bi = axis_end(s, i, 1.0);
      const double bi_radius = bound_radius(s, i), ri = s.radius[i];
      const long cx = cell_coord(xi, 0), cy = cell_coord(xi, 1), cz = cell_coord(xi, 2);
      found.clear();
      for (long z = std::max(0L, cz - 1); z <= std::min(dims[2] - 1, cz + 1); ++z)
        for (long y = std::max(0L, cy - 1); y <= std::min(dims[1] - 1, cy + 1); ++y)
          for (long x = std::max(0L, cx - 1); x <= std::min(dims[0] - 1, cx + 1); ++x) {
            const std::size_t c = static_cast<std::size_t>((z * dims[1] + y) * dims[0] + x);
            for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
              const std::uint32_t j = cell_elements_[k];
              if (j <= i) continue;
              if (s.fiber[i] == s.fiber[j] && j < excl[i]) continue;
              // Bounding spheres first (cheap), then the axis segments.
              const double reach = bi_radius + bound_radius(s, j) + skin;
              if ((s.position[j] - xi).squaredNorm() > reach * reach) continue;
              if (within_reach(ai, bi, axis_end(s, j, -1.0), axis_end(s, j, 1.0),
                               ri + s.radius[j] + skin))
                found.push_back(j);
            }
          }
      std::sort(found.begin(), found.end());
      for (std::uint32_t j : found)
        mine.push_back({static_cast<std::uint32_t>(i), j});
    }
    ordered_append(pairs_, mine, true, thread_counts_);
  }

  index_slots(n);
}

void NeighborList::index_slots(std::size_t n) {
  element_slot_offsets_.assign(n + 1, 0);
  // Per-element slot lists (CSR). Slots are visited in ascending order, so each element's
  // list is ascending too.
  for (const ElementPair& p : pairs_) {
    ++element_slot_offsets_[p.i + 1];
    ++element_slot_offsets_[p.j + 1];
  }
  for (std::size_t e = 0; e < n; ++e)
    element_slot_offsets_[e + 1] += element_slot_offsets_[e];
  reserve_with_headroom(element_slots_, element_slot_offsets_[n]);
  element_slots_.resize(element_slot_offsets_[n]);
  slot_fill_.assign(element_slot_offsets_.begin(), element_slot_offsets_.end() - 1);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    element_slots_[slot_fill_[pairs_[k].i]++] = static_cast<std::uint32_t>(k);
    element_slots_[slot_fill_[pairs_[k].j]++] = static_cast<std::uint32_t>(k);
  }
}

NeighborListState NeighborList::saved_state() const {
  return NeighborListState{skin_, end_error_, builds_, pairs_, end_a_, end_b_};
}

void NeighborList::restore(const ElementStore& s, const NeighborListState& state) {
  skin_ = state.skin;
  end_error_ = state.end_error;
  builds_ = state.builds;
  stale_ = false;
  pairs_ = state.pairs;
  end_a_ = state.end_a;
  end_b_ = state.end_b;
  index_slots(s.size());
}

bool NeighborList::needs_rebuild(const ElementStore& s) const {
  if (rebuild_required(s)) return true;
  bool moved = false;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static) reduction(|| : moved) if (parallel_worth(n))
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (end_moved(s, static_cast<std::size_t>(i))) moved = true;
  return moved;
}

bool NeighborList::update(const ElementStore& s, double skin) {
  if (!needs_rebuild(s) && skin == skin_) return false;
  build(s, skin);
  return true;
}

}  // namespace fiberdem
