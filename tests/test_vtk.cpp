// VtkRecorder: frames, .pvd collections and array contents, read back with VtkReader.
#include "TestScene.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "engines/VtkReader.hpp"
#include "engines/VtkRecorder.hpp"
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <tbb/global_control.h>
#include <unistd.h>

using namespace spall;
namespace fs = std::filesystem;

namespace {

using test::freshDir;

// 2x2x2 cube of unit spacing. Ids descend with the array index so the writer has to sort.
// Bonds (0,1) [broken at step 3], (0,2), (1,3), (1,5), (2,3): body 0 has damage 1/2, body 1 has
// 1/3, body 2 has 0, body 7 has no bonds (damage 0). Body 6 is fixed.
void buildCube(Scene& s) {
  for (int k = 0; k < 8; ++k) {
    BodySpec b;
    b.x = Vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    b.v = Vec3(0.1 * k, 0, 0);
    b.mass = 1, b.radius = 0.5 + 0.01 * k, b.material = k % 2;
    b.blocked = k == 6 ? kBlockAll : kFreeDof;
    b.id = 100 - 10 * k;
    s.bodies.add(b);
  }
  for (auto [a, b] : {std::pair{0, 1}, {0, 2}, {1, 3}, {1, 5}, {2, 3}})
    s.bonds.add(a, b, (s.bodies.x[b] - s.bodies.x[a]).norm());
  s.bonds.intact[0] = 0;
  s.ruptures.push_back(3, 0.0, {0, Vec3::Zero(), RuptureCause::Tension});
}

// Index of the point with id `id` in a frame (points are sorted by id).
std::size_t pointOf(const VtkFrame& f, BodyId id) {
  const auto& ids = f.pointArrays.at("id");
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == static_cast<double>(id)) return k;
  FAIL("id " << id << " not in frame");
  return 0;
}

struct Run {
  std::vector<double> frameTimes;
  std::vector<std::int64_t> frameSteps;
};

// Runs `steps` steps of dt = 0.1 moving body 3 along x, recording frames as the recorder should.
Run simulate(Scene& s, VtkRecorder& rec, int steps, int interval) {
  Run run;
  s.dt = 0.1;
  rec.setup(s);
  run.frameTimes.push_back(s.time), run.frameSteps.push_back(s.stepIndex);
  for (int n = 0; n < steps; ++n) {
    s.bodies.x[3].x() += 0.05;
    s.bodies.f[3] = Vec3(1, 2, 3);
    ++s.stepIndex;
    s.time += s.dt;
    rec.step(s);
    if (s.stepIndex % interval == 0 || n + 1 == steps)
      run.frameTimes.push_back(s.time), run.frameSteps.push_back(s.stepIndex);
  }
  rec.finish(s);
  return run;
}

} // namespace

