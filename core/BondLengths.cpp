#include "core/BondLengths.hpp"
#include <bit>
#include <limits>

namespace spall {

void BondLengths::push_back(double length) {
  if (!plain_.empty()) return plain_.push_back(length);
  const auto [it, fresh] = lookup_.emplace(std::bit_cast<std::uint64_t>(length),
                                           static_cast<std::uint16_t>(table_.size()));
  if (fresh && table_.size() > std::numeric_limits<std::uint16_t>::max()) {
    plain_.reserve(index_.capacity());
    for (const std::uint16_t t : index_) plain_.push_back(table_[t]);
    plain_.push_back(length);
    table_ = {}, index_ = {}, lookup_ = {};
    return;
  }
  if (fresh) table_.push_back(length);
  index_.push_back(it->second);
}

void BondLengths::indexTable() {
  lookup_.clear();
  for (std::size_t t = 0; t < table_.size(); ++t)
    lookup_.emplace(std::bit_cast<std::uint64_t>(table_[t]), static_cast<std::uint16_t>(t));
}

std::size_t BondLengths::memoryBytes() const {
  return 8 * (table_.capacity() + plain_.capacity()) + 2 * index_.capacity() +
         lookup_.size() * (sizeof(std::uint64_t) + sizeof(std::uint16_t) + 2 * sizeof(void*));
}

} // namespace spall
