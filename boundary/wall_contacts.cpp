#include "boundary/wall_contacts.h"

#include <limits>
#include <stdexcept>

#include "core/memory_bytes.h"

namespace fiberdem {

void WallContacts::reset(std::size_t elements, std::size_t walls) {
  // The record's index widths (WallContact::element, ::wall) and the 32-bit offsets.
  if (walls > std::numeric_limits<std::uint16_t>::max() ||
      2 * walls * elements > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("WallContacts: too many elements or walls for 32-bit offsets");
  walls_ = walls;
  offsets_.assign(elements + 1, 0);
  contacts_.clear();
}

void WallContacts::restore(std::size_t elements, std::size_t walls,
                           std::vector<WallContact> contacts) {
  reset(elements, walls);
  contacts_ = std::move(contacts);
  // offsets_[e + 1] counts e's contacts first, then the running sum makes the CSR.
  for (const WallContact& c : contacts_)
    ++offsets_[c.element + 1];
  for (std::size_t e = 0; e < elements; ++e)
    offsets_[e + 1] += offsets_[e];
}

void WallContacts::permute(const std::vector<std::uint32_t>& order) {
  if (offsets_.size() != order.size() + 1) return;  // not sized for this store yet
  // Once per reordering, not per step: a fresh offsets array is acceptable here.
  std::vector<std::uint32_t> offsets(offsets_.size(), 0);
  scratch_.clear();
  for (std::size_t k = 0; k < order.size(); ++k) {
    offsets[k] = static_cast<std::uint32_t>(scratch_.size());
    for (std::uint32_t h = offsets_[order[k]]; h < offsets_[order[k] + 1]; ++h) {
      scratch_.push_back(contacts_[h]);
      scratch_.back().element = static_cast<std::uint32_t>(k);
    }
  }
  offsets.back() = static_cast<std::uint32_t>(scratch_.size());
  offsets_.swap(offsets);
  contacts_.swap(scratch_);
}

std::vector<double> WallContacts::normal_forces() const {
  std::vector<double> out;
  out.reserve(contacts_.size());
  for (const WallContact& c : contacts_)
    out.push_back(c.normal_force);
  return out;
}

Dissipation WallContacts::dissipated() const {
  Dissipation d;
  for (const WallContact& c : contacts_) {
    d.damping += c.damped;
    d.friction += c.slipped;
  }
  return d;
}

std::size_t WallContacts::memory_bytes() const {
  std::size_t bytes = offsets_.capacity() * sizeof(std::uint32_t) + capacity_bytes(heights_) +
                      (contacts_.capacity() + scratch_.capacity()) * sizeof(WallContact) +
                      buffers_.capacity() * sizeof(Buffer) +
                      counts_.capacity() * sizeof(std::size_t);
  for (const Buffer& b : buffers_)
    bytes += b.contacts.capacity() * sizeof(WallContact);
  return bytes;
}

}  // namespace fiberdem
