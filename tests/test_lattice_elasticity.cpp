// Uniaxial-strain compression of a dense bonded block against the lattice value derived from the
// bond stiffnesses (docs/model.md §3, "scale check").
//
// Derivation. Simple cubic lattice, spacing a; bonds to the 6 face (length a, stiffness k1), 12
// edge (sqrt2 a, k2) and 8 corner (sqrt3 a, k3) neighbours. Under the affine uniaxial strain
// e_xx = e, a bond with direction n and length b stretches by u = e b n_x^2 and pulls with k u,
// whose x-component is k e b n_x^3. Across a plane x = const the bonds crossing one lattice
// column (area a^2) are 1 face bond (n_x = 1, b n_x = a), 4 edge bonds (n_x^2 = 1/2) and 4
// corner bonds (n_x^2 = 1/3), each with b n_x = a, so the force per column is
//   F = k1 e a + 4 k2 e a / 2 + 4 k3 e a / 3   =>   C11 = sigma / e = (k1 + 2 k2 + 4/3 k3) / a.
// Equal stiffness k (lambda = atomic): C11 = 13 k / (3 a); lambda = pair distance
// (k = A_B E / b0): C11 = E (1 + sqrt2 + 4 / (3 sqrt3)) ~ 3.18 E.
// For an n x n cross-section the boundary columns lack some diagonal bonds: the crossing count
// is n^2 face, 4 n (n - 1) edge and 4 (n - 1)^2 corner bonds, which gives the exact reaction of
// the finite block. The affine field is the exact equilibrium when lateral motion is blocked (the
// missing bonds of a side particle are symmetric in x), so the relaxed block must reach it.
#include "TestScene.hpp"
#include "engines/BondForce.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace spall;

namespace {
struct Result {
  double measured, expected, c11;
};

// Block of n^3 particles: the xmin layer fixed, the xmax layer moved by e (n - 1) a and held,
// all others free along x only; relaxed with local damping, then the reaction is read.
Result compress(const std::string& lambda, double e) {
  const int n = 8;
  const double a = 116e-9;
  char ini[768];
  std::snprintf(ini, sizeof ini, R"(
[lattice]
size = %g %g %g
radius = 58e-9
[engines]
list = boundary_conditions bond_force local_damper rk4
[boundary_conditions]
fix = xmin xmax
[bond_force]
lambda = %s
[rk4]
dt_safety = 0.5
)",
                n * a, n * a, n * a, lambda.c_str());
  auto s = test::sceneFromIni(ini, false);
  Bodies& b = s->bodies;
  const double xmax = (n - 0.5) * a;
  s->setup(); // fixes the two layers
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.blocked[k] == kBlockAll) {
      if (b.x[k].x() > xmax - 0.1 * a) b.x[k].x() += e * (n - 1) * a;
    } else {
      b.blocked[k] = kBlockY | kBlockZ;
    }
  }
  for (int k = 0; k < 6000; ++k) s->step();
  std::vector<Vec3> f;
  s->evaluateForces(State{b.x.data(), b.v.data(), s->time}, f);
  double reaction = 0; // force the bonds exert on the moved layer, along x
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.x[k].x() > xmax - 0.5 * a) reaction += f[k].x();
  const auto* bf = s->find<BondForce>();
  // Stiffness per class from the engine's own laws (face, edge, corner have b0 = a, sqrt2 a, sqrt3
  // a).
  double kc[3] = {0, 0, 0};
  for (std::size_t k = 0; k < s->bonds.size(); ++k)
    kc[std::lround(std::pow(s->bonds.b0[k] / a, 2)) - 1] = bf->law(k).k0;
  const double faceN = n * n, edgeN = 4.0 * n * (n - 1), cornerN = 4.0 * (n - 1) * (n - 1);
  const double expected = -e * a * (kc[0] * faceN + kc[1] * edgeN / 2 + kc[2] * cornerN / 3);
  return {reaction, expected, (kc[0] + 2 * kc[1] + 4.0 / 3.0 * kc[2]) / a};
}
} // namespace

TEST_CASE("uniaxial strain of a dense block gives the analytic lattice stiffness") {
  const Material ysz;
  SECTION("lambda = atomic, compression (linear branch)") {
    const Result r = compress("atomic", -1e-4);
    INFO("reaction " << r.measured << " N, lattice value " << r.expected << " N, C11 " << r.c11
                     << " Pa");
    CHECK(r.measured == Approx(r.expected).epsilon(0.02));
    const double k = std::pow(116e-9, 2) * ysz.E / ysz.lambda;
    CHECK(r.c11 == Approx(13 * k / (3 * 116e-9)).epsilon(1e-9)); // docs/model.md §3: ~190 TPa
  }
  SECTION("lambda = atomic, tension (sine branch, u << delta)") {
    const Result r = compress("atomic", 1e-5);
    INFO("reaction " << r.measured << " N, lattice value " << r.expected << " N");
    CHECK(r.measured == Approx(r.expected).epsilon(0.02));
  }
  SECTION("lambda = pair distance") {
    const Result r = compress("pair_distance", -1e-4);
    INFO("reaction " << r.measured << " N, lattice value " << r.expected << " N, C11/E "
                     << r.c11 / ysz.E);
    CHECK(r.measured == Approx(r.expected).epsilon(0.02));
    CHECK(r.c11 / ysz.E == Approx(1 + std::sqrt(2.0) + 4 / (3 * std::sqrt(3.0))).epsilon(1e-9));
  }
}
