#include "engines/RuptureLimit.hpp"
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace spall {

double heldSquaredLength(double b0, double delta) {
  // bondLength's last operation on s (engines/BondLaw.hpp), then u > delta.
  const auto breaks = [&](std::uint64_t bits) {
    return std::sqrt(std::bit_cast<double>(bits)) - b0 > delta;
  };
  // Non-negative doubles are ordered as their bit patterns: bisect between +0 and +inf.
  std::uint64_t held = 0,
                broken = std::bit_cast<std::uint64_t>(std::numeric_limits<double>::infinity());
  if (breaks(held)) return -1;
  if (!breaks(broken)) return std::numeric_limits<double>::infinity();
  while (broken - held > 1) {
    const std::uint64_t mid = held + (broken - held) / 2;
    (breaks(mid) ? broken : held) = mid;
  }
  return std::bit_cast<double>(held);
}

} // namespace spall
