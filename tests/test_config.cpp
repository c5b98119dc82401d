// Configuration errors name the key and its origin in one line (DESIGN.md, "Errors").
#include "TestScene.hpp"
#include "core/Config.hpp"
#include "core/Error.hpp"
#include "engines/Integrator.hpp"
#include <catch2/catch.hpp>

using namespace spall;
using Catch::Matchers::Contains;

namespace {
std::string errorOf(const std::string& ini) {
  try {
    test::sceneFromIni(ini);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
const char* kBase = R"(
[lattice]
size = 464e-9 464e-9 464e-9
radius = 58e-9
[engines]
list = collider bond_force hertz_law rk4
)";
} // namespace

TEST_CASE("typed getters parse and check values") {
  Config c = Config::fromString("[a]\nx = 2.5\nn = 3\nflag = yes\nv = 1 2 3\nw = a, b c\n", "t");
  CHECK(c.real("a.x", 0, Range::positive(), "") == 2.5);
  CHECK(c.integer("a.n", 0, Range::any(), "") == 3);
  CHECK(c.boolean("a.flag", false, ""));
  CHECK(c.vec3("a.v", Vec3::Zero(), "") == Vec3(1, 2, 3));
  CHECK(c.words("a.w", "", "") == std::vector<std::string>{"a", "b", "c"});
  CHECK(c.real("a.missing", 7, Range::any(), "") == 7);
  CHECK_NOTHROW(c.checkAllUsed());
  CHECK(c.effective().at("a.missing") == "7");
}

TEST_CASE("an unknown key is an error naming file and line") {
  const auto msg = errorOf(std::string(kBase) + "[bond_force]\nlamda = atomic\n");
  CHECK_THAT(msg, Contains("unknown key 'bond_force.lamda'") && Contains("test:8"));
}

TEST_CASE("a wrong type is an error") {
  CHECK_THAT(errorOf(std::string(kBase) + "[collider]\nskin = wide\n"),
             Contains("collider.skin") && Contains("not a number"));
  CHECK_THAT(errorOf(std::string(kBase) + "[bond_force]\nlambda = long\n"),
             Contains("not one of: pair_distance, atomic, delta_literal"));
}

TEST_CASE("an out-of-range value is an error") {
  CHECK_THAT(errorOf(std::string(kBase) + "[lattice]\nporosity = 1.2\n"),
             Contains("lattice.porosity") && Contains("out of range"));
  CHECK_THAT(errorOf(std::string(kBase) + "[lattice]\nradius = -1\n"), Contains("out of range"));
}

TEST_CASE("a missing file is an error") {
  CHECK_THROWS_WITH(Config::fromFile("/nonexistent/scene.ini"), Contains("cannot read scene file"));
}

TEST_CASE("an unknown engine is an error listing the known ones") {
  CHECK_THAT(errorOf("[sphere.a]\nradius = 1e-7\n[engines]\nlist = warp_drive rk4\n"),
             Contains("unknown engine 'warp_drive'") && Contains("bond_force"));
}

TEST_CASE("a time step above the critical estimate is refused with the estimate") {
  auto s = test::sceneFromIni(kBase);
  const double crit = s->find<Integrator>()->criticalStep();
  REQUIRE(s->dt == Approx(0.5 * crit)); // dt = auto: half the estimate
  const auto msg =
      errorOf(std::string(kBase) + "[rk4]\ndt = " + std::to_string(2 * crit * 1e12) + "e-12\n");
  CHECK_THAT(msg, Contains("above the critical time step estimate"));
  CHECK_NOTHROW(test::sceneFromIni(std::string(kBase) + "[rk4]\ndt = " +
                                   std::to_string(2 * crit * 1e12) + "e-12\nforce_dt = true\n"));
}