TEST_CASE("VtkRecorder writes particle and bond series with .pvd collections") {
  Scene s;
  buildCube(s);
  const auto dir = freshDir("all");
  s.outputDir = dir.string();
  Config c;
  c.set("vtk_recorder.interval=2");
  Params p(c, "vtk_recorder");
  VtkRecorder rec(p);
  REQUIRE(rec.stage() == Stage::Output);
  const Run run = simulate(s, rec, 5, 2); // frames at steps 0, 2, 4 and 5 (end)
  REQUIRE(run.frameSteps == std::vector<std::int64_t>{0, 2, 4, 5});

  std::map<std::string, std::string> summary;
  rec.reportSummary(s, summary);
  CHECK(summary.at("vtk_frames") == "4");

  const auto pvdP = readPvd((dir / "particles.pvd").string());
  const auto pvdB = readPvd((dir / "bonds.pvd").string());
  REQUIRE(pvdP.size() == 4);
  REQUIRE(pvdB.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(pvdP[k].first == run.frameTimes[k]); // %.17g round-trips exactly
    CHECK(pvdB[k].first == run.frameTimes[k]);
    CHECK(pvdP[k].second.rfind("vtk/particles_", 0) == 0); // relative to the run directory
    const VtkFrame f = readVtpFrame((dir / pvdP[k].second).string());
    CHECK(f.points == 8);
    CHECK(f.verts == 8);
    CHECK(f.lines == 0);
    CHECK(f.time == run.frameTimes[k]);
    CHECK(f.step == run.frameSteps[k]);
    const VtkFrame b = readVtpFrame((dir / pvdB[k].second).string());
    CHECK(b.points == 8);
    CHECK(b.lines == 5);
    CHECK(b.time == run.frameTimes[k]);
  }
  // No temporary files left behind.
  for (const auto& e : fs::directory_iterator(dir / "vtk")) CHECK(e.path().extension() == ".vtp");

  const VtkFrame f = readVtpFrame((dir / pvdP.back().second).string());
  const std::map<std::string, int> comps{{"id", 1},           {"radius", 1}, {"velocity", 3},
                                         {"displacement", 3}, {"force", 3},  {"damage", 1},
                                         {"material", 1},     {"group", 1},  {"fixed", 1}};
  for (const auto& [name, nc] : comps) {
    INFO(name);
    REQUIRE(f.pointArrays.count(name) == 1);
    CHECK(f.components.at(name) == nc);
    CHECK(f.pointArrays.at(name).size() == 8u * nc);
  }
  const auto& ids = f.pointArrays.at("id");
  CHECK(std::is_sorted(ids.begin(), ids.end()));
  CHECK(ids.front() == 30);
  CHECK(ids.back() == 100);

  // Body 3 (id 70) moved 5 x 0.05 along x and carries force (1, 2, 3).
  const std::size_t p3 = pointOf(f, 70);
  CHECK(f.pointArrays.at("displacement")[3 * p3] == Approx(0.25));
  CHECK(f.pointArrays.at("displacement")[3 * p3 + 1] == 0);
  CHECK(f.pointArrays.at("force")[3 * p3 + 2] == 3);
  CHECK(f.pointArrays.at("displacement")[3 * pointOf(f, 60)] == 0);       // body 4 did not move
  CHECK(f.pointArrays.at("velocity")[3 * pointOf(f, 80)] == Approx(0.2)); // body 2
  CHECK(f.pointArrays.at("radius")[pointOf(f, 30)] == Approx(0.57));      // body 7
  CHECK(f.pointArrays.at("material")[pointOf(f, 90)] == 1);               // body 1
  CHECK(f.pointArrays.at("fixed")[pointOf(f, 40)] == 1);                  // body 6
  CHECK(f.pointArrays.at("fixed")[pointOf(f, 50)] == 0);
  CHECK(f.pointArrays.at("group")[pointOf(f, 50)] == 0);

  const auto& damage = f.pointArrays.at("damage");
  CHECK(damage[pointOf(f, 100)] == Approx(0.5));    // body 0: (0,1) broken, (0,2) intact
  CHECK(damage[pointOf(f, 90)] == Approx(1.0 / 3)); // body 1: (0,1) broken of 3
  CHECK(damage[pointOf(f, 80)] == 0);
  CHECK(damage[pointOf(f, 30)] == 0); // no bonds at all

  // Bonds: same points in the same order; lines connect the right ids; strain, state, break step.
  const VtkFrame b = readVtpFrame((dir / pvdB.back().second).string());
  for (const auto& name : {"strain", "intact", "break_step"}) {
    REQUIRE(b.cellArrays.count(name) == 1);
    CHECK(b.components.at(name) == 1);
    CHECK(b.cellArrays.at(name).size() == 5);
  }
  REQUIRE(b.lineEnds.size() == 10);
  for (std::size_t l = 0; l < 5; ++l) {
    const auto ia = static_cast<std::size_t>(s.bonds.i[l]),
               ib = static_cast<std::size_t>(s.bonds.j[l]);
    CHECK(b.lineEnds[2 * l] == static_cast<std::int64_t>(pointOf(f, s.bodies.id[ia])));
    CHECK(b.lineEnds[2 * l + 1] == static_cast<std::int64_t>(pointOf(f, s.bodies.id[ib])));
    const double len = (s.bodies.x[ib] - s.bodies.x[ia]).norm();
    CHECK(b.cellArrays.at("strain")[l] == Approx((len - s.bonds.b0[l]) / s.bonds.b0[l]));
    CHECK(b.cellArrays.at("intact")[l] == (l == 0 ? 0 : 1));
    CHECK(b.cellArrays.at("break_step")[l] == (l == 0 ? 3 : -1));
  }
  CHECK(b.cellArrays.at("strain")[2] > 0); // (1,3) stretched by moving body 3
}

TEST_CASE("VtkRecorder bonds=broken writes only broken bonds; bonds=none no bond files") {
  for (const std::string comp : {"lz4", "none"}) {
    Scene s;
    buildCube(s);
    const auto dir = freshDir("broken_" + comp);
    s.outputDir = dir.string();
    Config c;
    c.set("vtk_recorder.interval=2");
    c.set("vtk_recorder.bonds=broken");
    c.set("vtk_recorder.compression=" + comp);
    c.set("vtk_recorder.dir=frames");
    Params p(c, "vtk_recorder");
    VtkRecorder rec(p);
    simulate(s, rec, 4, 2); // frames at 0, 2, 4
    const auto pvdB = readPvd((dir / "bonds.pvd").string());
    REQUIRE(pvdB.size() == 3);
    CHECK(pvdB[0].second.rfind("frames/bonds_", 0) == 0);
    const VtkFrame b = readVtpFrame((dir / pvdB.back().second).string());
    CHECK(b.points == 8);
    REQUIRE(b.lines == 1);
    CHECK(b.cellArrays.at("intact")[0] == 0);
    CHECK(b.cellArrays.at("break_step")[0] == 3);
    CHECK(readVtpFrame((dir / readPvd((dir / "particles.pvd").string()).back().second).string())
              .pointArrays.at("damage")
              .size() == 8);
  }
  Scene s;
  buildCube(s);
  const auto dir = freshDir("none");
  s.outputDir = dir.string();
  Config c;
  c.set("vtk_recorder.bonds=none");
  Params p(c, "vtk_recorder");
  VtkRecorder rec(p);
  simulate(s, rec, 3, 1000); // frames at 0 and 3 (end)
  CHECK(readPvd((dir / "particles.pvd").string()).size() == 2);
  CHECK_FALSE(fs::exists(dir / "bonds.pvd"));
  const VtkFrame f = readVtpFrame((dir / "vtk" / "particles_000001.vtp").string());
  CHECK(f.pointArrays.at("damage")[pointOf(f, 100)] == Approx(0.5)); // damage without bond files
}

