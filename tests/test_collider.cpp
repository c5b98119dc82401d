// Collider: the hashed cell grid finds exactly the pairs a brute-force search finds, and its size
// is bounded by the number of bodies however far they are spread (a fragment thrown a millimetre
// away used to make the collider allocate and clear a grid spanning the gap at every rebuild).
#include "TestScene.hpp"
#include "core/Rng.hpp"
#include "core/Scene.hpp"
#include "core/SpatialHash.hpp"
#include "engines/Collider.hpp"
#include <algorithm>
#include <catch2/catch.hpp>
#include <set>
#include <utility>

using namespace spall;

namespace {

using PairSet = std::set<std::pair<Index, Index>>;

// Every particle pair closer than r_i + r_j + skin, by an O(N^2) search.
PairSet bruteForcePairs(const Bodies& b, double skin) {
  PairSet out;
  for (std::size_t i = 0; i < b.size(); ++i)
    for (std::size_t j = i + 1; j < b.size(); ++j) {
      const double cut = b.r[i] + b.r[j] + skin;
      if ((b.x[j] - b.x[i]).squaredNorm() < cut * cut)
        out.emplace(static_cast<Index>(i), static_cast<Index>(j));
    }
  return out;
}

PairSet colliderPairs(const Contacts& c) {
  PairSet out;
  for (std::size_t k = 0; k < c.size(); ++k) out.emplace(c.i[k], c.j[k]);
  return out;
}

const char* kBlock = R"(
[lattice]
size = 1.16e-6 1.16e-6 0.58e-6
radius = 58e-9
porosity = 0.1
[engines]
list = collider bond_force hertz_law velocity_verlet
)";

} // namespace

TEST_CASE("SpatialHash: members of each cell in ascending order, also for far cells") {
  Rng rng(7);
  std::vector<SpatialHash::Cell> cells;
  for (int p = 0; p < 2000; ++p) {
    const auto pick = [&] { return static_cast<std::int64_t>(rng.next() % 9) - 4; };
    cells.push_back({pick(), pick(), pick()});
  }
  cells.push_back({SpatialHash::kMaxCell, -SpatialHash::kMaxCell, 3}); // a far member
  SpatialHash grid;
  grid.build(cells);
  CHECK(grid.occupiedCells() == std::set<SpatialHash::Cell>(cells.begin(), cells.end()).size());
  CHECK(grid.tableSlots() <= 4 * cells.size());
  for (const auto& c : std::set<SpatialHash::Cell>(cells.begin(), cells.end())) {
    std::vector<std::uint32_t> expected;
    for (std::size_t p = 0; p < cells.size(); ++p)
      if (cells[p] == c) expected.push_back(static_cast<std::uint32_t>(p));
    const auto got = grid.members(c);
    CHECK(std::vector<std::uint32_t>(got.begin(), got.end()) == expected);
  }
  CHECK(grid.members({5, 5, 5}).empty());
  CHECK(cellCoordinate(1e300) == SpatialHash::kMaxCell);
  CHECK(cellCoordinate(-2.5) == -3);
}

TEST_CASE("Collider: a particle thrown a millimetre away in a fracture run costs one cell") {
  auto s = test::sceneFromIni(kBlock);
  Bodies& b = s->bodies;
  auto* collider = s->find<Collider>();
  REQUIRE(colliderPairs(s->contacts) == bruteForcePairs(b, collider->skin()));
  const std::size_t slotsIntact = collider->tableSlots();

  // Throw body 0 a millimetre away along the diagonal, fast; shake the rest so bonds break.
  b.x[0] += Vec3(1e-3, 1e-3, 1e-3);
  b.v[0] = Vec3(2e3, 2e3, 2e3);
  Rng rng(3);
  for (std::size_t k = 1; k < b.size(); ++k)
    b.v[k] = Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5) * 400.0;
  const auto rebuildsBefore = s->contacts.rebuilds;
  for (int n = 0; n < 200; ++n) s->step();

  CHECK(!s->ruptures.empty());                        // a fracture run
  CHECK(s->contacts.rebuilds - rebuildsBefore >= 10); // the flyer forces frequent rebuilds
  // The grid's size is set by the number of particles, not by the distance they span.
  CHECK(collider->occupiedCells() <= b.size());
  CHECK(collider->tableSlots() == slotsIntact);
  // Still exactly the brute-force candidates (the flyer has none).
  collider->rebuild(*s);
  const PairSet pairs = colliderPairs(s->contacts);
  CHECK(pairs == bruteForcePairs(b, collider->skin()));
  CHECK(std::none_of(pairs.begin(), pairs.end(), [](auto p) { return p.first == 0; }));
}

TEST_CASE("Collider: a non-finite position stops the run with one clear error") {
  auto s = test::sceneFromIni(kBlock);
  s->bodies.x[5].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(s->find<Collider>()->rebuild(*s), RunError);
}
