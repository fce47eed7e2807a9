// Bit-for-bit comparison of two result files: the same groups and datasets everywhere, and
// every dataset with the same shape and the same bytes (attributes are not compared: the
// provenance holds wall times and thread counts).
#pragma once

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "io/h5_file.h"
#include "tests/same_bits.h"

namespace fiberdem::test {

/// Compares everything under `group` of a and b (CHECKs); returns the datasets compared.
inline int compare_results(const h5::File& a, const h5::File& b, const std::string& group = "/") {
  const std::vector<std::string> names = a.list(group);
  REQUIRE(names == b.list(group));
  int compared = 0;
  for (const std::string& name : names) {
    const std::string path = (group == "/" ? "" : group) + "/" + name;
    INFO(path);
    REQUIRE(a.is_group(path) == b.is_group(path));
    if (a.is_group(path)) {
      compared += compare_results(a, b, path);
      continue;
    }
    h5::Dims da, db;
    try {
      const std::vector<double> x = a.read_doubles(path, &da), y = b.read_doubles(path, &db);
      CHECK(da == db);
      CHECK(same_bits(x, y));
    } catch (const h5::H5Error&) {
      CHECK(a.read_string(path) == b.read_string(path));  // not numeric: a string
    }
    ++compared;
  }
  return compared;
}

}  // namespace fiberdem::test
