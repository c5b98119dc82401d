// Impact engines (docs/model.md §7-8): fragment detection over intact bonds, and the impact
// recorder's contact force against the projectile's momentum balance.
#include "TestScene.hpp"
#include "core/Microstructure.hpp"
#include "engines/HertzLaw.hpp"
#include "engines/ImpactRecorder.hpp"
#include "engines/SpallDetector.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace spall;

namespace {
constexpr int kN = 6;       // 6 x 6 x 6 dense lattice
constexpr double kA = 1e-7; // lattice spacing [m]

// A dense bonded cube with its bottom layer fixed (the anchored assembly).
Scene block() {
  Scene s;
  LatticeSpec spec;
  spec.size = Vec3::Constant(kN * kA);
  spec.radius = kA / 2;
  buildLattice(s, spec);
  for (std::size_t k = 0; k < s.bodies.size(); ++k)
    if (s.bodies.x[k].z() < kA) s.bodies.blocked[k] = kBlockAll;
  return s;
}

// Breaks every bond that crosses the horizontal plane z = zCut.
void cutPlane(Scene& s, double zCut) {
  for (std::size_t e = 0; e < s.bonds.size(); ++e)
    if ((s.bodies.x[s.bonds.i[e]].z() < zCut) != (s.bodies.x[s.bonds.j[e]].z() < zCut))
      s.bonds.intact[e] = 0;
}

// Breaks every bond of body k except the one to `keep` (-1: none).
void isolate(Scene& s, Index k, Index keep = -1) {
  for (std::size_t e = 0; e < s.bonds.size(); ++e) {
    const Index i = s.bonds.i[e], j = s.bonds.j[e];
    if ((i == k || j == k) && i != keep && j != keep) s.bonds.intact[e] = 0;
  }
}

Index bodyAt(const Scene& s, int ix, int iy, int iz) {
  const Vec3 c = kA * Vec3(ix + 0.5, iy + 0.5, iz + 0.5);
  for (std::size_t k = 0; k < s.bodies.size(); ++k)
    if ((s.bodies.x[k] - c).norm() < 1e-3 * kA) return static_cast<Index>(k);
  return -1;
}
} // namespace

TEST_CASE("an intact anchored block has no fragments") {
  const Scene s = block();
  const FragmentReport r = findFragments(s);
  CHECK(r.components == 1);
  CHECK(r.fragments.empty());
  CHECK(r.freeParticles == 0);
  CHECK(r.detachedParticles == 0);
}

TEST_CASE("a block cut by a horizontal plane has one fragment: the part above the cut") {
  Scene s = block();
  for (std::size_t k = 0; k < s.bodies.size(); ++k)
    if (s.bodies.x[k].z() > 3 * kA) s.bodies.v[k] = Vec3(1, -2, 3);
  cutPlane(s, 3 * kA);
  const FragmentReport r = findFragments(s);
  CHECK(r.components == 2);
  REQUIRE(r.fragments.size() == 1);
  const Fragment& f = r.fragments[0];
  const double m = s.bodies.m[0];
  CHECK(f.size == kN * kN * 3);
  CHECK(f.mass == Approx(kN * kN * 3 * m).epsilon(1e-12));
  // Layers iz = 3, 4, 5: centre of mass at the middle of the top half.
  CHECK((f.centre - Vec3(kN * kA / 2, kN * kA / 2, 4.5 * kA)).norm() < 1e-9 * kA);
  CHECK((f.velocity - Vec3(1, -2, 3)).norm() < 1e-12);
  // Bodies are stored z-major, so the top part's smallest index is the first of layer 3.
  CHECK(f.label == bodyAt(s, 0, 0, 3));
  CHECK(r.freeParticles == 0);
  CHECK(r.detachedParticles == f.size);
}

TEST_CASE("cutting a single bond leaves the block connected") {
  Scene s = block();
  s.bonds.intact[s.bonds.size() / 2] = 0;
  const FragmentReport r = findFragments(s);
  CHECK(r.components == 1);
  CHECK(r.fragments.empty());
}

TEST_CASE("single particles and clusters below min_size are reported apart from fragments") {
  Scene s = block();
  isolate(s, bodyAt(s, 2, 2, 5));
  const Index a = bodyAt(s, 4, 4, 5), b = bodyAt(s, 5, 4, 5);
  isolate(s, a, b);
  isolate(s, b, a);
  const FragmentReport two = findFragments(s, 2);
  CHECK(two.freeParticles == 1);
  REQUIRE(two.fragments.size() == 1);
  CHECK(two.fragments[0].size == 2);
  CHECK(two.fragments[0].label == std::min(a, b));
  CHECK(two.detachedParticles == 3);
  const FragmentReport three = findFragments(s, 3);
  CHECK(three.fragments.empty());
  CHECK(three.freeParticles == 1);
  CHECK(three.smallClusters == 1);
  CHECK(three.smallClusterParticles == 2);
  CHECK(three.detachedParticles == 3);
}

