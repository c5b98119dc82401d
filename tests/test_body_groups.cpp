// Body groups as named tags declared in [groups] (core/BodyGroups.hpp): engines select bodies by
// name, the names are checked against the declaration, and renaming them changes no result.
#include "TestScene.hpp"
#include <catch2/catch.hpp>
#include <fstream>
#include <memory>

using namespace spall;
using Catch::Matchers::Contains;

namespace {
// A small indentation: fixed sides and bottom, damped, force-controlled.
const char* kIndentation = R"(
[lattice]
size = 464e-9 464e-9 348e-9
radius = 58e-9
porosity = 0.1
[material.1]
E = 345e9
nu = 0.29
rho = 3980
[sphere.indenter]
material = 1
radius = 300e-9
position = 232e-9 232e-9 2e-6
touch = true
blocked = x y
[engines]
list = boundary_conditions collider bond_force hertz_law indenter_load local_damper rk4
[indenter_load]
p_max = 1e-4
ramp_time = 1e-10
hold_time = 0
increments = 1
)";

// Every group name of kIndentation replaced: particles `sample`, the indenter `tool`; unused
// groups declared first, so no id equals the default's.
std::string renamed(const std::string& sample, const std::string& tool) {
  return "[groups]\nparticles = spare " + sample + "\ntools = other " + tool +
         "\n[lattice]\ngroup = " + sample + "\n[sphere.indenter]\ngroup = " + tool +
         "\n[local_damper]\ngroups = " + sample + " " + tool +
         "\n[boundary_conditions]\ngroups = " + sample + "\n[indenter_load]\nindenter = " + tool +
         "\n";
}

// The scene of scene-file texts merged in order (later keys win, as a scene file and a preset).
std::unique_ptr<Scene> layered(const std::vector<std::string>& texts) {
  Config c;
  for (std::size_t k = 0; k < texts.size(); ++k)
    c.merge(Config::fromString(texts[k], "text" + std::to_string(k)));
  auto s = std::make_unique<Scene>();
  s->outputDir = test::freshDir("groups").string();
  buildScene(c, *s, 1, Registry::global());
  s->setup();
  return s;
}

std::string errorOf(const std::vector<std::string>& texts) {
  try {
    layered(texts);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST_CASE("renamed body groups give bit-identical results") {
  auto a = layered({kIndentation});
  auto b = layered({kIndentation, renamed("grain", "tip")});
  REQUIRE(b->bodies.groups.names() == std::vector<std::string>{"spare", "grain", "other", "tip"});
  REQUIRE(a->bodies.size() == b->bodies.size());
  for (int k = 0; k < 300; ++k) a->step(), b->step();
  const Index tool = static_cast<Index>(a->bodies.size() - 1);
  CHECK(a->contactForceOn(tool) != Vec3::Zero()); // the tool is pressing
  CHECK(a->bodies.x == b->bodies.x);
  CHECK(a->bodies.v == b->bodies.v);
  CHECK(a->bodies.blocked == b->bodies.blocked);
  CHECK(a->energy().dissipated.at("damping") == b->energy().dissipated.at("damping"));
  // The tool group is binned and placed as a tool; the grains are the sample.
  CHECK(b->bodies.isTool(tool));
  CHECK_FALSE(b->bodies.isTool(0));
}

TEST_CASE("a group name that is not declared is one error line listing the declared ones") {
  CHECK(errorOf({kIndentation, "[local_damper]\ngroups = particle tool\n"}) ==
        "text1:2: local_damper.groups: unknown body group 'tool' (declared: particle, indenter, "
        "projectile; declare more in [groups])");
  CHECK_THAT(errorOf({kIndentation, "[boundary_conditions]\ngroups = grain\n"}),
             Contains("boundary_conditions.groups: unknown body group 'grain'"));
  CHECK_THAT(errorOf({kIndentation, "[indenter_load]\nindenter = tip\n"}),
             Contains("indenter_load.indenter: unknown body group 'tip'"));
  CHECK_THAT(errorOf({kIndentation, "[lattice]\ngroup = grain\n"}),
             Contains("lattice.group: unknown body group 'grain'"));
  // Declared, so the key is accepted; but no body has it.
  CHECK_THAT(errorOf({kIndentation, "[groups]\ntools = indenter tip\n[indenter_load]\nindenter = "
                                    "tip\n"}),
             Contains("indenter_load: the scene has no body of group tip"));
  CHECK_THAT(errorOf({kIndentation, "[groups]\nparticles = particle indenter\n"}),
             Contains("groups.particles: body group 'indenter' is declared twice"));
  CHECK_THAT(errorOf({kIndentation, "[groups]\ntools = all\n"}),
             Contains("groups.tools: 'all' is not a body group name"));
  CHECK_THAT(errorOf({kIndentation, "[groups]\nparticles = grain grain\ntools = tip\n"}),
             Contains("groups.particles: body group 'grain' is declared twice"));
}

TEST_CASE("a particles CSV may carry a group column of declared names") {
  const auto dir = test::freshDir("csv_groups");
  const auto write = [&](const std::string& name, const std::string& rows) {
    std::ofstream((dir / name).string()) << "x,y,z,vx,vy,vz,radius,material,fixed,group\n" << rows;
    return (dir / name).string();
  };
  const std::string good = write("good.csv", "0,0,0,0,0,0,1e-7,0,0,coating\n"
                                             "3e-7,0,0,0,0,0,1e-7,0,0,substrate\n");
  const std::string scene = "[groups]\nparticles = coating substrate\n[engines]\nlist = rk4\n"
                            "[rk4]\ndt = 1e-12\n[particles_csv]\ngroup = coating\nfile = ";
  auto s = layered({scene + good + "\n"});
  CHECK(s->bodies.groups.name(s->bodies.group[0]) == "coating");
  CHECK(s->bodies.groups.name(s->bodies.group[1]) == "substrate");
  const std::string bad = write("bad.csv", "0,0,0,0,0,0,1e-7,0,0,coating\n"
                                           "3e-7,0,0,0,0,0,1e-7,0,0,substrat\n");
  CHECK(errorOf({scene + bad + "\n"}) ==
        bad + ":3: column 'group': unknown body group 'substrat' (declared: coating, substrate, "
              "indenter, projectile; declare more in [groups])");
}
