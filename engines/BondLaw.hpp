#pragma once
// The cohesive bond law, docs/model.md §3 (thesis 4.1.4, 4.2.2, eqs. 4.7-4.14):
//   tension 0 <= u <= delta:  F = A_B sigma* sin(pi u / delta)   (attractive)
//   u > delta:                F = 0 within a step; the bond breaks for good at the step's end
//   compression u < 0:        F = k0 u, k0 = A_B sigma* pi / delta (repulsive)
// with A_B = (2R)^2. Three readings of the thesis's constants (bond_force.lambda):
//   pair_distance (default): sigma* = sqrt(gamma E / (2 L)) (eq. 4.11), delta = sqrt(pi^2 gamma L /
//     (2 E)) (eq. 4.12) with L = the bond's own b0, so k0 = A_B E / b0 (Hooke, eq. 4.9);
//   atomic: the same with L = the material's atomic bond length lambda (0.52 nm);
//   delta_literal: delta = lambda given, sigma* = pi gamma / (2 delta) (eq. 4.10); eq. 4.9 then
//     does not hold (k0 = A_B sigma* pi / delta is not A_B E / b0).
#include "core/Material.hpp"
#include "core/VectorClones.hpp"
#include <type_traits>

namespace spall {

// |d| of a bond with d = x_j - x_i, as every bond loop computes it: the force pass, the lattice
// path's rupture pre-check and the rupture check must agree to the bit on u = |d| - b0 > delta.
// Of doubles, or of Lanes (core/VectorClones.hpp) in the lattice pass: the same operations.
template <class T = double>
T bondLength(std::type_identity_t<T> dx, std::type_identity_t<T> dy, std::type_identity_t<T> dz) {
  return sqrtOf<T>(dx * dx + dy * dy + dz * dz);
}

// sin(x) for x in [0, pi], inlined and vectorisable: libm's sin was 40 % of the bond loop. Folds
// to y = min(x, pi - x) in [0, pi/2] and sums y + y^3 Q(y^2), Q the degree-6 polynomial of least
// largest relative error on [0, pi/2] (Remez exchange at 60 digits: 1.5e-16, 0.7 ulp); with
// rounding at most 3 ulp from the exact sine on [0, pi/2], as the degree-21 Taylor series it
// replaced (7 terms instead of 11; tests/test_bond_law.cpp compares with std::sin).
template <class T = double> T sinZeroToPi(std::type_identity_t<T> x) {
  const T y = minOf<T>(x, 3.141592653589793 - x), z = y * y;
  constexpr double q0 = -0.16666666666666186, q1 = 0.008333333333285542,
                   q2 = -0.00019841269825056248, q3 = 2.7557316600551565e-06,
                   q4 = -2.505188027380256e-08, q5 = 1.6048095403251866e-10,
                   q6 = -7.373344513997585e-13;
  // Estrin's scheme in z (short dependency chains).
  const T z2 = z * z, z4 = z2 * z2;
  const T r0 = (q0 + q1 * z) + (q2 + q3 * z) * z2, r1 = (q4 + q5 * z) + q6 * z2;
  return y + (y * z) * (r0 + r1 * z4);
}

struct BondLaw {
  double aSigma; // A_B sigma* [N]
  double delta;  // rupture stretch [m]
  double k0;     // initial / compression stiffness [N/m]
  // Signed magnitude along i->j (> 0 attracts). Whether a bond is stretched or compressed is a
  // coin flip per bond, so the branches are bit selects (core/VectorClones.hpp), not jumps: g++
  // turns `?:` on doubles into jumps, and their mispredictions dominated the bond loop. The sine is
  // evaluated for every u and kept only for 0 <= u <= delta, so its argument needs no clamp.
  template <class T = double> T force(std::type_identity_t<T> u) const {
    const T tension = aSigma * sinZeroToPi<T>(3.141592653589793 / delta * u);
    return blend(u < 0, k0 * u, blend(u <= delta, tension, T{})); // eq. 4.14: past delta, no force
  }
  double energy(double u) const;                                                  // stored energy
  double ruptureEnergy() const { return 2 * aSigma * delta / 3.141592653589793; } // eq. 4.10
};

// The law for area A_B, material (E, gamma) and length L in eqs. 4.11-4.12.
BondLaw makeBondLaw(double area, double E, double gamma, double L);
// The law for area A_B, surface energy gamma and a given rupture stretch delta (eq. 4.10).
BondLaw makeBondLawFromDelta(double area, double gamma, double delta);

// How the thesis's constants are read (bond_force.lambda, docs/model.md §3).
enum class BondReading { PairDistance, Atomic, DeltaLiteral };
// The law of a bond of length b0 and area A_B in material m under reading r.
BondLaw bondLawFor(BondReading r, double area, const Material& m, double b0);

} // namespace spall
