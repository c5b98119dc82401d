// spall_bench: speed and memory figures for the hot engines.
//
// Scenes: porous YSZ blocks from spall::buildLattice (15 % porosity, 26-neighbour bonds, R = 58 nm)
// of 23^3 (~10k particles) and 49^3 (~100k particles) lattice sites. Every particle gets a small
// random displacement (+-5 % of the bond rupture stretch delta per component, so bonds are
// stretched or compressed well below rupture and about half of the face neighbours overlap:
// real Hertz contacts) and a small random velocity (+-0.5 m/s per component). All engines are
// created through spall::Registry with default parameters (dt = auto).
//
// Timing: every benchmark uses manual time measured with steady_clock around exactly the work of
// interest (UseManualTime), so state restores between iterations are not counted. The figures
// (ns_per_bond, ms_per_step, ...) are plain counters computed from that time, so
// their units are exactly what their names say. Arguments: sites per edge, TBB threads
// (spall::ThreadLimit, created inside the benchmark function).
//
// Benchmarks (run them all with tools/bench.sh, which prints a table and the ratios):
//   BM_Memory        resident memory of the 49^3 (or 106^3 = 1M-particle) scene with the RK4
//                    engine list; tools/bench.sh runs each size in its own process (peak RSS)
//   BM_BondForce     BondForce::addForces, one evaluation: the bonds and, on a lattice block, the
//                    Hertz contacts of face neighbours (HertzLaw hands them to the bond pass)
//   BM_HertzLaw      HertzLaw::addForces, one evaluation: the candidate pairs the bond pass does
//                    not take (evaluated; none on these blocks, which have no tool)
//   BM_Rk4Step       Scene::step: collider, bond_force, hertz_law, local_damper, rk4
//   BM_VerletStep    the same list with velocity_verlet instead of rk4
//   BM_Rk4BreakOverIntact  the two RK4 steps alternately (49^3): the ratio of their medians
//   BM_ColliderRebuild  Collider::rebuild of the 49^3 block (thrown:0), and of the same block with
//                    every 10th particle thrown up to 1 mm from it (thrown:1; fragments flying off
//                    after a fracture): the rebuild must not grow with the space they span
//   BM_RuptureCommit BondForce::step alone (rupture search and commit) on BM_Rk4StepBreak's block
//                    at its committed state: the rupture cost without the force passes
//   BM_RuptureLog    RuptureLog::step writing the ruptures of BM_RuptureCommit's commit (about a
//                    third of the block's bonds) to ruptures.csv in the temporary directory
//   BM_Rk4StepBreak  the RK4 step of a block stretched isotropically so that u = 0.8 delta_face
//                    for face bonds; with the default pair_distance reading delta grows like
//                    sqrt(b0), so corner bonds reach 0.8 3^(1/4) = 1.05 of their delta and all
//                    break, edge bonds 0.95 of theirs (a few break with the noise), face bonds
//                    none; the bonds break during the timed step (the state, bond flags
//                    included, is restored before each iteration). The stretched block has no Hertz
//                    overlaps (its candidate pairs are still evaluated).
// BM_Rk4Step restores its state before each iteration too, so the two RK4 cases are measured the
// same way. Each size/thread case runs 3 repetitions (aggregates: mean, median, stddev, cv, min).
// The 106^3 block (about 1M particles) runs the Verlet and RK4 steps once more, 1 repetition, as
// the scaling row (tools/bench.sh filters it out with SPALL_BENCH_NO_MILLION=1). Every step
// benchmark steps once untimed before its timed steps (runSteps).
//
// Profiling the timed work alone: perf started with its events disabled and a control fifo pair,
// given to the benchmark too, which enables the events right before each timed region and
// disables them right after (waiting for perf's ack), so the scene build and the restores between
// iterations leave no samples:
//   mkfifo /tmp/ctl /tmp/ack; export SPALL_BENCH_PERF_CONTROL=/tmp/ctl,/tmp/ack
//   perf record -D -1 --control fifo:/tmp/ctl,/tmp/ack -e cpu-clock -g spall_bench --benchmark_...
#include "core/Config.hpp"
#include "core/Microstructure.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Rng.hpp"
#include "core/Scene.hpp"
#include "engines/BondForce.hpp"
#include "engines/Collider.hpp"
#include "engines/HertzLaw.hpp"
#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <malloc.h>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace spall;
using Clock = std::chrono::steady_clock;

