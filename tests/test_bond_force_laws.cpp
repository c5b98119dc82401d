// BondForce keeps a lattice block's bond laws as a table by bond length, or one per bond when the
// lengths are plain doubles (more distinct lengths in the scene than their 16-bit index holds):
// both give every bond of the block the same law, and the block stays on the lattice path.
#include "TestScene.hpp"
#include "engines/BondForce.hpp"
#include <catch2/catch.hpp>
#include <cstring>

using namespace spall;

TEST_CASE("a lattice block's bond laws by length and per bond agree") {
  const char* ini = R"(
[lattice]
size = 0.58e-6 0.464e-6 0.464e-6
radius = 58e-9
porosity = 0.2
[engines]
list = bond_force velocity_verlet
)";
  auto tabled = test::sceneFromIni(ini, false);
  auto plain = test::sceneFromIni(ini, false);
  const std::size_t latticeBonds = tabled->bonds.size();
  for (int e = 0; e < 70000; ++e) plain->bonds.add(0, 1, 1e-7 * (1 + 1e-6 * e));
  tabled->setup(), plain->setup();
  REQUIRE(tabled->bonds.b0.indexed());
  REQUIRE(!plain->bonds.b0.indexed());
  const BondForce& t = *tabled->find<BondForce>();
  const BondForce& p = *plain->find<BondForce>();
  REQUIRE(t.latticeBonds() == latticeBonds);
  REQUIRE(p.latticeBonds() == latticeBonds);
  std::size_t differ = 0;
  for (std::size_t k = 0; k < latticeBonds; ++k)
    differ += std::memcmp(&t.law(k), &p.law(k), sizeof(BondLaw)) != 0;
  CHECK(differ == 0);
}
