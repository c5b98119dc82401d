// The bond law of docs/model.md §3 (thesis eqs. 4.10-4.14), checked against its closed-form values.
#include "TestScene.hpp"
#include "engines/BondForce.hpp"
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <regex>

using namespace spall;
using std::numbers::pi;

namespace {
// Two particles of radius 58 nm on a face bond; body 0 fixed, body 1 moves along x with a
// prescribed velocity (blocked x, so its motion is exact).
const char* kPairIni = R"(
[sphere.a]
group = particle
radius = 58e-9
position = 0 0 0
blocked = all
[sphere.b]
group = particle
radius = 58e-9
position = 116e-9 0 0
velocity = %g 0 0
blocked = all
[engines]
list = bond_force rk4
[rk4]
dt = %g
)";

std::unique_ptr<Scene> pair(double v, double dt) {
  char ini[1024];
  std::snprintf(ini, sizeof ini, kPairIni, v, dt);
  auto s = test::sceneFromIni(ini, false);
  s->bonds.add(0, 1, 116e-9);
  s->setup();
  return s;
}

// The summary's bond_classes entry of one class, as "key": value text.
std::string classEntry(const std::string& classes, const std::string& name) {
  const std::smatch m = [&] {
    std::smatch r;
    std::regex_search(classes, r, std::regex("\\{[^}]*\"class\": \"" + name + "\"[^}]*\\}"));
    return r;
  }();
  return m.empty() ? std::string() : m.str();
}

double field(const std::string& entry, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(entry, m, std::regex("\"" + key + "\": ([-+0-9.eE]+)"))) return NAN;
  return std::stod(m[1]);
}
} // namespace

TEST_CASE("each bond reading gives sigma*, delta and k0 of face, edge and corner bonds") {
  // Independent arithmetic with the YSZ constants of thesis Table 4.2 written out: E 200 GPa,
  // gamma 1.4 J/m^2, lambda 0.52 nm; R = 58 nm, so a = 116 nm and A_B = a^2.
  const double E = 200e9, gamma = 1.4, lambda = 0.52e-9, a = 116e-9, A = a * a;
  const double b0[3] = {a, std::sqrt(2.0) * a, std::sqrt(3.0) * a};
  const char* names[3] = {"face", "edge", "corner"};
  struct Expected {
    double sigma, delta, k0;
  };
  auto expected = [&](const std::string& reading, int c) -> Expected {
    if (reading ==
        "delta_literal") { // delta given; sigma* from A_B 2 sigma* delta / pi = A_B gamma
      const double sigma = pi * gamma / (2 * lambda);
      return {sigma, lambda, A * sigma * pi / lambda};
    }
    const double L = reading == "atomic" ? lambda : b0[c];
    // eqs. 4.11, 4.12; Hooke over L (eq. 4.9)
    return {std::sqrt(gamma * E / (2 * L)), std::sqrt(pi * pi * gamma * L / (2 * E)), A * E / L};
  };
  // The rounded values of the model documentation (docs/model.md §3) for face bonds.
  const Expected pairFace = expected("pair_distance", 0), atomic = expected("atomic", 0),
                 literal = expected("delta_literal", 0);
  CHECK(pairFace.sigma == Approx(1.1e9).epsilon(0.01));
  CHECK(pairFace.delta == Approx(2.0e-9).epsilon(0.01));
  CHECK(pairFace.k0 == Approx(2.32e4).epsilon(0.01));
  CHECK(atomic.sigma == Approx(16.4e9).epsilon(0.003));
  CHECK(atomic.delta == Approx(0.134e-9).epsilon(0.003));
  CHECK(atomic.k0 == Approx(5.18e6).epsilon(0.003));
  CHECK(literal.sigma == Approx(4.23e9).epsilon(0.003));
  CHECK(literal.k0 == Approx(3.44e5).epsilon(0.003));

  for (const std::string reading : {"", "pair_distance", "atomic", "delta_literal"}) {
    const std::string effective = reading.empty() ? "pair_distance" : reading; // the default
    INFO("bond_force.lambda = " << (reading.empty() ? "(default)" : reading));
    // A dense 3 x 3 x 3 block: every bond class occurs.
    auto s =
        test::sceneFromIni("[lattice]\nsize = 348e-9 348e-9 348e-9\nradius = 58e-9\n"
                           "[engines]\nlist = bond_force rk4\n" +
                           (reading.empty() ? "" : "[bond_force]\nlambda = " + reading + "\n"));
    const auto* bf = s->find<BondForce>();
    std::map<std::string, std::string> summary;
    bf->reportSummary(*s, summary);
    CHECK(summary["bond_lambda"] == "\"" + effective + "\"");
    int seen[3] = {0, 0, 0};
    for (std::size_t k = 0; k < s->bonds.size(); ++k) {
      const int c = static_cast<int>(std::lround(std::pow(s->bonds.b0[k] / a, 2))) - 1;
      REQUIRE((c >= 0 && c < 3));
      const Expected e = expected(effective, c);
      const BondLaw& law = bf->law(k);
      if (seen[c]++) continue; // one bond per class is enough for the law; all are counted
      CHECK(law.aSigma / A == Approx(e.sigma).epsilon(1e-12));
      CHECK(law.delta == Approx(e.delta).epsilon(1e-12));
      CHECK(law.k0 == Approx(e.k0).epsilon(1e-12));
      // Full separation releases A_B gamma (eq. 4.10) under every reading.
      CHECK(law.ruptureEnergy() / (A * gamma) == Approx(1).epsilon(1e-12));
    }
    // 27 sites: 54 face, 72 edge, 32 corner bonds.
    CHECK(seen[0] == 54);
    CHECK(seen[1] == 72);
    CHECK(seen[2] == 32);
    for (int c = 0; c < 3; ++c) {
      const std::string entry = classEntry(summary["bond_classes"], names[c]);
      INFO("class " << names[c] << ": " << entry);
      REQUIRE(!entry.empty());
      const Expected e = expected(effective, c);
      CHECK(field(entry, "bonds") == seen[c]);
      CHECK(field(entry, "b0_m") == Approx(b0[c]).epsilon(1e-12));
      CHECK(field(entry, "sigma_star_Pa") == Approx(e.sigma).epsilon(1e-12));
      CHECK(field(entry, "delta_m") == Approx(e.delta).epsilon(1e-12));
      CHECK(field(entry, "k0_N_per_m") == Approx(e.k0).epsilon(1e-12));
    }
  }
}