constexpr double kRadius = 58e-9;     // particle radius [m]
constexpr double kPorosity = 0.15;    // fraction of deleted lattice sites
constexpr double kNoise = 0.05;       // displacement amplitude per component, in units of delta
constexpr double kSpeed = 0.5;        // velocity amplitude per component [m/s]
constexpr double kBreakStretch = 0.8; // isotropic stretch of the breaking case: u_face / delta

enum class Kind { Rk4, Verlet, Break, Thrown };

const char* integratorOf(Kind k) {
  return k == Kind::Verlet ? "velocity_verlet" : "rk4";
}

// Rupture stretch of a face bond under the default reading (pair distance, L = b0 = 2R).
double ruptureStretch() {
  const Material m{};
  return bondLawFor(BondReading::PairDistance, 1.0, m, 2 * kRadius).delta; // area-independent
}

// Builds the block and the engine list (set up). Kind::Break stretches the block isotropically by
// kBreakStretch * delta per lattice spacing before the random displacements.
void buildScene(Scene& s, LatticeReport& rep, int sites, Kind kind) {
  LatticeSpec spec;
  spec.radius = kRadius;
  spec.size = Vec3::Constant(sites * 2 * kRadius);
  spec.porosity = kPorosity;
  spec.seed = 1;
  rep = buildLattice(s, spec);

  const double delta = ruptureStretch();
  const double a = rep.spacing;
  const double strain = kind == Kind::Break ? kBreakStretch * delta / a : 0.0;
  const Vec3 centre = spec.origin + 0.5 * spec.size;
  Rng rng(42);
  auto sym = [&](double amp) { return amp * (2 * rng.uniform() - 1); };
  for (std::size_t n = 0; n < s.bodies.size(); ++n) {
    Vec3& x = s.bodies.x[n];
    x = centre + (1 + strain) * (x - centre);
    for (int k = 0; k < 3; ++k) x[k] += sym(kNoise * delta);
    for (int k = 0; k < 3; ++k) s.bodies.v[n][k] = sym(kSpeed);
  }
  if (kind == Kind::Thrown) // every 10th particle up to 1 mm away (1e4 block sizes)
    for (std::size_t n = 0; n < s.bodies.size(); n += 10)
      for (int k = 0; k < 3; ++k) s.bodies.x[n][k] += sym(1e-3);

  Config cfg;
  for (const char* name :
       {"collider", "bond_force", "hertz_law", "local_damper", integratorOf(kind)}) {
    Params p(cfg, name);
    s.addEngine(Registry::global().create(name, p));
  }
  s.setup();
}

std::size_t overlappingContacts(const Scene& s) {
  const auto& c = s.contacts;
  const auto& b = s.bodies;
  std::size_t n = 0;
  for (std::size_t p = 0; p < c.size(); ++p)
    n += b.r[c.i[p]] + b.r[c.j[p]] > (b.x[c.j[p]] - b.x[c.i[p]]).norm();
  return n;
}

struct Fixture {
  Scene scene;
  LatticeReport rep;
  std::vector<Vec3> x, v;
  std::vector<std::uint8_t> intact;
  std::size_t overlapping = 0;

