// ruptures.csv (engines/RuptureLog): one row per event in commit order, each as printf's
// "%lld,%.17g,%u,%lld,%lld,%.17g,%.17g,%.17g,<cause>" writes it, also for a commit of more rows
// than one formatting block and at any thread count.
#include "TestScene.hpp"
#include "core/Parallel.hpp"
#include "core/Rng.hpp"
#include "engines/RuptureLog.hpp"
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

using namespace spall;

namespace {
// The log of two commits (3 events, then `many`) with midpoints of every sign and size.
std::string logOf(int threads, std::size_t many, std::string& want) {
  ThreadLimit limit(threads);
  auto s = test::sceneFromIni(R"(
[lattice]
size = 464e-9 464e-9 464e-9
radius = 58e-9
[engines]
list = rk4 rupture_log
[rk4]
dt = 1e-12
)");
  Rng rng(3);
  auto real = [&] { return (2 * rng.uniform() - 1) * std::pow(10.0, 40 * rng.uniform() - 30); };
  const std::size_t bonds = s->bonds.size();
  REQUIRE(bonds > 100);
  auto commit = [&](std::size_t n, std::int64_t step, double time) {
    RuptureEvent* e = s->ruptures.append(n, step, time);
    for (std::size_t k = 0; k < n; ++k)
      e[k] = RuptureEvent(static_cast<std::uint32_t>((k * 37) % bonds),
                          Vec3(real(), real(), real()), RuptureCause::Tension);
  };
  auto* log = s->find<RuptureLog>();
  commit(3, 5, 1.25e-12);
  log->step(*s);
  commit(many, 6, real());
  log->finish(*s);
  want = "step,time,bond,id_a,id_b,x,y,z,cause\n";
  char row[256];
  for (std::size_t k = 0; k < s->ruptures.size(); ++k) {
    const RuptureEvent& e = s->ruptures[k];
    std::snprintf(row, sizeof row, "%lld,%.17g,%u,%lld,%lld,%.17g,%.17g,%.17g,%s\n",
                  static_cast<long long>(s->ruptures.step(k)), s->ruptures.time(k), e.bond,
                  static_cast<long long>(s->bodies.id[s->bonds.i[e.bond]]),
                  static_cast<long long>(s->bodies.id[s->bonds.j[e.bond]]), e.midpoint.x(),
                  e.midpoint.y(), e.midpoint.z(), ruptureCauseName(e.cause));
    want += row;
  }
  std::ifstream in(s->outputDir + "/ruptures.csv");
  std::stringstream got;
  got << in.rdbuf();
  return got.str();
}
} // namespace

TEST_CASE("rupture_log writes each event as printf's %.17g row, in order, at 1 and 2 threads") {
  for (int threads : {1, 2}) {
    INFO(threads << " threads");
    std::string want;
    const std::string got = logOf(threads, 10001, want);
    REQUIRE(std::count(got.begin(), got.end(), '\n') == 10005);
    REQUIRE(got == want);
  }
}
