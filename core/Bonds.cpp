#include "core/Bonds.hpp"
#include <algorithm>

namespace spall {

void Bonds::add(Index a, Index b, double length) {
  i.push_back(std::min(a, b));
  j.push_back(std::max(a, b));
  b0.push_back(length);
  intact.push_back(1);
}

void Bonds::reserve(std::size_t n) {
  i.reserve(n), j.reserve(n), b0.reserve(n), intact.reserve(n);
}

const char* ruptureCauseName(RuptureCause c) {
  switch (c) {
  case RuptureCause::Tension:
    return "tension";
  }
  return "";
}

bool ruptureCauseValid(std::uint8_t c) {
  return c <= static_cast<std::uint8_t>(RuptureCause::Tension);
}

std::size_t Bonds::countBroken() const {
  return static_cast<std::size_t>(std::count(intact.begin(), intact.end(), 0));
}

} // namespace spall
