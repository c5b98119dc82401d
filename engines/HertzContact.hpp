#pragma once
// The Hertz coefficient of one pair (docs/model.md §4, thesis eq. 4.6), shared by the two passes
// that evaluate it: HertzLaw's over the collider's candidate pairs and the lattice bond pass
// (engines/LatticeBonds.hpp), which takes the contacts between face neighbours of a lattice block.
// Both give it the centre distance as bondLength (engines/BondLaw.hpp) of the same x_j - x_i, so
// they compute the same bits.
#include "core/VectorClones.hpp"
#include <type_traits>

namespace spall {

struct ContactLaw { // eq. 4.6 of a pair
  double reach;     // r_i + r_j
  double coef;      // 4/3 E* sqrt(R*)
};

// Force on i of a pair at centre distance dist, over (x_j - x_i). The overlap is clamped, not
// branched: in a lattice about half the candidate pairs overlap, at random.
// Of doubles, or of Lanes (core/VectorClones.hpp) in the lattice pass: the same operations.
template <class T = double>
T hertzCoefficient(std::type_identity_t<T> dist, double reach, double law) {
  const T overlap = maxOf<T>(reach - dist, T{});
  return -law * overlap * sqrtOf<T>(overlap) / dist;
}

} // namespace spall
