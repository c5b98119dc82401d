#pragma once
// Cohesive bonds between particles (docs/model.md §3). A broken bond stays in the arrays as
// inactive with its break step; bonds are never erased, so bond indices are stable for output and
// logs.
#include "core/Types.hpp"
#include <vector>

namespace spall {

struct Bonds {
  std::vector<Index> i, j;             // body indices, i < j
  std::vector<double> b0;              // equilibrium length = initial centre distance [m]
  std::vector<std::uint8_t> intact;    // 1 intact, 0 broken
  std::vector<std::int64_t> breakStep; // -1 while intact

  std::size_t size() const { return i.size(); }
  void add(Index a, Index b, double length);
  std::size_t countBroken() const;
};

// A committed bond rupture (step, time, pair, midpoint, cause; docs/model.md §3).
struct RuptureEvent {
  std::int64_t step;
  double time;
  std::size_t bond;
  BodyId a, b;
  Vec3 midpoint;
  const char* cause;
};

} // namespace spall
