// Hertz head-on impact of two equal spheres without damping (docs/model.md §4), against the
// closed-form Hertz solution (Johnson, Contact Mechanics, §11.4):
//   duration  t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5)
//   max overlap d_m = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5),  F_max = 4/3 E* sqrt(R*) d_m^(3/2)
// with m* = m/2, R* = R/2, 1/E* = 2 (1 - nu^2)/E, v the approach speed.
#include "TestScene.hpp"
#include "engines/Collider.hpp"
#include "engines/HertzLaw.hpp"
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <set>
#include <unistd.h>

using namespace spall;

TEST_CASE("Hertz impact of two equal spheres matches the closed form") {
  const double R = 1e-6, v = 10.0, E = 200e9, nu = 0.3, rho = 8000;
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  const double mStar = m / 2, rStar = R / 2, eStar = E / (2 * (1 - nu * nu));
  const double tc = 2.868 * std::pow(mStar * mStar / (rStar * eStar * eStar * v), 0.2);
  const double dMax = std::pow(15 * mStar * v * v / (16 * eStar * std::sqrt(rStar)), 0.4);
  const double fMax = 4.0 / 3.0 * eStar * std::sqrt(rStar) * std::pow(dMax, 1.5);
  const double dt = tc / 4000;
  const std::string materials = "[material.0]\nE = " + std::to_string(E) +
                                "\nnu = " + std::to_string(nu) + "\nrho = " + std::to_string(rho) +
                                "\n";
  auto s =
      test::sceneFromIni(test::headOnPair(R, v, dt, "collider hertz_law rk4", materials), false);
  s->setup();
  const Bodies& b = s->bodies;
  auto overlap = [&] { return 2 * R - (b.x[1] - b.x[0]).norm(); };
  double tStart = -1, tEnd = -1, peak = 0, prev = overlap();
  for (int k = 0; k < 20000 && tEnd < 0; ++k) {
    const double t0 = s->time;
    s->step();
    const double now = overlap();
    peak = std::max(peak, s->contactForceOn(1).norm());
    // Contact start and end by linear interpolation of the overlap between steps.
    if (prev <= 0 && now > 0) tStart = t0 + dt * (-prev) / (now - prev);
    if (prev > 0 && now <= 0) tEnd = t0 + dt * prev / (prev - now);
    prev = now;
  }
  REQUIRE(tStart >= 0);
  REQUIRE(tEnd > tStart);
  const double duration = tEnd - tStart;
  const double rebound = (b.v[1] - b.v[0]).x();
  INFO("t_c " << duration << " vs " << tc << ", rebound " << rebound << ", F_max " << peak << " vs "
              << fMax);
  CHECK(duration == Approx(tc).epsilon(0.01)); // issue: within 1 %
  CHECK(rebound == Approx(v).epsilon(0.005));  // elastic: rebound speed = impact speed
  CHECK(peak == Approx(fMax).epsilon(0.001));  // 4000 steps per contact resolve the peak
}

TEST_CASE("Hertz per-pair constants follow the collider when the candidate pairs change") {
  // One pair before and one after a rebuild (same list size), of different radii and materials:
  // each force must match eq. 4.6 for its own pair, not the cached constants of the other.
  auto s = test::sceneFromIni(R"(
[material.0]
E = 200e9
nu = 0.25
[material.1]
E = 345e9
nu = 0.29
[sphere.a]
radius = 1e-6
position = 0 0 0
[sphere.b]
material = 1
radius = 0.5e-6
position = 1.49e-6 0 0
[sphere.c]
radius = 2e-6
position = -10e-6 0 0
[engines]
list = collider hertz_law rk4
)",
                              false);
  s->setup();
  auto* hertz = s->find<HertzLaw>();
  auto* collider = s->find<Collider>();
  Bodies& b = s->bodies;
  auto forceOnA = [&] {
    std::vector<Vec3> f(b.size(), Vec3::Zero());
    hertz->addForces(*s, State{b.x.data(), b.v.data(), s->time}, f.data());
    return f[0];
  };
  auto closedForm = [](double r1, double r2, double e1, double nu1, double e2, double nu2,
                       double overlap) {
    const double eStar = 1 / ((1 - nu1 * nu1) / e1 + (1 - nu2 * nu2) / e2);
    return 4.0 / 3.0 * eStar * std::sqrt(r1 * r2 / (r1 + r2)) * std::pow(overlap, 1.5);
  };
  REQUIRE(s->contacts.size() == 1);
  const Vec3 fab = forceOnA();
  CHECK(fab.x() == Approx(-closedForm(1e-6, 0.5e-6, 200e9, 0.25, 345e9, 0.29, 1e-8)));
  // b leaves, c comes into contact with a on the other side.
  b.x[1] = Vec3(30e-6, 0, 0);
  b.x[2] = Vec3(-2.98e-6, 0, 0);
  collider->rebuild(*s);
  REQUIRE(s->contacts.size() == 1);
  const Vec3 fac = forceOnA();
  CHECK(fac.x() == Approx(closedForm(1e-6, 2e-6, 200e9, 0.25, 200e9, 0.25, 2e-8)));
  hertz->step(*s); // the commit fills the scene's committed pair forces
  CHECK(fac.x() == Approx(s->contactForceOn(0).x()).epsilon(1e-12));
}