  Fixture(int sites, Kind kind) {
    buildScene(scene, rep, sites, kind);
    x = scene.bodies.x, v = scene.bodies.v;
    intact = scene.bonds.intact;
    overlapping = overlappingContacts(scene);
  }
  // Back to the state right after setup. The bond flags change only with a rupture (each one is
  // logged): restored, and the rupture log emptied, only after a step that broke bonds.
  void restore() {
    std::copy(x.begin(), x.end(), scene.bodies.x.begin());
    std::copy(v.begin(), v.end(), scene.bodies.v.begin());
    if (scene.ruptures.empty()) return;
    std::copy(intact.begin(), intact.end(), scene.bonds.intact.begin());
    scene.find<BondForce>()->readIntact(scene);
    scene.ruptures.clear();
  }
  template <class T> T& engine() {
    auto* e = scene.find<T>();
    if (!e) throw std::runtime_error("engine missing");
    return *e;
  }
};

// Scenes are built once per (sites, kind) and kept: Google Benchmark calls a benchmark function
// several times while it picks the iteration count.
Fixture& fixture(int sites, Kind kind) {
  static std::map<std::pair<int, Kind>, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[{sites, kind}];
  if (!slot) slot = std::make_unique<Fixture>(sites, kind);
  return *slot;
}

// The perf control of SPALL_BENCH_PERF_CONTROL=CTL,ACK (see the top); without it, no-ops.
class PerfControl {
public:
  PerfControl() {
    const char* spec = std::getenv("SPALL_BENCH_PERF_CONTROL");
    if (!spec) return;
    const std::string fifos(spec);
    const auto comma = fifos.find(',');
    if (comma != std::string::npos) {
      ctl_ = std::fopen(fifos.substr(0, comma).c_str(), "w");
      ack_ = std::fopen(fifos.substr(comma + 1).c_str(), "r");
    }
    if (!ctl_ || !ack_) throw std::runtime_error("SPALL_BENCH_PERF_CONTROL: needs CTL,ACK fifos");
  }
  void enable() { send("enable"); }
  void disable() { send("disable"); }

private:
  void send(const char* command) {
    if (!ctl_) return;
    std::fprintf(ctl_, "%s\n", command);
    std::fflush(ctl_);
    char ack[16];
    if (!std::fgets(ack, sizeof ack, ack_)) throw std::runtime_error("perf control: no ack");
  }
  std::FILE* ctl_ = nullptr;
  std::FILE* ack_ = nullptr;
};

PerfControl& perf() {
  static PerfControl control;
  return control;
}

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// One timed iteration: runs work with perf recording (SPALL_BENCH_PERF_CONTROL) and the clock
// around it only, sets the iteration's manual time and returns it in seconds.
template <class Work> double timedIteration(benchmark::State& st, Work&& work) {
  perf().enable();
  const auto t0 = Clock::now();
  work();
  const auto t1 = Clock::now();
  perf().disable();
  st.SetIterationTime(seconds(t0, t1));
  return seconds(t0, t1);
}

void sizeCounters(benchmark::State& st, const Fixture& f, int threads) {
  st.counters["particles"] = static_cast<double>(f.scene.bodies.size());
  st.counters["bonds"] = static_cast<double>(f.scene.bonds.size());
  st.counters["threads"] = threads;
}

// ---------------------------------------------------------------------------------------------
// Force engines alone, at the committed state.

