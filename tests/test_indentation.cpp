// Nanoindentation (docs/model.md §9-10): the load schedule, the indenter placement, an end-to-end
// force-controlled indentation analysed with Oliver-Pharr, contact loss and depth control, the
// indenter engines split by job (indenter_load or indenter_depth, ph_recorder, indenter_stop).
#include "NanoindentationThesis.hpp"
#include "NanoindentationThesisFullProcedure.hpp"
#include "NanoindentationThesisProcedure.hpp"
#include "TestScene.hpp"
#include "analysis/OliverPharr.hpp"
#include "core/Config.hpp"
#include "core/Error.hpp"
#include "core/Microstructure.hpp"
#include "core/Placement.hpp"
#include "core/Runner.hpp"
#include "engines/IndenterDepth.hpp"
#include "engines/IndenterLoad.hpp"
#include "engines/IndenterStop.hpp"
#include "engines/PhRecorder.hpp"
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <unistd.h>

using namespace spall;
namespace fs = std::filesystem;

namespace {

using test::freshDir;

// A tiny porous block (7 x 7 x 5 sites of R = 58 nm) under the sapphire sphere of docs/model.md §9,
// centred over the middle column; `extra` (a later layer) adds or overrides keys.
Config scene(const fs::path& out, const std::string& extra) {
  Config c = Config::fromString(
      "[run]\noutput = " + out.string() +
          "\n[material.1]\nE = 345e9\nnu = 0.29\nrho = 3980\n"
          "[lattice]\nsize = 0.812e-6 0.812e-6 0.58e-6\nradius = 58e-9\nporosity = 0.05\n"
          "[sphere.indenter]\ngroup = indenter\nmaterial = 1\nradius = 500e-9\n"
          "position = 0.406e-6 0.406e-6 2e-6\ntouch = true\nblocked = x y\n"
          "[boundary_conditions]\nfix = sides bottom\n",
      "test");
  c.merge(Config::fromString(extra, "test extra"));
  return c;
}

const char* kForceEngines = "[engines]\nlist = boundary_conditions collider bond_force hertz_law "
                            "indenter_load local_damper rk4 indenter_stop ph_recorder\n";

struct Row {
  double t, P, reaction, h;
};

std::vector<Row> readPh(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  REQUIRE(line.rfind("time,load,reaction,depth,broken_bonds,kinetic_energy", 0) == 0);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row r{};
    REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &r.t, &r.P, &r.reaction, &r.h) == 4);
    rows.push_back(r);
  }
  return rows;
}

// Depth at the last row at or before time t.
double depthAt(const std::vector<Row>& rows, double t) {
  double h = 0;
  for (const auto& r : rows)
    if (r.t <= t) h = r.h;
  return h;
}

} // namespace

TEST_CASE("load schedule P(t): increments, holds, the hold at P_max and unloading", "[indent]") {
  Config c = Config::fromString("[indenter_load]\np_max = 1e-3\nincrements = 4\nramp_time = 1e-9\n"
                                "hold_time = 2e-9\nmax_hold_time = 5e-9\nunload_increments = 2\n",
                                "test");
  Params p(c, "indenter_load");
  const IndenterLoad L(p);
  c.checkAllUsed();
  // Loading: 4 x (1 ns ramp + 2 ns hold), the last hold replaced by 5 ns at P_max.
  CHECK(L.load(0) == 0);
  CHECK(L.load(0.5e-9) == Approx(0.125e-3).epsilon(1e-12));
  CHECK(L.load(1e-9) == Approx(0.25e-3).epsilon(1e-12));
  CHECK(L.load(2.9e-9) == Approx(0.25e-3).epsilon(1e-12));
  CHECK(L.load(3.5e-9) == Approx(0.375e-3).epsilon(1e-12));
  CHECK(L.load(9.5e-9) == Approx(0.875e-3).epsilon(1e-12));
  // The hold at P_max is exactly P_max (the analysis finds the start of unloading by equality).
  for (double t : {10.01e-9, 12e-9, 14.99e-9}) CHECK(L.load(t) == 1e-3);
  CHECK_FALSE(L.unloading(14.9e-9));
  // Unloading from 15 ns: 2 x (1 ns ramp + 2 ns hold) down to zero.
  CHECK(L.unloading(15.1e-9));
  CHECK(L.load(15.5e-9) == Approx(0.75e-3).epsilon(1e-12));
  CHECK(L.load(17e-9) == Approx(0.5e-3).epsilon(1e-12));
  CHECK(L.load(18.5e-9) == Approx(0.25e-3).epsilon(1e-12));
  CHECK(L.load(20e-9) == 0);
  CHECK(L.endTime() == Approx(21e-9).epsilon(1e-12));
  CHECK(L.load(25e-9) == 0);
  CHECK(L.direction().isApprox(Vec3(0, 0, -1)));
}