namespace {
// An indenter sphere (R 500 nm) pressed into particle a by d1, and particle b pressed into a from
// below by d2; everything blocked, so the overlaps are held exactly.
std::unique_ptr<Scene> heldContacts(double d1, double d2) {
  char ini[1024];
  std::snprintf(ini, sizeof ini, R"(
[sphere.a]
group = particle
radius = 58e-9
position = 0 0 0
blocked = all
[sphere.b]
group = particle
radius = 58e-9
position = 0 0 %.17g
blocked = all
[sphere.tool]
group = indenter
radius = 500e-9
position = 0 0 %.17g
blocked = all
[engines]
list = collider hertz_law rk4
[rk4]
dt = 1e-13
)",
                -(116e-9 - d2), 558e-9 - d1);
  return test::sceneFromIni(ini);
}

// What `finish` writes to stderr.
std::string stderrOfFinish(Scene& s) {
  const auto path = test::freshDir("stderr") / "err.txt";
  std::fflush(stderr);
  const int saved = ::dup(2);
  FILE* f = std::fopen(path.c_str(), "w");
  ::dup2(::fileno(f), 2);
  s.finish();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  std::fclose(f);
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
} // namespace

TEST_CASE(
    "the Hertz validity monitor reports the overlap / R* of held contacts and warns past 0.1") {
  // Independent values: R* = R1 R2 / (R1 + R2) for the tool pair, R / 2 for the equal particles.
  const double rTool = 500e-9 * 58e-9 / 558e-9, rPair = 29e-9;
  for (const double ratio : {0.05, 0.15}) {
    INFO("tool overlap / R* = " << ratio);
    const double d1 = ratio * rTool, d2 = 0.02 * rPair;
    auto s = heldContacts(d1, d2);
    for (int k = 0; k < 5; ++k) s->step();
    const HertzValidity& v = s->find<HertzLaw>()->validity();
    const OverlapPeak& tool = v.peak(ContactClass::ToolParticle);
    const OverlapPeak& pp = v.peak(ContactClass::ParticleParticle);
    CHECK(tool.ratio == Approx(ratio).epsilon(1e-9));
    CHECK(tool.overlap == Approx(d1).epsilon(1e-9));
    CHECK(tool.rStar == Approx(rTool).epsilon(1e-12));
    CHECK(v.current(ContactClass::ToolParticle) == Approx(ratio).epsilon(1e-9));
    CHECK(pp.ratio == Approx(0.02).epsilon(1e-6));
    CHECK(v.current(ContactClass::ParticleParticle) == Approx(0.02).epsilon(1e-6));
    // Held from the start: the peak is first seen at setup (step 0), at the contact point.
    CHECK(tool.step == 0);
    CHECK(std::set<std::int64_t>{tool.idI, tool.idJ} == std::set<std::int64_t>{0, 2});
    CHECK(std::set<std::int64_t>{pp.idI, pp.idJ} == std::set<std::int64_t>{0, 1});
    CHECK((tool.where - Vec3(0, 0, 58e-9 - d1 / 2)).norm() < 1e-15);
    CHECK((pp.where - Vec3(0, 0, -58e-9 + d2 / 2)).norm() < 1e-15);
    // Per body: a carries both contacts, b the particle pair, the tool its own.
    const auto per = HertzValidity::perBody(*s);
    CHECK(per[0] == Approx(ratio).epsilon(1e-9));
    CHECK(per[1] == Approx(0.02).epsilon(1e-6));
    CHECK(per[2] == Approx(ratio).epsilon(1e-9));
    std::map<std::string, std::string> summary;
    s->find<HertzLaw>()->reportSummary(*s, summary);
    const std::string err = stderrOfFinish(*s);
    INFO("stderr: " << err);
    if (ratio > 0.1) {
      CHECK(summary["hertz_validity"].find("\"exceeded\": true") != std::string::npos);
      CHECK(v.warning());
      CHECK(err.find("warning: Hertz contact past its validity") == 0);
      CHECK(err.find("tool_particle 0.15") != std::string::npos);
      CHECK(err.find("particle_particle") == std::string::npos); // 0.02: within the limit
      CHECK(std::count(err.begin(), err.end(), '\n') == 1);
    } else {
      CHECK(summary["hertz_validity"].find("\"exceeded\": false") != std::string::npos);
      CHECK_FALSE(v.warning());
      CHECK(err.empty());
    }
  }
}

