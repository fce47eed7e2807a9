// Spatial reordering of whole fibers along a Morton (Z-order) curve.
//
// The packing generator and the scene lists place fibers in no spatial order, so the
// elements a contact pair touches lie anywhere in memory. Sorting fibers by the Morton key
// of their centroid puts fibers that are close in space close in memory, which keeps the
// per-pair and per-element loops in cache. Whole fibers move (a fiber stays a contiguous
// range, its elements in their order), so bonds keep their lower-element indexing.
// Every per-element array is permuted; the stable element ids move with the elements, so
// anything keyed by id (contact history) survives a reordering.
#pragma once

#include <cstdint>
#include <vector>

#include "core/element_store.h"

namespace fiberdem {

/// Steps between reorderings in the run drivers (Simulation::set_reorder_interval; the
/// Simulation itself defaults to none). Chosen by measurement, docs/benchmarks.md: a
/// reordering costs about one neighbor-list build and locality decays over thousands of
/// steps in a dense packing.
inline constexpr std::uint64_t kRunReorderInterval = 500;

/// The new element order (order[new] = old) that sorts fibers by the Morton key of their
/// centroids (ties by the old fiber index, so the order is deterministic).
std::vector<std::uint32_t> fiber_morton_order(const ElementStore& store);

/// out[k] = in[order[k]] for every k (in and out of size order.size()); `scratch` is reused.
template <class T, class A>
void permute(std::vector<T, A>& values, const std::vector<std::uint32_t>& order,
             std::vector<T, A>& scratch) {
  scratch.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    scratch[k] = values[order[k]];
  values.swap(scratch);
}

/// Applies the element order to every per-element array of the store, renumbers the
/// fibers in their new order and recomputes first[]. order must move whole fibers.
void permute_elements(ElementStore& store, const std::vector<std::uint32_t>& order);

}  // namespace fiberdem