TEST_CASE("fragment labels and order do not depend on the order of the bonds") {
  Scene s = block();
  Rng rng(7);
  for (auto& on : s.bonds.intact) on = rng.uniform() < 0.05; // shatter: many components
  // The same bonds, stored in reverse order.
  Scene rev = block();
  const std::size_t n = s.bonds.size();
  for (std::size_t e = 0; e < n; ++e) {
    rev.bonds.i[e] = s.bonds.i[n - 1 - e];
    rev.bonds.j[e] = s.bonds.j[n - 1 - e];
    rev.bonds.intact[e] = s.bonds.intact[n - 1 - e];
  }
  const FragmentReport a = findFragments(s), b = findFragments(rev);
  INFO("fragments " << a.fragments.size() << ", free " << a.freeParticles);
  REQUIRE(a.fragments.size() > 3);
  REQUIRE(a.fragments.size() == b.fragments.size());
  CHECK(a.freeParticles == b.freeParticles);
  CHECK(a.components == b.components);
  for (std::size_t k = 0; k < a.fragments.size(); ++k) {
    CHECK(a.fragments[k].label == b.fragments[k].label);
    CHECK(a.fragments[k].size == b.fragments[k].size);
    CHECK(a.fragments[k].mass == b.fragments[k].mass); // summed in body order: same bits
    if (k > 0) {
      const Fragment &p = a.fragments[k - 1], &q = a.fragments[k];
      CHECK((p.size > q.size || (p.size == q.size && p.label < q.label)));
    }
  }
}

namespace {
// A small sample hit head-on at 100 m/s by an undamped steel sphere (docs/model.md §5, §8).
std::string impactScene(const std::string& integrator) {
  return R"(
[material.1]
E = 200e9
nu = 0.3
rho = 8000
[lattice]
size = 0.928e-6 0.928e-6 0.58e-6
radius = 58e-9
porosity = 0.1
[sphere.projectile]
group = projectile
material = 1
radius = 0.15e-6
position = 0.464e-6 0.464e-6 2e-6
velocity = 0 0 -100
touch = true
gap = 1e-9
[engines]
list = boundary_conditions collider bond_force hertz_law local_damper )" +
         integrator + R"( impact_recorder
[boundary_conditions]
fix = sides
[local_damper]
groups = particle
[impact_recorder]
interval = 1000000
)";
}

struct Balance {
  Vec3 momentumChange, impulse; // [N s]
  double trapezoidError = 0;    // estimated error of the trapezoid rule [N s]
  double roundOff = 0;          // [N s]
  double p0 = 0;                // initial momentum [N s]
  double maxForce = 0, recordedMaxForce = 0;
  std::string outcome;
  bool contactOver = false;
};

// Steps through the whole contact, integrating the committed-state contact force
// (Scene::contactForceOn, what impact.csv records) with the trapezoid rule.
Balance balance(const std::string& integrator) {
  auto s = test::sceneFromIni(impactScene(integrator), false);
  s->outputDir =
      test::freshDir("impact_" + integrator).string(); // impact.csv; own dir for ctest -j
  s->setup();
  const auto* rec = s->find<ImpactRecorder>();
  const Index p = rec->projectile();
  const double m = s->bodies.m[p], h = s->dt;
  const Vec3 v0 = s->bodies.v[p];
  Balance out;
  Vec3 fPrev = s->contactForceOn(p), fPrev2 = fPrev;
  out.impulse.setZero();
  out.maxForce = fPrev.norm();
  bool touched = false;
  int steps = 0;
  for (; steps < 20000; ++steps) {
    s->step();
    const Vec3 f = s->contactForceOn(p);
    out.impulse += 0.5 * h * (fPrev + f);
    // Trapezoid error on one step: h^3/12 |F''|, with F'' from second differences.
    if (steps > 0) out.trapezoidError += h / 12 * (f - 2 * fPrev + fPrev2).norm();
    fPrev2 = fPrev, fPrev = f;
    out.maxForce = std::max(out.maxForce, f.norm());
    touched |= f.squaredNorm() > 0;
    if (touched && f.squaredNorm() == 0) { // contact over: the projectile flies free
      out.contactOver = true;
      break;
    }
  }
  s->finish();
  out.momentumChange = m * (s->bodies.v[p] - v0);
  out.p0 = m * v0.norm();
  // Each step rounds the velocity and the impulse sum once or twice (relative eps); both stay
  // below 2 p0 in size.
  out.roundOff = 8.0 * (steps + 1) * std::numeric_limits<double>::epsilon() * out.p0;
  out.recordedMaxForce = rec->result().maxForce;
  out.outcome = rec->result().outcome;
  return out;
}

void checkHit(const Balance& b) {
  INFO("p0 " << b.p0 << " N s, dp " << b.momentumChange.transpose());
  REQUIRE(b.contactOver);
  CHECK(b.momentumChange.z() > 1.5 * b.p0); // a rebound: the momentum nearly reverses
  CHECK(b.outcome == "rebound");
  CHECK(b.recordedMaxForce == b.maxForce); // the recorder tracks the peak every step
}
} // namespace

TEST_CASE("velocity Verlet: the projectile's momentum change equals the contact impulse") {
  // Verlet's update v += h/2 (F_n + F_n+1) / m is the trapezoid rule on the committed-state
  // forces, and the undamped projectile feels only contact: equal up to round-off.
  const Balance b = balance("velocity_verlet");
  checkHit(b);
  INFO("difference " << (b.momentumChange - b.impulse).norm() << " N s, round-off bound "
                     << b.roundOff);
  CHECK((b.momentumChange - b.impulse).norm() <= b.roundOff);
}

TEST_CASE("RK4: the projectile's momentum change equals the contact impulse") {
  // RK4 integrates the force along the step to fourth order (error O(h^5) per step); the
  // trapezoid rule on the committed states errs by h^3/12 |F''| per step. So the two agree
  // within the trapezoid's error estimate (factor 2 for F'' varying within a step).
  const Balance b = balance("rk4");
  checkHit(b);
  const double diff = (b.momentumChange - b.impulse).norm();
  INFO("difference " << diff << " N s, trapezoid error estimate " << b.trapezoidError << ", p0 "
                     << b.p0);
  CHECK(diff <= 2 * b.trapezoidError + b.roundOff);
  CHECK(b.trapezoidError < 1e-3 * b.p0); // the bound is a tight check, not a loose one
}
