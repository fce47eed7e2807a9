// The history a contact carries from one step to the next (one per touching pair).
//
// The tangential spring xi is the accumulated tangential displacement of j relative to
// i at the contact point (m), lying in the current tangent plane. It is stored in the
// frame of the pair as evaluated: the pair pass always evaluates a pair with i = the
// lower element id, so no sign flip is ever needed when the history is looked up.
// Stored as plain doubles so that the record is trivially copyable (Eigen vectors are
// not), which the flat history arrays and their merge after a neighbor rebuild rely on.
#pragma once

#include <array>
#include <type_traits>

#include "core/vec.h"

namespace fiberdem {

struct PairState {
  std::array<double, 3> spring{0.0, 0.0, 0.0};  ///< tangential spring xi, m

  Vec3 spring_vector() const { return Vec3(spring[0], spring[1], spring[2]); }
  static PairState with_spring(const Vec3& xi) { return PairState{{xi.x(), xi.y(), xi.z()}}; }
};

static_assert(std::is_trivially_copyable_v<PairState>,
              "PairState is copied as raw memory by the history store");

}  // namespace fiberdem
