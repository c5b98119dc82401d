#include "core/Bonds.hpp"
#include <algorithm>

namespace spall {

void Bonds::add(Index a, Index b, double length) {
  i.push_back(std::min(a, b));
  j.push_back(std::max(a, b));
  b0.push_back(length);
  intact.push_back(1);
  breakStep.push_back(-1);
}

std::size_t Bonds::countBroken() const {
  return static_cast<std::size_t>(std::count(intact.begin(), intact.end(), 0));
}

} // namespace spall