// Times one force engine's addForces at the committed state; returns the seconds per evaluation.
template <class E> double timeForceEngine(benchmark::State& st, Fixture*& fxOut) {
  const int threads = static_cast<int>(st.range(1));
  ThreadLimit limit(threads);
  Fixture& fx = fixture(static_cast<int>(st.range(0)), Kind::Rk4);
  fx.restore();
  Scene& s = fx.scene;
  auto& engine = fx.engine<E>();
  std::vector<Vec3> f(s.bodies.size(), Vec3::Zero());
  const State state{s.bodies.x.data(), s.bodies.v.data(), s.time};
  engine.addForces(s, state, f.data()); // untimed: first touches (see runSteps)
  double total = 0;
  for (auto _ : st) {
    total += timedIteration(st, [&] { engine.addForces(s, state, f.data()); });
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(f.data());
  sizeCounters(st, fx, threads);
  fxOut = &fx;
  const double perEval = total / static_cast<double>(st.iterations());
  st.counters["ms_per_eval"] = 1e3 * perEval;
  return perEval;
}

void BM_BondForce(benchmark::State& st) {
  Fixture* fx = nullptr;
  const double t = timeForceEngine<BondForce>(st, fx);
  st.counters["ns_per_bond"] = 1e9 * t / static_cast<double>(fx->scene.bonds.size());
}

void BM_HertzLaw(benchmark::State& st) {
  Fixture* fx = nullptr;
  const double t = timeForceEngine<HertzLaw>(st, fx);
  st.counters["candidates"] = static_cast<double>(fx->scene.contacts.size());
  st.counters["overlapping"] = static_cast<double>(fx->overlapping);
  const auto evaluated = static_cast<double>(fx->engine<HertzLaw>().evaluatedPairs());
  st.counters["evaluated"] = evaluated;
  if (evaluated > 0) st.counters["ns_per_evaluated"] = 1e9 * t / evaluated;
}

// ---------------------------------------------------------------------------------------------
// Full steps. The state is restored (untimed) before every timed step.

void runSteps(benchmark::State& st, Kind kind) {
  const int threads = static_cast<int>(st.range(1));
  ThreadLimit limit(threads);
  Fixture& fx = fixture(static_cast<int>(st.range(0)), kind);
  Scene& s = fx.scene;
  // One untimed step first: the first step after setup touches the integrator's and the engines'
  // work arrays for the first time (page faults: about 150 MB at 1M particles, as long as a
  // step), a cost of a run's start, not of a step. The 1M row times only 3 steps.
  fx.restore();
  s.step();
  double total = 0, breaks = 0;
  for (auto _ : st) {
    fx.restore();
    total += timedIteration(st, [&] { s.step(); });
    breaks += static_cast<double>(s.ruptures.size());
  }
  fx.restore();
  const double iters = static_cast<double>(st.iterations());
  sizeCounters(st, fx, threads);
  st.counters["ms_per_step"] = 1e3 * total / iters;
  st.counters["ns_per_particle_step"] =
      1e9 * total / (iters * static_cast<double>(s.bodies.size()));
  st.counters["breaks_per_step"] = breaks / iters;
  st.counters["broken_fraction"] = breaks / iters / static_cast<double>(s.bonds.size());
  st.counters["candidates"] = static_cast<double>(s.contacts.size());
  st.counters["overlapping"] = static_cast<double>(fx.overlapping);
  st.counters["dt_s"] = s.dt;
}

void BM_Rk4Step(benchmark::State& st) {
  runSteps(st, Kind::Rk4);
}
void BM_VerletStep(benchmark::State& st) {
  runSteps(st, Kind::Verlet);
}
void BM_Rk4StepBreak(benchmark::State& st) {
  runSteps(st, Kind::Break);
}

// The breaking and the intact RK4 step alternately, one of each per iteration: their ratio from
// the same seconds of the machine. BM_Rk4Step and BM_Rk4StepBreak run a minute apart, and the
// speed of the shared machine drifts by more than the cost of the ruptures in that time.
void BM_Rk4BreakOverIntact(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(1));
  ThreadLimit limit(threads);
  Fixture* fx[2] = {&fixture(static_cast<int>(st.range(0)), Kind::Rk4),
                    &fixture(static_cast<int>(st.range(0)), Kind::Break)};
  for (Fixture* f : fx) f->restore(), f->scene.step(); // untimed (runSteps)
  std::vector<double> times[2];
  for (auto _ : st) {
    double total = 0;
    for (int k = 0; k < 2; ++k) {
      fx[k]->restore();
      const auto t0 = Clock::now();
      fx[k]->scene.step();
      const double t = std::chrono::duration<double>(Clock::now() - t0).count();
      times[k].push_back(t);
      total += t;
    }
    st.SetIterationTime(total);
  }
  for (Fixture* f : fx) f->restore();
  for (auto& v : times) std::sort(v.begin(), v.end());
  sizeCounters(st, *fx[0], threads);
  const double intact = times[0][times[0].size() / 2], broken = times[1][times[1].size() / 2];
  st.counters["intact_ms"] = 1e3 * intact;
  st.counters["breaking_ms"] = 1e3 * broken;
  st.counters["breaking_over_intact"] = broken / intact; // of the medians
}