TEST_CASE("the bond law's inlined sine matches std::sin on [0, pi]") {
  double worst = 0;
  for (int k = 0; k <= 100000; ++k) {
    const double x = pi * k / 100000;
    worst = std::max(worst, std::abs(sinZeroToPi(x) - std::sin(x)));
  }
  INFO("max abs difference " << worst);
  CHECK(worst < 4e-16);
  CHECK(sinZeroToPi(0) == 0.0);
}

TEST_CASE("the bond law is k0 u in compression, the sine in tension, 0 past delta at any stretch") {
  const BondLaw l = makeBondLaw(116e-9 * 116e-9, 200e9, 1.4, 116e-9);
  for (const double u : {-116e-9, -1e-12, -1e-300, 0.0}) CHECK(l.force(u) == l.k0 * u);
  for (const double q : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const double u = q * l.delta;
    CHECK(l.force(u) == l.aSigma * sinZeroToPi(pi / l.delta * u));
  }
  // The sine is evaluated unclamped; far past delta (a site without a body: 1e100) it overflows
  // to inf or NaN, which the select drops.
  for (const double u : {std::nextafter(l.delta, 1.0), 2 * l.delta, 1e-3, 1e100, 1e300})
    CHECK(std::bit_cast<std::uint64_t>(l.force(u)) == 0u); // +0
}

TEST_CASE("bond force at u = delta/2 is A_B sigma*, zero past delta and after rupture") {
  auto s = pair(0, 1e-15);
  const auto* bf = s->find<BondForce>();
  const BondLaw& law = bf->law(0);
  std::vector<Vec3> f;
  auto forceAt = [&](double u) {
    s->bodies.x[1] = Vec3(116e-9 + u, 0, 0);
    s->evaluateForces(State{s->bodies.x.data(), s->bodies.v.data(), 0}, f);
    return -f[1].x(); // attraction pulls body 1 back towards body 0
  };
  CHECK(forceAt(law.delta / 2) == Approx(law.aSigma).epsilon(1e-12));
  CHECK(forceAt(-1e-12) == Approx(-law.k0 * 1e-12).epsilon(1e-9)); // linear compression, repulsive
  CHECK(forceAt(1.01 * law.delta) == 0.0);                         // within a step: no repulsion
  s->step();                                                       // commit: the bond breaks
  REQUIRE(s->bonds.intact[0] == 0);
  REQUIRE(s->ruptures.size() == 1);
  CHECK(forceAt(law.delta / 2) == 0.0); // broken for good
}

TEST_CASE("a slow pull of one bond does the work A_B 2 sigma* delta / pi") {
  // Pull at constant speed through the whole law in ~4000 steps; the work done on body 1 against
  // the bond, W = integral F du, is summed by the trapezoidal rule from the engine's force.
  const double delta = pair(0, 1e-15)->find<BondForce>()->law(0).delta;
  const double v = 1.0, dt = 1.2 * delta / v / 4000;
  auto s = pair(v, dt);
  const BondLaw& law = s->find<BondForce>()->law(0);
  std::vector<Vec3> f;
  auto force = [&] {
    s->evaluateForces(State{s->bodies.x.data(), s->bodies.v.data(), s->time}, f);
    return -f[1].x();
  };
  double work = 0, prev = force();
  while (s->bonds.intact[0]) {
    s->step();
    const double now = force();
    work += 0.5 * (prev + now) * v * dt;
    prev = now;
  }
  const double expected = law.aSigma * 2 * law.delta / pi;
  INFO("work " << work << " J vs " << expected << " J");
  CHECK(work == Approx(expected).epsilon(0.005));
}
