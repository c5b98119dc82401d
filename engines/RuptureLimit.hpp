#pragma once
// The rupture criterion of a bond, u = |d| - b0 > delta (docs/model.md §3, eq. 4.14), as one
// comparison of the squared length s = dx dx + dy dy + dz dz, without the square root: |d| =
// sqrt(s) rounds monotonically in s, and so does |d| - b0, so u > delta holds exactly for the s
// above a threshold. The lattice path's rupture search compares s with it (no square root, which
// bounded that pass) and decides bit for bit as bondLength (engines/BondLaw.hpp) does;
// tests/test_rupture_limit.cpp checks that at the threshold.

namespace spall {

// The largest s at which a bond of length b0 and rupture stretch delta holds: for every d,
// bondLength(dx, dy, dz) - b0 > delta exactly when dx * dx + dy * dy + dz * dz > the result
// (-1 if no s >= 0 holds, +inf if every finite s does; a NaN s holds).
double heldSquaredLength(double b0, double delta);

} // namespace spall