TEST_CASE("VtkRecorder groups: only the listed body groups, and the bonds between them") {
  Scene s;
  buildCube(s);
  s.bodies.group[5] = s.bodies.group[7] = *s.bodies.groups.find("indenter");
  const auto dir = freshDir("groups");
  s.outputDir = dir.string();
  Config c;
  c.set("vtk_recorder.groups=particle");
  Params p(c, "vtk_recorder", &s.bodies.groups);
  VtkRecorder rec(p);
  simulate(s, rec, 2, 1000); // frames at 0 and 2 (end)
  const VtkFrame f = readVtpFrame((dir / "vtk" / "particles_000001.vtp").string());
  REQUIRE(f.points == 6);
  const auto& ids = f.pointArrays.at("id");
  for (const double id : {50.0, 30.0}) // bodies 5 and 7
    CHECK(std::find(ids.begin(), ids.end(), id) == ids.end());
  // Damage counts every bond of a body, also those to bodies not written (body 1: 1 of 3 broken).
  CHECK(f.pointArrays.at("damage")[pointOf(f, 90)] == Approx(1.0 / 3));
  const VtkFrame b = readVtpFrame((dir / "vtk" / "bonds_000001.vtp").string());
  CHECK(b.lines == 4); // bond (1, 5) has an end that is not written
  for (const auto end : b.lineEnds) CHECK(end < 6);
}

TEST_CASE("VtkRecorder configuration and registration") {
  Config c;
  c.set("vtk_recorder.interval=0");
  Params p(c, "vtk_recorder");
  CHECK_THROWS_AS(VtkRecorder(p), ConfigError);
  Config c2;
  c2.set("vtk_recorder.bonds=some");
  Params p2(c2, "vtk_recorder");
  CHECK_THROWS_AS(VtkRecorder(p2), ConfigError);
  Config c3;
  c3.set("vtk_recorder.dir=/abs");
  Params p3(c3, "vtk_recorder");
  CHECK_THROWS_AS(VtkRecorder(p3), ConfigError);

  const Registry& r = Registry::builtins();
  Config c4;
  Params p4(c4, "vtk_recorder");
  REQUIRE(r.has("vtk_recorder"));
  auto e = r.create("vtk_recorder", p4);
  CHECK(dynamic_cast<VtkRecorder*>(e.get()) != nullptr);
  CHECK_NOTHROW(c4.checkAllUsed());
}

TEST_CASE("VtkRecorder rethrows a failed background write on the next step or finish") {
  Scene s;
  buildCube(s);
  const auto dir = freshDir("fail");
  s.outputDir = dir.string();
  fs::create_directories(dir / "particles.pvd"); // a directory where the .pvd must go
  Config c;
  c.set("vtk_recorder.interval=1");
  Params p(c, "vtk_recorder");
  {
    VtkRecorder rec(p);
    rec.setup(s); // frame 0 fails on the writer task, not here
    ++s.stepIndex;
    CHECK_THROWS_AS(rec.step(s), ConfigError);
  }
  Config c2;
  Params p2(c2, "vtk_recorder");
  VtkRecorder rec(p2);
  rec.setup(s);
  CHECK_THROWS_AS(rec.finish(s), ConfigError);
}

TEST_CASE("VtkRecorder writes in the background with a single TBB thread") {
  // The writer must not need a second simulation thread (no deadlock, all frames complete).
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  Scene s;
  buildCube(s);
  const auto dir = freshDir("one_thread");
  s.outputDir = dir.string();
  Config c;
  c.set("vtk_recorder.interval=1");
  Params p(c, "vtk_recorder");
  VtkRecorder rec(p);
  const Run run = simulate(s, rec, 6, 1);
  const auto pvd = readPvd((dir / "particles.pvd").string());
  REQUIRE(pvd.size() == 7);
  for (std::size_t k = 0; k < pvd.size(); ++k) {
    CHECK(pvd[k].first == run.frameTimes[k]);
    CHECK(readVtpFrame((dir / pvd[k].second).string()).step == static_cast<std::int64_t>(k));
  }
}

TEST_CASE("readVtpFrame and readPvd report missing files") {
  CHECK_THROWS_AS(readVtpFrame("/nonexistent/x.vtp"), ConfigError);
  CHECK_THROWS_AS(readPvd("/nonexistent/x.pvd"), ConfigError);
}
