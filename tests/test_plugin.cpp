// Plugin loading (core/Registry) and the gravity example plugin (plugins/gravity).
// SPALL_GRAVITY_PLUGIN is the absolute path of libspall_gravity.so (tests/plugin_tests.cmake).
#include "core/Config.hpp"
#include "core/Error.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <string>

namespace {

// A registry with the built-ins and the gravity plugin (each test builds its own).
spall::Registry withGravity() {
  spall::Registry r = spall::Registry::builtins();
  r.loadPlugin(SPALL_GRAVITY_PLUGIN);
  return r;
}

// The message of the ConfigError thrown by f ("" and a failed check if none is thrown).
std::string configErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const spall::ConfigError& e) {
    return e.what();
  }
  FAIL("no ConfigError thrown");
  return "";
}

// Adds engines "gravity velocity_verlet" (parameters from c) to s and sets it up.
void addEngines(spall::Scene& s, const spall::Registry& r, spall::Config& c) {
  for (const char* name : {"gravity", "velocity_verlet"}) {
    spall::Params p(c, name);
    s.addEngine(r.create(name, p));
  }
  c.checkAllUsed();
  s.setup();
}

double externalWork(const spall::Scene& s) {
  const auto l = s.energy();
  const auto it = l.externalWork.find("gravity");
  REQUIRE(it != l.externalWork.end());
  return it->second;
}

// A body of the default group `name` (particle, indenter or projectile).
spall::BodySpec body(const std::string& name, const spall::Vec3& x,
                     const spall::Vec3& v = spall::Vec3::Zero()) {
  spall::BodySpec b;
  b.x = x;
  b.v = v;
  b.mass = 2.5;
  b.radius = 0.1;
  b.group = *spall::BodyGroups().find(name);
  return b;
}

} // namespace

TEST_CASE("loading the gravity plugin registers the engine", "[plugin]") {
  spall::Registry r = spall::Registry::builtins();
  CHECK_FALSE(r.has("gravity"));
  r.loadPlugin(SPALL_GRAVITY_PLUGIN);
  CHECK(r.has("gravity"));
  CHECK(r.has("velocity_verlet")); // built-ins still there
  CHECK_THAT(r.summary("gravity"), Catch::Matchers::Contains("body force"));
  spall::Config c;
  spall::Params p(c, "gravity");
  const auto e = r.create("gravity", p);
  CHECK(e->label() == "gravity");
  CHECK(dynamic_cast<spall::ForceEngine*>(e.get()) != nullptr);
}

TEST_CASE("gravity: a free particle falls z0 - g t^2 / 2 and kinetic = external work",
          "[plugin][physics]") {
  const spall::Registry r = withGravity();
  spall::Scene s;
  const double z0 = 10.0, g = 9.81, dt = 1e-4;
  const int steps = 2000; // t = 0.2 s
  s.bodies.add(body("particle", spall::Vec3(1, 2, z0)));
  // Not in gravity.groups: must not move.
  s.bodies.add(body("indenter", spall::Vec3(5, 5, 5)));
  auto c = spall::Config::fromString("[gravity]\ngroups = particle projectile\n"
                                     "[velocity_verlet]\ndt = 1e-4\n",
                                     "test");
  addEngines(s, r, c);
  REQUIRE(s.dt == dt);
  for (int n = 0; n < steps; ++n) s.step();

  const double t = steps * dt;
  const double drop = 0.5 * g * t * t;
  const auto& x = s.bodies.x[0];
  const double relErr = std::abs((z0 - x.z()) - drop) / drop;
  INFO("fall " << z0 - x.z() << " m, expected " << drop << " m, relative error " << relErr);
  CHECK(relErr < 1e-9);
  CHECK(std::abs(s.bodies.v[0].z() + g * t) < 1e-9 * g * t);
  CHECK(x.x() == 1.0);
  CHECK(x.y() == 2.0);
  CHECK(s.bodies.x[1] == spall::Vec3(5, 5, 5));
  CHECK(s.bodies.v[1] == spall::Vec3::Zero());

  // Energy: velocity Verlet weights the power at the half-step velocity, so the work equals
  // m g drop, and kinetic - external work = 0 up to rounding.
  const double kinetic = s.kineticEnergy();
  const double work = externalWork(s);
  INFO("kinetic " << kinetic << " J, external work " << work << " J");
  CHECK(std::abs(kinetic - 0.5 * 2.5 * g * g * t * t) < 1e-9 * kinetic);
  CHECK(std::abs(kinetic - work) < 1e-9 * kinetic);
}

TEST_CASE("gravity: a custom g, blocked components do no work", "[plugin][physics]") {
  const spall::Registry r = withGravity();
  spall::Scene s;
  auto b = body("projectile", spall::Vec3::Zero(), spall::Vec3(0, 0, 3));
  b.blocked = spall::kBlockZ; // moves at a prescribed 3 m/s along z, free in x, y
  s.bodies.add(b);
  auto c =
      spall::Config::fromString("[gravity]\ng = 1 0 -9.81\n[velocity_verlet]\ndt = 1e-3\n", "test");
  addEngines(s, r, c);
  for (int n = 0; n < 100; ++n) s.step();
  const double t = 0.1;
  CHECK(std::abs(s.bodies.x[0].x() - 0.5 * t * t) < 1e-12);
  CHECK(std::abs(s.bodies.x[0].z() - 3 * t) < 1e-12);
  CHECK(std::abs(s.kineticEnergy() - externalWork(s) - 0.5 * 2.5 * 9.0) < 1e-9);
}

TEST_CASE("gravity: external work is independent of the thread count", "[plugin][parallel]") {
  const spall::Registry r = withGravity();
  auto run = [&](int threads) {
    spall::ThreadLimit limit(threads);
    spall::Scene s;
    for (int k = 0; k < 20000; ++k) // enough bodies for several reduction blocks
      s.bodies.add(body("particle", spall::Vec3(k, 0, 0),
                        spall::Vec3(std::sin(k), std::cos(0.7 * k), std::sin(1.3 * k))));
    auto c = spall::Config::fromString("[velocity_verlet]\ndt = 1e-3\n", "test");
    addEngines(s, r, c);
    for (int n = 0; n < 10; ++n) s.step();
    return externalWork(s);
  };
  const double w1 = run(1), w2 = run(2), w4 = run(4);
  CHECK(w1 == w2); // bitwise
  CHECK(w1 == w4);
}

TEST_CASE("an unknown engine name is a ConfigError", "[plugin][errors]") {
  spall::Registry r = spall::Registry::builtins();
  spall::Config c;
  spall::Params p(c, "gravity");
  const auto msg = configErrorOf([&] { r.create("gravity", p); }); // plugin not loaded
  CHECK_THAT(msg, Catch::Matchers::Contains("unknown engine 'gravity'"));
  CHECK_THAT(msg, Catch::Matchers::Contains("--plugin"));
}

TEST_CASE("a missing plugin library is a ConfigError", "[plugin][errors]") {
  spall::Registry r;
  const auto msg = configErrorOf([&] { r.loadPlugin("/nonexistent/libspall_nothing.so"); });
  CHECK_THAT(msg, Catch::Matchers::Contains("cannot load plugin"));
  CHECK_THAT(msg, Catch::Matchers::Contains("/nonexistent/libspall_nothing.so"));
}

TEST_CASE("a library without the entry point is a ConfigError", "[plugin][errors]") {
  spall::Registry r;
  const auto msg = configErrorOf([&] { r.loadPlugin("/lib/x86_64-linux-gnu/libm.so.6"); });
  CHECK_THAT(msg, Catch::Matchers::Contains("spall_register_engines"));
}