TEST_CASE("indenter placement: zero overlap, touching exactly the particle below", "[indent]") {
  Scene s;
  s.materials.push_back(Material{"sapphire", 345e9, 0.29, 3980, 1.4, 0.52e-9});
  LatticeSpec spec;
  spec.size = Vec3(1.16e-6, 1.16e-6, 0.696e-6);
  spec.radius = 58e-9;
  spec.porosity = 0.15;
  spec.seed = 7;
  buildLattice(s, spec);
  // Target: the present top-layer particle nearest the middle of the surface.
  const Bodies& b = s.bodies;
  double top = -1;
  for (std::size_t k = 0; k < b.size(); ++k) top = std::max(top, b.x[k].z());
  Index below = -1;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.x[k].z() < top - 1e-12) continue;
    const double d = (b.x[k] - Vec3(0.58e-6, 0.58e-6, top)).norm();
    if (below < 0 || d < (b.x[below] - Vec3(0.58e-6, 0.58e-6, top)).norm())
      below = static_cast<Index>(k);
  }
  REQUIRE(below >= 0);
  BodySpec ind;
  ind.x = Vec3(b.x[below].x(), b.x[below].y(), top + 3e-6);
  ind.radius = 500e-9, ind.mass = 2e-15, ind.material = 1,
  ind.group = *s.bodies.groups.find("indenter");
  const Index tool = s.bodies.add(ind);
  CHECK(placeTouching(s, tool, Vec3(0, 0, -1)) == below);
  std::size_t touching = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (static_cast<Index>(k) == tool) continue;
    const double reach = b.r[tool] + b.r[k];
    const double gap = ((b.x[k] - b.x[tool]).norm() - reach) / reach;
    CHECK(gap >= -1e-12);
    touching += std::abs(gap) <= 1e-12;
  }
  CHECK(touching == 1);
  CHECK(b.x0[tool] == b.x[tool]); // depth is measured from the contact position
}

