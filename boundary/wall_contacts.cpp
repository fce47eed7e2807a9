#include "boundary/wall_contacts.h"

#include <numeric>

namespace fiberdem {

void WallContacts::reset(std::size_t elements, std::size_t walls) {
  walls_ = walls;
  state_.assign(2 * elements * walls, PairState{});
  touching_.assign(2 * elements * walls, 0);
  normal_force_.assign(2 * elements * walls, 0.0);
  stiffness_.assign(2 * elements * walls, 0.0);
  force_on_wall_.assign(elements * walls, Vec3::Zero());
}

std::size_t WallContacts::active_count() const {
  return static_cast<std::size_t>(std::accumulate(touching_.begin(), touching_.end(), std::size_t{0}));
}

std::vector<double> WallContacts::normal_forces() const {
  std::vector<double> out;
  for (std::size_t h = 0; h < touching_.size(); ++h)
    if (touching_[h]) out.push_back(normal_force_[h]);
  return out;
}

}  // namespace fiberdem