void BM_ColliderRebuild(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(1));
  ThreadLimit limit(threads);
  Fixture& fx = fixture(static_cast<int>(st.range(0)), st.range(2) ? Kind::Thrown : Kind::Rk4);
  auto& collider = fx.engine<Collider>();
  fx.restore();
  double total = 0;
  for (auto _ : st) {
    total += timedIteration(st, [&] { collider.rebuild(fx.scene); });
  }
  sizeCounters(st, fx, threads);
  st.counters["ms_per_rebuild"] = 1e3 * total / static_cast<double>(st.iterations());
  st.counters["candidates"] = static_cast<double>(fx.scene.contacts.size());
  st.counters["occupied_cells"] = static_cast<double>(collider.occupiedCells());
}

// BondForce::step at the stretched block's committed state: the ruptures of BM_Rk4StepBreak's step
// (those the positions after setup give), found and committed, without the force evaluations.
void BM_RuptureCommit(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(1));
  ThreadLimit limit(threads);
  Fixture& fx = fixture(static_cast<int>(st.range(0)), Kind::Break);
  auto& engine = fx.engine<BondForce>();
  fx.restore();
  engine.step(fx.scene); // untimed: first touches (see runSteps)
  double total = 0, breaks = 0;
  for (auto _ : st) {
    fx.restore();
    total += timedIteration(st, [&] { engine.step(fx.scene); });
    breaks += static_cast<double>(fx.scene.ruptures.size());
  }
  fx.restore();
  sizeCounters(st, fx, threads);
  st.counters["ms_per_commit"] = 1e3 * total / static_cast<double>(st.iterations());
  st.counters["breaks_per_commit"] = breaks / static_cast<double>(st.iterations());
  st.counters["ns_per_rupture"] = 1e9 * total / breaks;
}

// RuptureLog::step on the events of BM_RuptureCommit's commit: formatting and writing their rows.
void BM_RuptureLog(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(1));
  ThreadLimit limit(threads);
  Fixture& fx = fixture(static_cast<int>(st.range(0)), Kind::Break);
  Scene& s = fx.scene;
  fx.restore();
  fx.engine<BondForce>().step(s);
  const std::string dir = s.outputDir;
  s.outputDir = (std::filesystem::temp_directory_path() / "spall_bench_rupture_log").string();
  std::filesystem::create_directories(s.outputDir);
  Config cfg;
  Params p(cfg, "rupture_log");
  double total = 0;
  for (auto _ : st) {
    auto log = Registry::global().create("rupture_log", p);
    Ruptures events;
    std::swap(events, s.ruptures); // the log starts before them
    log->setup(s);
    std::swap(events, s.ruptures);
    total += timedIteration(st, [&] { log->step(s); });
  }
  const double rows = static_cast<double>(s.ruptures.size());
  std::filesystem::remove_all(s.outputDir);
  s.outputDir = dir;
  fx.restore();
  sizeCounters(st, fx, threads);
  st.counters["rows"] = rows;
  st.counters["ns_per_row"] = 1e9 * total / static_cast<double>(st.iterations()) / rows;
}

// ---------------------------------------------------------------------------------------------
// Memory: resident set growth from building the 49^3 RK4 scene and running a few steps.

