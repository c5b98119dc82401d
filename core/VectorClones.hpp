#pragma once
// SPALL_VECTOR_CLONES: the attribute of the hot vectorised loops (bond pass, rupture check), so
// that one portable binary runs them 8, 4 or 2 doubles wide (AVX-512, AVX2, SSE2), picked once at
// load time from the CPU (GCC function multiversioning, an ifunc). Every clone computes bitwise
// the same results: the lanes are independent (no reductions over doubles), sqrt and division are
// correctly rounded at every width, and the build forbids FMA contraction (-ffp-contract=off in
// CMakeLists.txt); tests/test_lattice_bonds.cpp checks the pass against scalar code.
#define SPALL_VECTOR_CLONES gnu::target_clones("avx512f", "avx2", "default")

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace spall {
// c ? a : b as bit operations, for those loops: g++ 12 turns a ?: whose operands are computed only
// for it into a branch (a floating-point operation may trap), and the loop then stays scalar.
inline double blend(bool c, double a, double b) {
  const std::uint64_t m = std::uint64_t{0} - c; // all ones if c
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & m) |
                               (std::bit_cast<std::uint64_t>(b) & ~m));
}

// Eight doubles as one value (a GCC vector: one zmm register, or two ymm / four xmm in the narrower
// clones) and its comparison results (all ones or zero per lane), for loops written with explicit
// vectors. Functions that return Lanes are templates here, instantiated only in the one file that
// uses them (its 64-byte returns change the ABI in the baseline clone: -Wpsabi).
using Lanes = double __attribute__((vector_size(64)));
using LaneMask = std::int64_t __attribute__((vector_size(64)));
constexpr int kLanes = 8;

// The law's arithmetic (engines/BondLaw.hpp) written once for doubles and Lanes: std::sqrt,
// std::min, std::max and blend, lane by lane the same operations.
template <class T> T sqrtOf(T x) {
  if constexpr (std::is_same_v<T, double>) {
    return std::sqrt(x);
  } else {
    T r;
    for (int l = 0; l < kLanes; ++l) r[l] = std::sqrt(x[l]);
    return r;
  }
}
template <class T> T minOf(T a, T b) {
  if constexpr (std::is_same_v<T, double>)
    return std::min(a, b);
  else
    return b < a ? b : a; // std::min's
}
template <class T> T maxOf(T a, T b) {
  if constexpr (std::is_same_v<T, double>)
    return std::max(a, b);
  else
    return a < b ? b : a; // std::max's
}
template <class T>
requires std::is_same_v<T, Lanes> T blend(LaneMask c, T a, T b) {
  return c ? a : b;
}
} // namespace spall
