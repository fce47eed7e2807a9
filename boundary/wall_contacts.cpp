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

namespace {

// out[(k * per) + m] = in[(order[k] * per) + m]: moves the `per` entries of each element.
template <class T>
void permute_blocks(std::vector<T>& values, const std::vector<std::uint32_t>& order,
                    std::size_t per) {
  if (values.size() != order.size() * per) return;  // not sized for this store yet
  std::vector<T> out(values.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (std::size_t m = 0; m < per; ++m)
      out[k * per + m] = values[order[k] * per + m];
  values.swap(out);
}

}  // namespace

void WallContacts::permute(const std::vector<std::uint32_t>& order) {
  permute_blocks(state_, order, 2 * walls_);
  permute_blocks(touching_, order, 2 * walls_);
  permute_blocks(normal_force_, order, 2 * walls_);
  permute_blocks(stiffness_, order, 2 * walls_);
  permute_blocks(force_on_wall_, order, walls_);
}

std::size_t WallContacts::active_count() const {
  return static_cast<std::size_t>(
      std::accumulate(touching_.begin(), touching_.end(), std::size_t{0}));
}

std::vector<double> WallContacts::normal_forces() const {
  std::vector<double> out;
  for (std::size_t h = 0; h < touching_.size(); ++h)
    if (touching_[h]) out.push_back(normal_force_[h]);
  return out;
}

}  // namespace fiberdem