TEST_CASE("the validity monitor finds the first largest overlap of each class, as a plain scan") {
  // A jittered lattice block (several 512-pair blocks and 8192-pair chunks) with an indenter in
  // contact; equal particle radii (the monitor's path without radius gathers) and one particle a
  // little larger (the general path).
  for (const bool equal : {true, false}) {
    INFO((equal ? "equal radii" : "one radius differs"));
    auto s = test::sceneFromIni(R"(
[lattice]
size = 2.32e-6 2.32e-6 1.16e-6
radius = 58e-9
[sphere.indenter]
group = indenter
radius = 300e-9
[engines]
list = collider hertz_law rk4
)",
                                false, 3);
    Bodies& b = s->bodies;
    Rng rng(5);
    for (auto& x : b.x)
      for (int k = 0; k < 3; ++k) x[k] += 3e-9 * (2 * rng.uniform() - 1);
    // The indenter 20 nm into the top particle nearest the block's centre line.
    Index tool = 0, top = 0;
    Vec3 lo = b.x[0], hi = b.x[0];
    for (Index n = 0; n < static_cast<Index>(b.size()); ++n)
      if (b.isTool(n))
        tool = n;
      else
        lo = lo.cwiseMin(b.x[n]), hi = hi.cwiseMax(b.x[n]);
    const Vec3 mid = (lo + hi) / 2;
    for (Index n = 0; n < static_cast<Index>(b.size()); ++n)
      if (!b.isTool(n) && b.x[n].z() > hi.z() - 30e-9 &&
          (b.x[n] - mid).head<2>().norm() < (b.x[top] - mid).head<2>().norm())
        top = n;
    b.x[tool] = b.x[top] + Vec3(0, 0, b.r[top] + b.r[tool] - 20e-9);
    if (!equal) b.r[b.size() / 2] *= 1.0001;
    s->setup();
    const Contacts& c = s->contacts;
    REQUIRE(c.size() > 8192);
    // The plain scan: d / R* of every pair in pair order, the first largest of each class.
    std::size_t best[2] = {0, 0};
    double largest[2] = {0, 0};
    for (std::size_t p = 0; p < c.size(); ++p) {
      const Index i = c.i[p], j = c.j[p];
      const double reach = b.r[i] + b.r[j], d = reach - (b.x[j] - b.x[i]).norm();
      const double ratio = d > 0 ? d * reach / (b.r[i] * b.r[j]) : 0.0;
      const int tool = b.isTool(i) || b.isTool(j);
      if (ratio > largest[tool]) largest[tool] = ratio, best[tool] = p;
    }
    REQUIRE(largest[0] > 0);
    REQUIRE(largest[1] > 0);
    const HertzValidity& v = s->find<HertzLaw>()->validity();
    for (const auto cls : {ContactClass::ParticleParticle, ContactClass::ToolParticle}) {
      const auto k = static_cast<std::size_t>(cls);
      CHECK(v.current(cls) == largest[k]);
      CHECK(v.peak(cls).ratio == largest[k]);
      CHECK(v.peak(cls).idI == b.id[c.i[best[k]]]);
      CHECK(v.peak(cls).idJ == b.id[c.j[best[k]]]);
    }
  }
}
