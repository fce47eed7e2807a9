// A run that failed after it started (instability, I/O): exit status 1, with the
// partial result file left readable.
#pragma once

#include <stdexcept>

namespace fiberdem {

class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fiberdem
