// The lattice path of the bond force (engines/LatticeBonds) against the general path
// (engines/BondForce, stored bond pairs) on the same porous lattice: the same forces and the same
// short run with ruptures. Both evaluate the same operations per bond and sum a body's bonds in
// the same order, so the stated tolerance (1e-14 of the largest force, rounding) is met with 0.
#include "TestScene.hpp"
#include "engines/BondForce.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

using namespace spall;

namespace {
// A non-cubic porous block (7 x 6 x 5 sites), so that mixed-up axes would show.
const char* kSize = "0.812e-6 0.696e-6 0.58e-6";
std::string blockIni(const std::string& size) {
  return "[lattice]\nsize = " + size +
         "\nradius = 58e-9\nporosity = 0.2\n[engines]\nlist = bond_force velocity_verlet\n";
}

// The block with random displacements (up to 2 nm: stretched, compressed and past delta bonds),
// random velocities (breaks within a few hundred steps) and 10 % of the bonds broken; the general
// path only if `general` (the lattice record dropped).
std::unique_ptr<Scene> block(bool general, const std::string& size = kSize) {
  auto s = test::sceneFromIni(blockIni(size), false, 3);
  Rng rng(17);
  for (std::size_t n = 0; n < s->bodies.size(); ++n)
    for (int k = 0; k < 3; ++k) {
      s->bodies.x[n][k] += 2e-9 * (2 * rng.uniform() - 1);
      s->bodies.v[n][k] = 200 * (2 * rng.uniform() - 1);
    }
  for (auto& on : s->bonds.intact) on = rng.uniform() >= 0.1;
  if (general) s->bonds.lattices.clear();
  s->setup();
  return s;
}

double largestDifference(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double& scale) {
  double diff = 0;
  scale = 0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    diff = std::max(diff, (a[n] - b[n]).norm());
    scale = std::max(scale, a[n].norm());
  }
  return diff;
}

// The bond forces of s computed here by plain scalar code, bond by bond in the general path's
// order: per body its bonds in ascending index, coef (x_other - x_n), coef = intact F(u) / |d|.
std::vector<Vec3> scalarBondForces(const Scene& s) {
  const Bonds& b = s.bonds;
  const auto& x = s.bodies.x;
  const auto& bf = *s.find<BondForce>();
  std::vector<std::vector<std::size_t>> bondsOf(s.bodies.size());
  for (std::size_t k = 0; k < b.size(); ++k)
    bondsOf[b.i[k]].push_back(k), bondsOf[b.j[k]].push_back(k);
  std::vector<Vec3> f(s.bodies.size(), Vec3::Zero());
  for (std::size_t n = 0; n < f.size(); ++n) {
    Vec3 sum = Vec3::Zero();
    for (const std::size_t k : bondsOf[n]) {
      const Vec3 d = x[b.j[k]] - x[b.i[k]];
      const double len = std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z());
      const double coef = static_cast<double>(b.intact[k]) * bf.law(k).force(len - b.b0[k]) / len;
      sum += coef * (x[b.i[k] ^ b.j[k] ^ static_cast<Index>(n)] - x[n]);
    }
    f[n] += sum;
  }
  return f;
}
} // namespace

TEST_CASE("lattice and general bond paths give the same forces on the same porous lattice") {
  auto lat = block(false), gen = block(true);
  const auto& bfLat = *lat->find<BondForce>();
  REQUIRE(bfLat.latticeBonds() == lat->bonds.size());
  REQUIRE(gen->find<BondForce>()->latticeBonds() == 0);
  std::vector<Vec3> fLat, fGen;
  lat->evaluateForces({lat->bodies.x.data(), lat->bodies.v.data(), 0}, fLat);
  gen->evaluateForces({gen->bodies.x.data(), gen->bodies.v.data(), 0}, fGen);
  double scale = 0;
  const double diff = largestDifference(fLat, fGen, scale);
  INFO("largest force " << scale << " N, largest difference " << diff << " N");
  REQUIRE(scale > 0);
  CHECK(diff <= 1e-14 * scale);
}