TEST_CASE("end-to-end nanoindentation: loading, recovery on unloading, finite E and H",
          "[indent]") {
  const auto out = freshDir("e2e");
  // 3 increments of 1/3 mN (2 ns ramps, 1 ns holds), 3 ns at P_max, 2 unloading increments.
  Config cfg =
      scene(out, std::string(kForceEngines) +
                     "[indenter_load]\np_max = 1e-3\nincrements = 3\nunload_increments = 2\n"
                     "ramp_time = 2e-9\nhold_time = 1e-9\nmax_hold_time = 3e-9\n"
                     "[run]\nduration = 20e-9\n");
  Runner run(cfg, RunOptions{0, {}, false});
  run.execute();
  const Scene& s = run.scene();
  const auto* stop = s.find<IndenterStop>();
  REQUIRE(stop);
  const auto rows = readPh(out / "ph.csv");
  // Loading: the depth at the end of each hold grows with the load.
  const double h1 = depthAt(rows, 3e-9), h2 = depthAt(rows, 6e-9), h3 = depthAt(rows, 11e-9);
  CHECK(0 < h1);
  CHECK(h1 < h2);
  CHECK(h2 < h3);

  analysis::OliverPharrOptions o;
  o.indenterRadius = 500e-9, o.indenterE = 345e9, o.indenterNu = 0.29, o.sampleNu = 0.25;
  const auto r = analysis::analyze(analysis::readPhCsv((out / "ph.csv").string()), o);
  INFO("h_max " << r.hmax << " S " << r.S << " h_c " << r.hc << " E_s " << r.Es << " H " << r.H
                << " broken " << s.ruptures.size());
  CHECK(r.Pmax == 1e-3);
  CHECK(r.hmax == Approx(h3).epsilon(1e-12));
  // Unloading: the indenter leaves the surface (docs/model.md §9) and the depth recovers. No bond
  // breaks at this load, so the recovery is complete: h_f is zero to within the surface particle's
  // rebound (well below 1 % of h_max), not a residual impression.
  REQUIRE(stop->finalDepth());
  const double hf = *stop->finalDepth();
  INFO("h_f " << hf);
  CHECK(hf < r.hmax);
  CHECK(std::abs(hf) < 0.01 * r.hmax);
  CHECK(0 < r.hc);
  CHECK(r.hc < r.hmax);
  CHECK(std::isfinite(r.Es));
  CHECK(r.Es > 0);
  CHECK(std::isfinite(r.H));
  CHECK(r.H > 0);
}

TEST_CASE("indenter_stop ends the run when the indenter loses contact", "[indent]") {
  const auto out = freshDir("loss");
  // A quick load and release: the indenter springs off the surface after the load is removed.
  const std::string schedule = "[indenter_load]\np_max = 1e-3\nincrements = 1\n"
                               "unload_increments = 1\nramp_time = 0.5e-9\nhold_time = 3e-9\n"
                               "max_hold_time = 1e-9\n[run]\nduration = 10e-9\n";
  SECTION("after_contact_loss = stop") {
    Config cfg = scene(out, std::string(kForceEngines) + schedule);
    Runner run(cfg, RunOptions{0, {}, false});
    run.execute();
    const Scene& s = run.scene();
    const auto* load = s.find<IndenterLoad>();
    const auto* stop = s.find<IndenterStop>();
    const auto* rec = s.find<PhRecorder>();
    REQUIRE(s.stopRequested());
    CHECK(s.stopReason().find("lost contact") != std::string::npos);
    CHECK(load->unloading(s.time));
    CHECK(s.time < load->endTime());
    REQUIRE(stop->finalDepth());
    CHECK(*stop->finalDepth() < rec->maxDepth());
    // The last row of ph.csv is the moment of contact loss.
    const auto rows = readPh(out / "ph.csv");
    CHECK(rows.back().t == s.time);
    CHECK(rows.back().reaction == 0);
  }
  SECTION("after_contact_loss = hold keeps the indenter in place to the end of the schedule") {
    Config cfg = scene(out, std::string(kForceEngines) + schedule +
                                "[indenter_stop]\n"
                                "after_contact_loss = hold\n");
    Runner run(cfg, RunOptions{0, {}, false});
    run.execute();
    const Scene& s = run.scene();
    const auto* load = s.find<IndenterLoad>();
    const auto* stop = s.find<IndenterStop>();
    CHECK(s.stopReason() == "end of the indentation schedule");
    REQUIRE(stop->finalDepth());
    CHECK(load->depth(s) == *stop->finalDepth());
    // The contact loss has its row in ph.csv, between the interval rows.
    const auto rows = readPh(out / "ph.csv");
    CHECK(std::any_of(rows.begin(), rows.end(),
                      [&](const Row& r) { return r.t == stop->contactLostTime(); }));
  }
}

