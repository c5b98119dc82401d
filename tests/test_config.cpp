// Configuration errors name the key and its origin in one line.
#include "BuiltinEngineNames.hpp"
#include "TestScene.hpp"
#include "core/Config.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "engines/Integrator.hpp"
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>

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
  const std::string box = "[engines]\nlist = rk4\n[lattice]\nsize = 464e-9 464e-9 464e-9\n";
  CHECK_THAT(errorOf(box + "radius = 58e-9\nporosity = 1.2\n"),
             Contains("lattice.porosity") && Contains("out of range"));
  CHECK_THAT(errorOf(box + "radius = -1\n"), Contains("out of range"));
}

TEST_CASE("a missing file is an error") {
  CHECK_THROWS_WITH(Config::fromFile("/nonexistent/scene.ini"), Contains("cannot read scene file"));
}

TEST_CASE("an unknown engine is an error listing the known ones") {
  CHECK_THAT(errorOf("[sphere.a]\nradius = 1e-7\n[engines]\nlist = warp_drive rk4\n"),
             Contains("unknown engine 'warp_drive'") && Contains("bond_force"));
}

TEST_CASE("every built-in engine of libspall is registered by its own line") {
  // The names of the SPALL_REGISTER_ENGINE lines in engines/*.cpp (BuiltinEngineNames.hpp is
  // generated from them): a registration lost at link time (an object left out of the library, a
  // new file without its line in engines/CMakeLists.txt) fails here.
  const std::vector<std::string> lines{SPALL_BUILTIN_ENGINE_NAMES};
  REQUIRE(std::count(lines.begin(), lines.end(), "bond_force") == 1); // the scan finds them
  CHECK(Registry::builtins().names() == lines);
}

