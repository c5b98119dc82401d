#pragma once
// Compressed per-body adjacency: for each body, the interactions (index, sign) that act on it, in
// ascending interaction order. Gathering through it makes force sums independent of threading.
#include "core/Types.hpp"
#include <vector>

namespace spall {

struct Csr {
  std::vector<std::uint32_t> start; // size nBodies + 1
  std::vector<std::uint32_t> entry; // interaction index << 1 | (1 if the body is the pair's j)

  // Builds from pair lists a[k], b[k] (k = interaction index) over nBodies bodies.
  void build(std::size_t nBodies, const std::vector<Index>& a, const std::vector<Index>& b);
  static std::uint32_t interaction(std::uint32_t e) { return e >> 1; }
  static double sign(std::uint32_t e) { return (e & 1u) ? -1.0 : 1.0; }
};

} // namespace spall
