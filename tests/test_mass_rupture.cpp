// A step in which about a third of a lattice block's bonds break (as in spall_bench's
// BM_Rk4StepBreak): the lattice path (engines/LatticeBonds, its rupture search on the site grid)
// and the general path (engines/BondForce, stored bond pairs) commit the same ruptures, in the
// same order, with the same midpoints, and leave the same bonds intact.
#include "TestScene.hpp"
#include "core/Rng.hpp"
#include "engines/BondForce.hpp"
#include <catch2/catch.hpp>
#include <cstring>

using namespace spall;

namespace {
// 9 x 8 x 7 sites: planes of 72 sites, so most planes list more than 13 ruptures.
std::unique_ptr<Scene> stretchedBlock(bool general) {
  auto s = test::sceneFromIni(R"(
[lattice]
size = 1.044e-6 0.928e-6 0.812e-6
radius = 58e-9
porosity = 0.15
[engines]
list = bond_force velocity_verlet
)",
                              false, 3);
  if (general) s->bonds.lattices.clear();
  s->setup();
  // Face bonds stretched to 0.8 of their delta: corner bonds past theirs, edge bonds near.
  const double delta = s->find<BondForce>()->law(0).delta, a = s->bonds.b0[0];
  Vec3 centre = Vec3::Zero();
  for (const Vec3& x : s->bodies.x) centre += x / static_cast<double>(s->bodies.size());
  Rng rng(11);
  for (Vec3& x : s->bodies.x) {
    x = centre + (1 + 0.8 * delta / a) * (x - centre);
    for (int k = 0; k < 3; ++k) x[k] += 0.05 * delta * (2 * rng.uniform() - 1);
  }
  return s;
}
} // namespace

TEST_CASE("lattice and general paths commit the same mass rupture") {
  auto lat = stretchedBlock(false), gen = stretchedBlock(true);
  REQUIRE(lat->find<BondForce>()->latticeBonds() == lat->bonds.size());
  REQUIRE(gen->find<BondForce>()->latticeBonds() == 0);
  lat->step(), gen->step();
  INFO("bonds " << lat->bonds.size() << ", broken " << lat->ruptures.size());
  REQUIRE(lat->ruptures.size() > lat->bonds.size() / 5);
  REQUIRE(lat->ruptures.size() == gen->ruptures.size());
  for (std::size_t e = 0; e < lat->ruptures.size(); ++e) {
    const RuptureEvent &l = lat->ruptures[e], &g = gen->ruptures[e];
    REQUIRE(l.bond == g.bond);
    REQUIRE(std::memcmp(l.midpoint.data(), g.midpoint.data(), sizeof(Vec3)) == 0);
  }
  CHECK(lat->bonds.intact == gen->bonds.intact);
  CHECK(lat->find<BondForce>()->broken() == lat->ruptures.size());
}

TEST_CASE("Ruptures: each event reads the step and time of its commit") {
  Ruptures log;
  RuptureEvent* e = log.append(2, 3, 0.5);
  e[0] = {7, Vec3::Zero(), RuptureCause::Tension}, e[1] = {9, Vec3::Ones(), RuptureCause::Tension};
  log.append(0, 4, 0.75); // a step without ruptures leaves no commit
  log.push_back(5, 1.0, {2, Vec3::Zero(), RuptureCause::Tension});
  log.push_back(5, 1.0, {4, Vec3::Zero(), RuptureCause::Tension}); // the same commit
  REQUIRE(log.size() == 4);
  CHECK(log[1].bond == 9);
  CHECK(log[1].midpoint == Vec3::Ones());
  CHECK((log.step(0) == 3 && log.step(1) == 3 && log.step(2) == 5 && log.step(3) == 5));
  CHECK((log.time(1) == 0.5 && log.time(3) == 1.0));
  log.clear();
  CHECK(log.empty());
}
