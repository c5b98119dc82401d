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

RuptureEvent* Ruptures::append(std::size_t n, std::int64_t step, double time) {
  const std::size_t first = events_.size();
  if (n && (commits_.empty() || commits_.back().step != step || commits_.back().time != time))
    commits_.push_back({step, time, first});
  events_.resize(first + n);
  return events_.data() + first;
}

const Ruptures::Commit& Ruptures::commitOf(std::size_t e) const {
  return *(std::upper_bound(commits_.begin(), commits_.end(), e,
                            [](std::size_t k, const Commit& c) { return k < c.first; }) -
           1);
}

std::size_t Bonds::countBroken() const {
  return static_cast<std::size_t>(std::count(intact.begin(), intact.end(), 0));
}

} // namespace spall