TEST_CASE("lattice and general bond paths run the same steps, ruptures included") {
  auto lat = block(false), gen = block(true);
  for (int k = 0; k < 200; ++k) lat->step(), gen->step();
  double scale = 0;
  const double diff = largestDifference(lat->bodies.x, gen->bodies.x, scale);
  INFO("largest position difference " << diff << " m");
  CHECK(diff <= 1e-14 * scale);
  REQUIRE(lat->ruptures.size() > 10);
  REQUIRE(lat->ruptures.size() == gen->ruptures.size());
  for (std::size_t e = 0; e < lat->ruptures.size(); ++e) {
    CHECK(lat->ruptures[e].bond == gen->ruptures[e].bond);
    CHECK(lat->ruptures.step(e) == gen->ruptures.step(e));
  }
  CHECK(lat->find<BondForce>()->broken() == gen->find<BondForce>()->broken());
  CHECK(lat->energy().potential.at("bond") ==
        Approx(gen->energy().potential.at("bond")).epsilon(1e-12));
}

// The pass runs at the CPU's vector width (core/VectorClones.hpp: AVX-512, AVX2 or SSE2); every
// width must give the bits of scalar code.
TEST_CASE("both bond paths give bitwise the forces of scalar code, at any vector width") {
  for (const bool general : {false, true}) {
    auto s = block(general);
    std::vector<Vec3> f;
    s->evaluateForces({s->bodies.x.data(), s->bodies.v.data(), 0}, f);
    const std::vector<Vec3> ref = scalarBondForces(*s);
    INFO((general ? "general" : "lattice") << " path");
    REQUIRE(f.size() == ref.size());
    CHECK(std::memcmp(f.data(), ref.data(), f.size() * sizeof(Vec3)) == 0);
  }
}

// The lattice pass takes a plane's neighbour rows from aligned loads, shifted by the row's offset
// mod 8 (one code path per row length mod 8): blocks 6 to 13 sites wide take each of them.
TEST_CASE("the lattice path gives the bits of scalar code for every row length mod 8") {
  for (int nx = 6; nx <= 13; ++nx) {
    const std::string size = std::to_string(nx * 116) + "e-9 0.348e-6 0.348e-6";
    INFO("lattice size " << size);
    auto s = block(false, size);
    REQUIRE(s->find<BondForce>()->latticeBonds() == s->bonds.size());
    std::vector<Vec3> f;
    s->evaluateForces({s->bodies.x.data(), s->bodies.v.data(), 0}, f);
    const std::vector<Vec3> ref = scalarBondForces(*s);
    REQUIRE(f.size() == ref.size());
    CHECK(std::memcmp(f.data(), ref.data(), f.size() * sizeof(Vec3)) == 0);
  }
}

TEST_CASE("a block whose bonds were edited after the build stays on the general path") {
  auto s = test::sceneFromIni(blockIni(kSize), false, 3);
  std::swap(s->bonds.j[0], s->bonds.j[1]);
  s->setup();
  CHECK(s->find<BondForce>()->latticeBonds() == 0);
}

// A block one site thick in x, y or z, or a single site, has directions without any bond: the
// lattice path must still give the general path's forces (finite, bitwise), after a step too.
TEST_CASE("blocks one site thick give the general path's forces") {
  for (const char* size :
       {"0.348e-6 0.232e-6 0.116e-6", "0.116e-6 0.348e-6 0.232e-6", "0.116e-6 0.116e-6 0.116e-6"}) {
    INFO("lattice size " << size);
    std::vector<Vec3> f[2];
    for (const bool general : {false, true}) {
      auto s = test::sceneFromIni(
          std::string("[lattice]\nsize = ") + size +
              "\nradius = 58e-9\n[engines]\nlist = bond_force rk4\n[rk4]\ndt = 1e-12\n",
          false);
      Rng rng(5);
      for (auto& x : s->bodies.x) x += 2e-9 * Vec3(rng.uniform(), rng.uniform(), rng.uniform());
      if (general) s->bonds.lattices.clear();
      s->setup();
      REQUIRE(s->find<BondForce>()->latticeBonds() == (general ? 0 : s->bonds.size()));
      s->step(); // BondForce::step on a block with few or no bonds
      s->evaluateForces({s->bodies.x.data(), s->bodies.v.data(), 0}, f[general]);
    }
    REQUIRE(f[0].size() == f[1].size());
    CHECK(std::memcmp(f[0].data(), f[1].data(), f[0].size() * sizeof(Vec3)) == 0);
  }
}
