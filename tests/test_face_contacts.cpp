// The Hertz contacts between face neighbours of a lattice block, added by the lattice bond pass
// (BondForce::takeFaceContacts, engines/LatticeBonds.hpp), against bond_force + hertz_law
// unfused: the general bond path and HertzLaw's pass over every candidate pair. Each pair's
// Hertz coefficient is the same bits; it is added to its face bond's coefficient and summed in
// another order, so the forces agree to rounding (stated tolerance 1e-13 of the largest force).
#include "TestScene.hpp"
#include "core/Parallel.hpp"
#include "engines/BondForce.hpp"
#include "engines/HertzLaw.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

using namespace spall;

namespace {
// A porous block (7 x 6 x 5 sites) and an indenter-sized sphere pressed 3 nm into its top: its
// pairs stay with HertzLaw's pass, beside the face contacts of the lattice pass.
std::string blockIni(const std::string& engines, const std::string& extra = "") {
  return R"(
[lattice]
size = 0.812e-6 0.696e-6 0.58e-6
radius = 58e-9
porosity = 0.2
[sphere.tip]
group = indenter
radius = 400e-9
position = 0.406e-6 0.29e-6 0.977e-6
[engines]
list = )" +
         engines + "\n" + extra;
}

// The block with every position moved by up to 2 nm per component (about half the face pairs
// overlap; bonds stretched, compressed and past delta), 10 % of the bonds broken, one top body
// lifted far off the block (its face pairs leave the collider's list: the lattice pass still
// evaluates them, to zero); the general path only if `general` (the lattice record dropped).
std::unique_ptr<Scene> block(bool general, const std::string& engines) {
  auto s = test::sceneFromIni(blockIni(engines), false, 3);
  Rng rng(5);
  for (std::size_t n = 0; n + 1 < s->bodies.size(); ++n) // not the tip (the last body)
    for (int k = 0; k < 3; ++k) s->bodies.x[n][k] += 2e-9 * (2 * rng.uniform() - 1);
  s->bodies.x[s->bodies.size() - 2].z() += 1e-6;
  for (auto& on : s->bonds.intact) on = rng.uniform() >= 0.1;
  if (general) s->bonds.lattices.clear();
  s->setup();
  return s;
}

std::vector<Vec3> forces(Scene& s) {
  std::vector<Vec3> f;
  s.evaluateForces({s.bodies.x.data(), s.bodies.v.data(), 0}, f);
  return f;
}

// Face pairs of the lattice that overlap, over all face pairs (neighbouring sites both occupied).
double overlappingFaceFraction(const Scene& s) {
  const auto& bd = s.bodies;
  std::size_t faces = 0, overlapping = 0;
  for (std::size_t i = 0; i < bd.size(); ++i)
    for (std::size_t j = i + 1; j < bd.size(); ++j) {
      if (bd.isTool(static_cast<Index>(i)) || bd.isTool(static_cast<Index>(j))) continue;
      const double built = (bd.x[j] - bd.x[i]).norm();
      if (built > 2.1 * bd.r[i] || built < 1.9 * bd.r[i]) continue; // not a face pair
      ++faces;
      overlapping += built < bd.r[i] + bd.r[j];
    }
  return faces ? static_cast<double>(overlapping) / static_cast<double>(faces) : 0;
}

// The forces of bond_force then hertz_law on s computed here by plain scalar code in the fused
// order: per body its bonds in ascending index, coef (x_other - x_n) with coef = intact F(u) / |d|
// plus, for a face bond, the pair's Hertz coefficient; then the sum over its other candidate
// pairs (not face pairs of the block) in ascending order.
std::vector<Vec3> scalarFusedForces(const Scene& s) {
  const Bonds& b = s.bonds;
  const auto& bd = s.bodies;
  const auto& x = bd.x;
  const auto& bf = *s.find<BondForce>();
  auto hertz = [&](Index i, Index j, double len) { // eq. 4.6, HertzLaw's arithmetic
    const Material &mi = s.material(bd.material[i]), &mj = s.material(bd.material[j]);
    const double eStar = 1 / ((1 - mi.nu * mi.nu) / mi.E + (1 - mj.nu * mj.nu) / mj.E);
    const double ri = bd.r[i], rj = bd.r[j], rStar = ri * rj / (ri + rj);
    return hertzCoefficient(len, ri + rj, 4.0 / 3.0 * eStar * std::sqrt(rStar));
  };
  auto length = [&](Index i, Index j) {
    const Vec3 d = x[j] - x[i];
    return std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z());
  };
  std::vector<std::vector<std::size_t>> bondsOf(bd.size()), pairsOf(bd.size());
  for (std::size_t k = 0; k < b.size(); ++k)
    bondsOf[b.i[k]].push_back(k), bondsOf[b.j[k]].push_back(k);
  const auto& c = s.contacts;
  for (std::size_t p = 0; p < c.size(); ++p)
    if (!bf.takesContact(c.i[p], c.j[p]))
      pairsOf[c.i[p]].push_back(p), pairsOf[c.j[p]].push_back(p);
  std::vector<Vec3> f(bd.size(), Vec3::Zero());
  for (std::size_t n = 0; n < f.size(); ++n) {
    Vec3 sum = Vec3::Zero();
    for (const std::size_t k : bondsOf[n]) {
      const double len = length(b.i[k], b.j[k]);
      double coef = static_cast<double>(b.intact[k]) * bf.law(k).force(len - b.b0[k]) / len;
      if (b.b0[k] < 1.2 * (bd.r[b.i[k]] + bd.r[b.j[k]])) coef += hertz(b.i[k], b.j[k], len);
      sum += coef * (x[b.i[k] ^ b.j[k] ^ static_cast<Index>(n)] - x[n]);
    }
    f[n] += sum;
    sum = Vec3::Zero();
    for (const std::size_t p : pairsOf[n])
      sum += hertz(c.i[p], c.j[p], length(c.i[p], c.j[p])) *
             (x[c.i[p] ^ c.j[p] ^ static_cast<Index>(n)] - x[n]);
    f[n] += sum;
  }
  return f;
}

