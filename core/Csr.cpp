#include "core/Csr.hpp"

namespace spall {

void Csr::build(std::size_t nBodies, const std::vector<Index>& a, const std::vector<Index>& b) {
  start.assign(nBodies + 1, 0);
  for (std::size_t k = 0; k < a.size(); ++k) ++start[a[k] + 1], ++start[b[k] + 1];
  for (std::size_t n = 0; n < nBodies; ++n) start[n + 1] += start[n];
  entry.resize(start[nBodies]);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  // Ascending k, so each body's entries come out in interaction order (a counting sort).
  for (std::size_t k = 0; k < a.size(); ++k) {
    const auto e = static_cast<std::uint32_t>(k) << 1;
    entry[fill[a[k]]++] = e;
    entry[fill[b[k]]++] = e | 1u;
  }
}

} // namespace spall