TEST_CASE("a retired engine name says what replaces it") {
  CHECK_THAT(errorOf("[sphere.a]\nradius = 1e-7\n[engines]\nlist = indenter_controller rk4\n"),
             Contains("engine 'indenter_controller' was split by job") &&
                 Contains("indenter_depth") && Contains("max_hold_time"));
  CHECK_FALSE(Registry::builtins().has("indenter_controller"));
  // Its keys without it listed (an old --set): the same hint, not "unknown key".
  CHECK_THAT(errorOf(std::string(kBase) + "[indenter_controller]\nhold_time = 1\n"),
             Contains("indenter_controller.hold_time: engine 'indenter_controller' was split"));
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

TEST_CASE("duplicate keys and sections in one file are errors naming both lines") {
  CHECK_THAT(errorOf(std::string(kBase) + "[lattice]\nporosity = 0.1\n"),
             Contains("duplicate section [lattice]") && Contains("first at test:2"));
  CHECK_THAT(errorOf("[sphere.a]\nradius = 1e-7\nradius = 2e-7\n[engines]\nlist = rk4\n"),
             Contains("test:3: duplicate key 'sphere.a.radius'"));
  // A later layer (preset, --set) overriding a key is not a duplicate.
  Config c = Config::fromString("[a]\nx = 1\n", "file");
  c.set("a.x=2");
  CHECK(c.real("a.x", 0, Range::any(), "") == 2);
}

TEST_CASE("unknown keys are reported before any body is built") {
  // The misspelt section would otherwise surface as the lattice's own error (radius too big).
  CHECK_THAT(errorOf(std::string(kBase) + "[latice]\nradius = 1e-8\n"),
             Contains("unknown key 'latice.radius'"));
}

TEST_CASE("cross-key rules: radius vs box, tool vs box, zero direction") {
  CHECK_THAT(errorOf("[lattice]\nsize = 464e-9 464e-9 464e-9\nradius = 1e-6\n[engines]\n"
                     "list = rk4\n"),
             Contains("lattice.radius") && Contains("larger than the smallest box side"));
  CHECK_THAT(errorOf(std::string(kBase) + "[sphere.tip]\nradius = 5e-7\n"),
             Contains("sphere.tip.radius") && Contains("larger than the [lattice] box"));
  CHECK_THAT(errorOf(std::string(kBase) + "[sphere.tip]\nradius = 1e-7\ndirection = 0 0 0\n"),
             Contains("sphere.tip.direction") && Contains("non-zero"));
}

TEST_CASE("an engine listed twice is an error unless each copy has its own label") {
  const std::string base = "[sphere.a]\nradius = 1e-7\n[engines]\n";
  CHECK_THAT(errorOf(base + "list = hertz_law hertz_law rk4\n"),
             Contains("'hertz_law' is listed twice"));
  CHECK_THAT(errorOf(base + "list = hertz_law:a hertz_law:a rk4\n"),
             Contains("'a' is listed twice"));
  CHECK(errorOf(base + "list = collider hertz_law:a hertz_law:b rk4\n[rk4]\ndt = 1e-12\n") == "");
}

TEST_CASE("a recorder directory must stay inside the run directory") {
  const std::string base =
      "[sphere.a]\nradius = 1e-7\n[engines]\nlist = rk4 vtk_recorder\n[rk4]\ndt = 1e-12\n";
  for (const char* dir : {"../x", "a/../../x", "/tmp/x", ".", "a/.."})
    CHECK_THAT(errorOf(base + "[vtk_recorder]\ndir = " + dir + "\n"),
               Contains("vtk_recorder.dir") && Contains("inside the run directory"));
  CHECK(errorOf(base + "[vtk_recorder]\ndir = frames/a\n") == "");
}

TEST_CASE("coincident spheres in a particles CSV are refused with both ids") {
  const auto dir = test::freshDir("coincident");
  const auto csv = (dir / "p.csv").string();
  std::ofstream(csv) << "x,y,z,vx,vy,vz,radius,material,fixed\n0,0,0,0,0,0,1e-7,0,0\n"
                        "3e-7,0,0,0,0,0,1e-7,0,0\n3e-7,0,4e-8,0,0,0,1e-7,0,0\n";
  const std::string ini =
      "[particles_csv]\nfile = " + csv + "\n[engines]\nlist = rk4\n[rk4]\ndt = 1e-12\n";
  CHECK_THAT(errorOf(ini), Contains("p.csv:4: sphere 2 and sphere 1 (line 3)") &&
                               Contains("closer than 0.5 times the smaller radius"));
  std::ofstream(csv) << "x,y,z,vx,vy,vz,radius,material,fixed\n0,0,0,0,0,0,1e-7,0,0\n"
                        "6e-8,0,0,0,0,0,1e-7,0,0\n";
  CHECK(errorOf(ini) == ""); // 0.6 radii apart: a deep overlap, but a normal exists
}

TEST_CASE("a particles CSV id column is kept as the body id and must be unique") {
  const auto dir = test::freshDir("csv_ids");
  const auto csv = (dir / "p.csv").string();
  const std::string ini = "[particles_csv]\nfile = " + csv +
                          "\n[sphere.tip]\nradius = 1e-7\nposition = 0 0 1e-6\n"
                          "[engines]\nlist = rk4\n[rk4]\ndt = 1e-12\n";
  std::ofstream(csv) << "id,x,y,z,vx,vy,vz,radius,material,fixed\n"
                        "17,0,0,0,0,0,0,1e-7,0,0\n3,3e-7,0,0,0,0,0,1e-7,0,0\n";
  {
    auto s = test::sceneFromIni(ini, false);
    REQUIRE(s->bodies.size() == 3);
    CHECK(s->bodies.id[0] == 17);
    CHECK(s->bodies.id[1] == 3);
    CHECK(s->bodies.id[2] == 18); // numbered on from the highest id, never reusing one
  }
  std::ofstream(csv) << "id,x,y,z,vx,vy,vz,radius,material,fixed\n"
                        "4,0,0,0,0,0,0,1e-7,0,0\n4,3e-7,0,0,0,0,0,1e-7,0,0\n";
  CHECK_THAT(errorOf(ini), Contains("p.csv:3: id 4 is already used on line 2"));
  std::ofstream(csv) << "id,x,y,z,vx,vy,vz,radius,material,fixed\n"
                        "-1,0,0,0,0,0,0,1e-7,0,0\n";
  CHECK_THAT(errorOf(ini), Contains("p.csv:2: bad value in column 'id'"));
}