struct ProcMem {
  double rssKiB = 0, hwmKiB = 0;
};

ProcMem procMem() {
  std::ifstream in("/proc/self/status");
  ProcMem m;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string key;
    double kib = 0;
    l >> key >> kib;
    if (key == "VmRSS:") m.rssKiB = kib;
    if (key == "VmHWM:") m.hwmKiB = kib;
  }
  return m;
}

// Resets VmHWM to the current RSS (Linux >= 4.0); false if the kernel refuses.
bool resetPeak() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

// Bytes of the items held (capacity = false) or of the allocation (capacity = true).
bool gCapacity = false;
template <class T> double bytes(const std::vector<T>& v) {
  return static_cast<double>((gCapacity ? v.capacity() : v.size()) * sizeof(T));
}

// From the array sizes. Scene arrays are read directly; the engines' private arrays are counted
// from their declarations in engines/*.hpp at size = number of items.
struct Footprint {
  double bodies = 0; // Bodies arrays
  double bodyEngines =
      0; // per-body engine arrays: Collider xAtBuild_, Rk4 xt_ vt_ dx_ dv_ f_, contact CSR starts
  double bonds = 0;      // Bonds arrays
  double bondEngine = 0; // BondForce::memoryBytes (general and lattice path arrays)
  double contacts = 0;   // Contacts pairs and gather entries, HertzLaw::memoryBytes
  double total() const { return bodies + bodyEngines + bonds + bondEngine + contacts; }
};

Footprint footprint(const Scene& s) {
  Footprint fp;
  const Bodies& b = s.bodies;
  const Bonds& bo = s.bonds;
  const Contacts& c = s.contacts;
  const double n = static_cast<double>(b.size()), v3 = sizeof(Vec3);
  fp.bodies = bytes(b.x) + bytes(b.v) + bytes(b.f) + bytes(b.x0) + bytes(b.m) + bytes(b.r) +
              bytes(b.material) + bytes(b.blocked) + bytes(b.group) + bytes(b.id);
  fp.bodyEngines = n * v3 + 5 * n * v3 + bytes(c.byBody.start);
  fp.bonds =
      bytes(bo.i) + bytes(bo.j) + static_cast<double>(bo.b0.memoryBytes()) + bytes(bo.intact);
  fp.bondEngine = static_cast<double>(s.find<BondForce>()->memoryBytes());
  fp.contacts = bytes(c.i) + bytes(c.j) + bytes(c.byBody.entry) +
                static_cast<double>(s.find<HertzLaw>()->memoryBytes());
  return fp;
}

void BM_Memory(benchmark::State& st) {
  const int sites = static_cast<int>(st.range(0));
  for (auto _ : st) {
    malloc_trim(0);
    const bool peakReset = resetPeak();
    const ProcMem before = procMem();
    const auto t0 = Clock::now();
    auto s = std::make_unique<Scene>();
    LatticeReport rep;
    buildScene(*s, rep, sites, Kind::Rk4);
    const auto t1 = Clock::now();
    constexpr int kSteps = 5;
    for (int k = 0; k < kSteps; ++k) s->step();
    const auto t2 = Clock::now();
    const ProcMem after = procMem();
    st.SetIterationTime(seconds(t0, t2));

    const double n = static_cast<double>(s->bodies.size()),
                 nb = static_cast<double>(s->bonds.size());
    const double rss = (after.rssKiB - before.rssKiB) * 1024,
                 peak = (after.hwmKiB - before.rssKiB) * 1024;
    gCapacity = true;
    const Footprint allocated = footprint(*s);
    gCapacity = false;
    const Footprint fp = footprint(*s);
    st.counters["particles"] = n;
    st.counters["bonds"] = nb;
    st.counters["candidates"] = static_cast<double>(s->contacts.size());
    st.counters["rss_MB"] = rss / 1e6;
    st.counters["peak_MB"] = peakReset ? peak / 1e6 : -1;
    st.counters["rss_bytes_per_particle"] = rss / n;
    st.counters["rss_bytes_per_bond"] = rss / nb;
    st.counters["peak_bytes_per_particle"] = peakReset ? peak / n : -1;
    st.counters["theory_MB"] = fp.total() / 1e6;
    st.counters["theory_bytes_per_particle"] = fp.total() / n;
    st.counters["theory_bytes_per_bond"] = fp.total() / nb;
    st.counters["allocated_MB"] =
        allocated.total() / 1e6; // vector capacities (untouched pages are not resident)
    st.counters["build_s"] = seconds(t0, t1);
    st.counters["setup_and_build_ms_per_particle"] = 1e3 * seconds(t0, t1) / n;
    const double nc = static_cast<double>(s->contacts.size());
    char label[256];
    std::snprintf(label, sizeof label,
                  "theory: bodies %.0f + engines %.0f B/particle, bonds %.0f + bond_force %.0f "
                  "B/bond, contacts+hertz %.0f B/candidate",
                  fp.bodies / n, fp.bodyEngines / n, fp.bonds / nb, fp.bondEngine / nb,
                  fp.contacts / nc);
    st.SetLabel(label);
  }
}