TEST_CASE("one drive per indenter, and the depth schedule's hold is max_hold_time", "[indent]") {
  const auto out = freshDir("drives");
  auto error = [&](const std::string& extra) {
    try {
      Config cfg = scene(out, extra + "[run]\nsteps = 1\n");
      Runner run(cfg, RunOptions{0, {}, false});
      run.execute(); // the engines' setup
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  using Catch::Matchers::Contains;
  CHECK_THAT(error("[engines]\nlist = boundary_conditions collider hertz_law indenter_load "
                   "indenter_depth rk4 ph_recorder\n"),
             Contains("two engines drive the indenter"));
  CHECK_THAT(error("[engines]\nlist = boundary_conditions collider hertz_law rk4 indenter_stop\n"),
             Contains("indenter_stop needs an engine driving the indenter"));
  CHECK_THAT(error("[engines]\nlist = boundary_conditions collider hertz_law indenter_depth rk4\n"
                   "[indenter_depth]\nhold_time = 1e-9\n"),
             Contains("indenter_depth.hold_time") && Contains("max_hold_time"));
  // Same-stage engines in the wrong list order (Engine::follows).
  CHECK(error("[engines]\nlist = boundary_conditions collider hertz_law rk4 indenter_stop "
              "indenter_depth\n") ==
        "engines.list: indenter_stop reads indenter_depth's results, so it must run after it: "
        "list it after indenter_depth");
  CHECK(error("[engines]\nlist = boundary_conditions collider hertz_law indenter_load rk4 "
              "indenter_stop oliver_pharr ph_recorder\n") ==
        "engines.list: oliver_pharr reads ph_recorder's results, so it must run after it: list it "
        "after ph_recorder");
  // A force engine's commit runs before the controllers whatever its place in the list.
  CHECK(error("[engines]\nlist = boundary_conditions collider hertz_law rk4 indenter_stop "
              "indenter_load\n")
            .empty());
}

TEST_CASE("depth control follows the prescribed h(t) and measures the reaction", "[indent]") {
  const auto out = freshDir("depth");
  Config cfg =
      scene(out, "[engines]\nlist = boundary_conditions collider bond_force hertz_law "
                 "local_damper rk4 indenter_depth indenter_stop ph_recorder energy_tracker\n"
                 "[indenter_depth]\ndepth_max = 4e-9\nrate = 2\nmax_hold_time = 1e-9\n"
                 "[ph_recorder]\ninterval = 20\n[indenter_stop]\nafter_contact_loss = hold\n"
                 "[energy_tracker]\ninterval = 20\n[run]\nduration = 6e-9\n");
  Runner run(cfg, RunOptions{0, {}, false});
  run.execute();
  const auto* depth = run.scene().find<IndenterDepth>();
  const auto* stop = run.scene().find<IndenterStop>();
  const auto rows = readPh(out / "ph.csv");
  REQUIRE(rows.size() > 10);
  for (const auto& r : rows) {
    const double want = depth->schedule(r.t);
    // Retracting, the indenter may have lost contact and been held at h_f since.
    const bool held = r.t > 3e-9 && stop->finalDepth() && r.h == *stop->finalDepth();
    if (!held) CHECK(r.h == Approx(want).margin(1e-15));
    CHECK(r.P == r.reaction);
  }
  CHECK(run.scene().find<PhRecorder>()->maxDepth() <= 4e-9 + 1e-15);
  // At full depth (2 ns in, then a 1 ns hold) the sample pushes back.
  CHECK(depthAt(rows, 2.5e-9) == Approx(4e-9).margin(1e-15));
  for (const auto& r : rows)
    if (r.t > 2.2e-9 && r.t < 2.8e-9) CHECK(r.reaction > 0);
}

TEST_CASE("thesis-procedure preset: the requested number of steps, load rate in proportion to "
          "P_max",
          "[indent]") {
  // Small step counts on the preset's block and dt; every count is given here, so the expected
  // length is independent of the preset's own numbers.
  const int inc = 2, unload = 3, ramp = 40, hold = 10, maxHold = 30;
  const long expectedSteps = inc * ramp + (inc - 1) * hold + maxHold + unload * (ramp + hold);
  double rate[2] = {0, 0};
  const double pMax[2] = {1e-3, 3e-3};
  for (int run = 0; run < 2; ++run) {
    INFO("P_max " << pMax[run]);
    const auto out = freshDir("procedure" + std::to_string(run));
    char cmd[2048];
    std::snprintf(cmd, sizeof cmd,
                  "'%s' --preset thesis_procedure --no-progress --set run.output='%s' "
                  "--set indenter_load.p_max=%g --set indenter_load.increments=%d "
                  "--set indenter_load.unload_increments=%d --set indenter_load.ramp_steps=%d "
                  "--set indenter_load.hold_steps=%d --set indenter_load.max_hold_steps=%d "
                  "--set ph_recorder.interval=1 --set vtk_recorder.interval=100000 "
                  "> '%s/log.txt' 2>&1",
                  SPALL_NANOINDENT, out.c_str(), pMax[run], inc, unload, ramp, hold, maxHold,
                  out.c_str());
    REQUIRE(std::system(cmd) == 0);
    std::ifstream in(out / "summary.json");
    const std::string summary((std::istreambuf_iterator<char>(in)), {});
    auto number = [&](const std::string& key) {
      std::smatch m;
      REQUIRE(std::regex_search(summary, m, std::regex("\"" + key + "\": ([-+0-9.eE]+)")));
      return std::stod(m[1]);
    };
    CHECK(number("steps") == expectedSteps);
    CHECK(number("load_schedule_steps") == expectedSteps);
    const double dt = number("dt_s");
    CHECK(dt < 1e-12);                   // thesis 4.3
    CHECK(dt < number("dt_critical_s")); // and below the stable limit
    CHECK(summary.find("\"load_schedule\": \"steps\"") != std::string::npos);
    // The first ramp, step by step: P(n dt) = (P_max / increments) n / ramp_steps.
    const auto rows = readPh(out / "ph.csv");
    int seen = 0;
    for (const auto& r : rows) {
      const long n = std::lround(r.t / dt);
      if (n > ramp) break;
      CHECK(r.P == Approx(pMax[run] / inc * n / ramp).margin(1e-12 * pMax[run]));
      ++seen;
    }
    CHECK(seen == ramp + 1);
    rate[run] = number("load_ramp_rate_N_per_s");
    CHECK(rate[run] == Approx(pMax[run] / inc / (ramp * dt)).epsilon(1e-12));
  }
  CHECK(rate[1] / rate[0] == Approx(3).epsilon(1e-12)); // same steps, three times the load
}

namespace {
// section.key -> value of an INI text (comments and blank lines dropped).
std::map<std::string, std::string> iniKeys(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line, section;
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
    return s;
  };
  while (std::getline(in, line)) {
    line = trim(line.substr(0, line.find_first_of(";#")));
    if (line.empty()) continue;
    if (line.front() == '[')
      section = line.substr(1, line.size() - 2);
    else
      out[section + "." + trim(line.substr(0, line.find('=')))] =
          trim(line.substr(line.find('=') + 1));
  }
  return out;
}
} // namespace

TEST_CASE("thesis_full_procedure is preset thesis under preset thesis_procedure's schedule",
          "[indent]") {
  auto expected = iniKeys(kNanoindentationThesis);
  for (const auto& [k, v] : iniKeys(kNanoindentationThesisProcedure)) expected[k] = v;
  auto full = iniKeys(kNanoindentationThesisFullProcedure);
  CHECK(full.at("run.output") == "out/nanoindentation_thesis_full_procedure"); // its own
  expected.erase("run.output"), full.erase("run.output");
  CHECK(full == expected);
}
