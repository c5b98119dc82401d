#include "core/SpatialHash.hpp"
#include <algorithm>
#include <bit>
#include <cmath>

namespace spall {

namespace {
// Mixes a cell into a well-spread 64-bit hash (splitmix64 finaliser over a linear combination).
std::uint64_t hashCell(const SpatialHash::Cell& c) {
  std::uint64_t h = static_cast<std::uint64_t>(c[0]) * 0x9E3779B97F4A7C15ull ^
                    static_cast<std::uint64_t>(c[1]) * 0xC2B2AE3D27D4EB4Full ^
                    static_cast<std::uint64_t>(c[2]) * 0x165667B19E3779F9ull;
  h ^= h >> 30, h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27, h *= 0x94D049BB133111EBull;
  return h ^ (h >> 31);
}
} // namespace

std::int64_t cellCoordinate(double q) {
  const double bound = static_cast<double>(SpatialHash::kMaxCell);
  return static_cast<std::int64_t>(std::floor(std::clamp(q, -bound, bound)));
}

SpatialHash::Cell cellOf(const Vec3& p, const Vec3& origin, double size) {
  const Vec3 q = (p - origin) / size;
  return {cellCoordinate(q.x()), cellCoordinate(q.y()), cellCoordinate(q.z())};
}

std::size_t SpatialHash::slotOf(const Cell& c) const {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t s = hashCell(c) & mask;; s = (s + 1) & mask) {
    if (slots_[s] == kEmpty) return s;
    // Component by component: std::array's == is a call to memcmp here (g++ 12).
    const Cell& k = keys_[slots_[s]];
    if (k[0] == c[0] && k[1] == c[1] && k[2] == c[2]) return s;
  }
}

void SpatialHash::build(const std::vector<Cell>& cellOf) {
  // At most half full, so linear probing stays short.
  slots_.assign(std::bit_ceil(std::max<std::size_t>(16, 2 * cellOf.size())), kEmpty);
  keys_.clear();
  std::vector<std::uint32_t> cellNumber(cellOf.size());
  for (std::size_t p = 0; p < cellOf.size(); ++p) {
    const std::size_t s = slotOf(cellOf[p]);
    if (slots_[s] == kEmpty) {
      slots_[s] = static_cast<std::uint32_t>(keys_.size());
      keys_.push_back(cellOf[p]);
    }
    cellNumber[p] = slots_[s];
  }
  // Counting sort of members by cell, ascending p within a cell.
  start_.assign(keys_.size() + 1, 0);
  for (auto c : cellNumber) ++start_[c + 1];
  for (std::size_t c = 0; c < keys_.size(); ++c) start_[c + 1] += start_[c];
  members_.resize(cellOf.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t p = 0; p < cellOf.size(); ++p)
    members_[fill[cellNumber[p]]++] = static_cast<std::uint32_t>(p);
}

void SpatialHash::Neighbourhood::moveTo(const Cell& q) {
  const bool sameRow = valid_ && q[1] == centre_[1] && q[2] == centre_[2];
  if (sameRow && q[0] == centre_[0]) return;
  const bool next = sameRow && q[0] == centre_[0] + 1;
  for (std::int64_t dz = -1, k = 0; dz <= 1; ++dz)
    for (std::int64_t dy = -1; dy <= 1; ++dy, k += 3) {
      if (next) // the row's cells dx = 0, 1 become dx = -1, 0
        cells_[k] = cells_[k + 1], cells_[k + 1] = cells_[k + 2];
      for (std::int64_t dx = next ? 1 : -1; dx <= 1; ++dx)
        cells_[k + 1 + dx] = grid_.members({q[0] + dx, q[1] + dy, q[2] + dz});
    }
  centre_ = q, valid_ = true;
}

std::span<const std::uint32_t> SpatialHash::members(const Cell& c) const {
  const std::uint32_t n = slots_[slotOf(c)];
  if (n == kEmpty) return {};
  return {members_.data() + start_[n], members_.data() + start_[n + 1]};
}

} // namespace spall