void sizesAndThreads(benchmark::internal::Benchmark* b) {
  // Threads innermost, so the 1- and 2-thread runs of a size are adjacent in time (ratios).
  b->ArgNames({"sites", "threads"})->Args({23, 1})->Args({23, 2})->Args({49, 1})->Args({49, 2});
  // Three repetitions with median and min: the machine may be shared, the median resists a
  // slow repetition and the min approximates the uncontended speed.
  b->UseManualTime()->Repetitions(3)->ComputeStatistics(
      "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

// The scaling row: about 1M particles, one repetition (a step takes about a second).
// The 49^3 block at 1 and 2 threads, 3 repetitions, in ms: the commit and log of its ruptures.
void ruptureBlock(benchmark::internal::Benchmark* b) {
  b->ArgNames({"sites", "threads"})->Args({49, 1})->Args({49, 2});
  b->UseManualTime()->Repetitions(3)->Unit(benchmark::kMillisecond)->MinTime(0.5);
}

void million(benchmark::internal::Benchmark* b) {
  b->ArgNames({"sites", "threads"})->Args({106, 1})->Args({106, 2});
  b->UseManualTime()->Repetitions(1)->Iterations(3);
}

} // namespace

// Registration order is run order: memory first, in a fresh process (no cached scenes yet).
BENCHMARK(BM_Memory)
    ->ArgName("sites")
    ->Arg(49)
    ->Arg(106)
    ->Iterations(1)
    ->Repetitions(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BondForce)->Apply(sizesAndThreads)->Unit(benchmark::kMicrosecond)->MinTime(0.3);
BENCHMARK(BM_HertzLaw)->Apply(sizesAndThreads)->Unit(benchmark::kMicrosecond)->MinTime(0.3);
BENCHMARK(BM_Rk4Step)->Apply(sizesAndThreads)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_VerletStep)->Apply(sizesAndThreads)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_Rk4StepBreak)->Apply(sizesAndThreads)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_Rk4BreakOverIntact)
    ->ArgNames({"sites", "threads"})
    ->Args({49, 1})
    ->Args({49, 2})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2);
BENCHMARK(BM_ColliderRebuild)
    ->ArgNames({"sites", "threads", "thrown"})
    ->ArgsProduct({{49}, {1, 2}, {0, 1}})
    ->UseManualTime()
    ->Repetitions(3)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);
BENCHMARK(BM_RuptureCommit)->Apply(ruptureBlock);
BENCHMARK(BM_RuptureLog)->Apply(ruptureBlock);
BENCHMARK(BM_VerletStep)->Apply(million)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Rk4Step)->Apply(million)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
