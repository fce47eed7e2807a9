// Bytes held by a vector (its capacity), for the memory audits of the benchmark.
#pragma once

#include <cstddef>
#include <vector>

namespace fiberdem {

template <class T>
std::size_t capacity_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace fiberdem