void checkClose(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  REQUIRE(a.size() == b.size());
  double diff = 0, scale = 0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    diff = std::max(diff, (a[n] - b[n]).norm());
    scale = std::max(scale, b[n].norm());
  }
  INFO("largest force " << scale << " N, largest difference " << diff << " N");
  REQUIRE(scale > 0);
  CHECK(diff <= 1e-13 * scale);
}
} // namespace

TEST_CASE("the lattice pass's face contacts give bond_force + hertz_law's forces unfused") {
  for (const char* engines :
       {"collider bond_force hertz_law velocity_verlet", "collider hertz_law bond_force rk4"}) {
    INFO("engines " << engines);
    auto fused = block(false, engines), unfused = block(true, engines);
    const auto& hf = *fused->find<HertzLaw>();
    const auto& hu = *unfused->find<HertzLaw>();
    REQUIRE(fused->find<BondForce>()->latticeBonds() == fused->bonds.size());
    REQUIRE(unfused->find<BondForce>()->latticeBonds() == 0);
    const double overlapping = overlappingFaceFraction(*fused);
    INFO("overlapping face pairs " << overlapping);
    REQUIRE(overlapping > 0.35);
    REQUIRE(overlapping < 0.65);
    const auto ff = forces(*fused), fu = forces(*unfused);
    const std::size_t pairs = fused->contacts.size();
    INFO(pairs << " candidate pairs, fused pass evaluates " << hf.evaluatedPairs());
    CHECK(hu.evaluatedPairs() == pairs);
    CHECK(hf.evaluatedPairs() > 0); // the tip's pairs
    CHECK(hf.evaluatedPairs() < pairs / 20);
    checkClose(ff, fu);
    // The contact forces at the committed state still come from every candidate pair.
    std::vector<Vec3> pf = fused->pairForces(), pu = unfused->pairForces();
    CHECK(std::memcmp(pf.data(), pu.data(), pf.size() * sizeof(Vec3)) == 0);
  }
}

TEST_CASE("the lattice pass's face contacts are bitwise the same at 1 and 2 threads") {
  std::vector<Vec3> f[2];
  for (const int threads : {1, 2}) {
    ThreadLimit limit(threads);
    auto s = block(false, "collider bond_force hertz_law rk4");
    f[threads - 1] = forces(*s);
    REQUIRE(s->find<HertzLaw>()->evaluatedPairs() < s->contacts.size());
    for (int k = 0; k < 20; ++k) s->step(); // collider rebuilds and ruptures included
    const auto after = forces(*s);
    f[threads - 1].insert(f[threads - 1].end(), after.begin(), after.end());
  }
  REQUIRE(f[0].size() == f[1].size());
  CHECK(std::memcmp(f[0].data(), f[1].data(), f[0].size() * sizeof(Vec3)) == 0);
}

// The pass runs at the CPU's vector width (core/VectorClones.hpp); every width must give the
// bits of scalar code (under valgrind, which has no AVX-512, the AVX2 clone runs).
TEST_CASE("the lattice pass's face contacts give bitwise the forces of scalar code") {
  auto s = block(false, "collider bond_force hertz_law rk4");
  const auto f = forces(*s), ref = scalarFusedForces(*s);
  REQUIRE(s->find<HertzLaw>()->evaluatedPairs() < s->contacts.size());
  REQUIRE(f.size() == ref.size());
  CHECK(std::memcmp(f.data(), ref.data(), f.size() * sizeof(Vec3)) == 0);
}

// No production path sets a scene up twice, but nothing forbids it: the contacts stay counted once.
TEST_CASE("a second setup keeps the face contacts counted once") {
  auto s = block(false, "collider bond_force hertz_law rk4");
  const auto before = forces(*s);
  const std::size_t evaluated = s->find<HertzLaw>()->evaluatedPairs();
  s->setup();
  const auto after = forces(*s);
  CHECK(s->find<HertzLaw>()->evaluatedPairs() == evaluated);
  REQUIRE(after.size() == before.size());
  CHECK(std::memcmp(after.data(), before.data(), after.size() * sizeof(Vec3)) == 0);
}

TEST_CASE("face contacts stay with hertz_law without bond_force or with elastic_plastic") {
  for (const auto& [engines, extra] : {std::pair{"collider hertz_law rk4", ""},
                                       std::pair{"collider bond_force hertz_law rk4",
                                                 "[hertz_law]\ncontact = elastic_plastic\n"}}) {
    INFO("engines " << engines << " " << extra);
    auto s = test::sceneFromIni(blockIni(engines, extra));
    forces(*s);
    CHECK(s->find<HertzLaw>()->evaluatedPairs() == s->contacts.size());
  }
}
