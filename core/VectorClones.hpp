#pragma once
// SPALL_VECTOR_CLONES: the attribute of the hot vectorised loops (bond pass, rupture check), so
// that one portable binary runs them 8, 4 or 2 doubles wide (AVX-512, AVX2, SSE2), picked once at
// load time from the CPU (GCC function multiversioning, an ifunc). Every clone computes bitwise
// the same results: the lanes are independent (no reductions over doubles), sqrt and division are
// correctly rounded at every width, and the build forbids FMA contraction (-ffp-contract=off in
// CMakeLists.txt); tests/test_lattice_bonds.cpp checks the pass against scalar code.
#define SPALL_VECTOR_CLONES gnu::target_clones("avx512f", "avx2", "default")

#include <bit>
#include <cstdint>

namespace spall {
// c ? a : b as bit operations, for those loops: g++ 12 turns a ?: whose operands are computed only
// for it into a branch (a floating-point operation may trap), and the loop then stays scalar.
inline double blend(bool c, double a, double b) {
  const std::uint64_t m = std::uint64_t{0} - c; // all ones if c
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & m) |
                               (std::bit_cast<std::uint64_t>(b) & ~m));
}
} // namespace spall
