#include "core/Runner.hpp"
#include "core/AtomicFile.hpp"
#include "core/Checkpoint.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Stability.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <spall/Version.hpp>
#include <unistd.h>

namespace spall {

namespace {
// Steps covering `duration`, checked before the cast: a huge ratio must not wrap, and a duration
// shorter than one step must not run 0 steps and report "completed".
std::int64_t stepsFor(double duration, double dt) {
  const double n = std::ceil(duration / dt - 1e-9);
  char buf[200];
  if (!(n >= 1) || !(n <= kMaxSteps)) {
    std::snprintf(buf, sizeof buf,
                  "run.duration: %.6g s at dt = %.6g s gives %.3g steps (must be 1 to %.3g)",
                  duration, dt, duration / dt, kMaxSteps);
    throw ConfigError(buf);
  }
  return static_cast<std::int64_t>(n);
}
} // namespace

Runner::Runner(Config& cfg, const RunOptions& opt, Registry& reg)
    : cfg_(cfg), progress_(opt.progress), overwrite_(opt.overwrite), resume_(opt.resume),
      input_(opt.input.empty() ? cfg.given() : opt.input) {
  Params run(cfg, "run");
  const int threads =
      static_cast<int>(run.integer("threads", opt.threads, Range::closed(0, kMaxThreads),
                                   "worker threads (0: all cores; --threads "
                                   "overrides)"));
  threads_ = std::make_unique<ThreadLimit>(opt.threads > 0 ? opt.threads : threads);
  seed_ = static_cast<std::uint64_t>(run.integer("seed", 1, Range::nonNegative(), "random seed"));
  scene_.rng = Rng(seed_);
  scene_.outputDir =
      run.text("output", "out/run", "output directory (created; files in it are replaced)");
  const char* stepsDoc = "number of time steps (if duration not given), or until_stop: until an "
                         "engine ends the run (e.g. indenter_stop at the end of the schedule)";
  untilStop_ = cfg.value("run.steps") == "until_stop";
  if (untilStop_)
    run.text("steps", "1000", stepsDoc);
  else
    steps_ = run.integer("steps", 1000, Range::closed(1, kMaxSteps), stepsDoc);
  if (cfg.has("run.duration"))
    duration_ = run.real("duration", 0, Range::positive(), "simulated time [s]; overrides steps");
  run.text("preset", "", "preset of the scene executable (set by --preset)");
  checkpointInterval_ = run.integer("checkpoint_interval", 0, Range::nonNegative(),
                                    "steps between checkpoints (0: none by step count)");
  checkpointWall_ = run.real("checkpoint_wall", 1800, Range::nonNegative(),
                             "wall-clock seconds between checkpoints (0: none by time); "
                             "writing one never changes the results");
  checkpointAtEnd_ = run.boolean("checkpoint", true, "write a checkpoint at the end of the run");
  energyGuard_ = run.boolean("energy_guard", true,
                             "stop a run whose energy balance rises by more than the energy it "
                             "was given (a step past the stable limit); off for engines whose "
                             "energy is not in the ledger");
  progress_ = progress_ && run.boolean("progress", true, "progress line on a terminal");
  auto plugins = run.words("plugins", "", "plugin libraries to load (paths)");
  plugins.insert(plugins.end(), opt.plugins.begin(), opt.plugins.end());
  for (const auto& p : plugins) reg.loadPlugin(p);
  build_ = buildScene(cfg, scene_, seed_, reg);
  if (duration_) untilStop_ = false;
  const auto& engines = scene_.engines();
  if (untilStop_ &&
      std::none_of(engines.begin(), engines.end(), [](const auto& e) { return e->endsRun(); }))
    throw ConfigError("run.steps = until_stop, but no engine in engines.list ends the run (such "
                      "as indenter_stop): give a number of steps or run.duration");
  if (resume_.empty()) refuseFinishedRun(scene_.outputDir, overwrite_); // resuming: it continues
}

void Runner::execute() {
  dir_.emplace(scene_.outputDir, overwrite_, !resume_.empty());
  const auto t0 = std::chrono::steady_clock::now();
  std::int64_t total = 0;
  try {
    scene_.setup();
    if (!resume_.empty())
      resume();
    else if (energyGuard_)
      creation_.start(scene_.energy(), elasticEnergyScale(scene_));
    total = duration_ ? stepsFor(*duration_, scene_.dt) : steps_;
  } catch (...) { // a setup error leaves the directory as it was
    scene_ = Scene();
    dir_->abandon();
    throw;
  }
  dir_->dropReplaced();
  const bool tty = progress_ && ::isatty(2);
  auto lastPrint = t0;
  auto lastCheckpoint = t0;
  while ((untilStop_ || scene_.stepIndex < total) && !scene_.stopRequested()) {
    scene_.step();
    const auto now = std::chrono::steady_clock::now();
    const bool checkpoint =
        (checkpointInterval_ > 0 && scene_.stepIndex % checkpointInterval_ == 0) ||
        (checkpointWall_ > 0 &&
         std::chrono::duration<double>(now - lastCheckpoint).count() > checkpointWall_);
    checkStability(checkpoint);
    if (checkpoint) {
      writeCheckpointNow();
      lastCheckpoint = now;
    }
    if (tty && now - lastPrint > std::chrono::milliseconds(500)) {
      lastPrint = now;
      std::string extra;
      for (const auto& e : scene_.engines()) extra += e->progress(scene_);
      const double el = std::chrono::duration<double>(now - t0).count();
      const double eta = el / static_cast<double>(scene_.stepIndex) *
                         static_cast<double>(total - scene_.stepIndex);
      std::fprintf(stderr, "\rstep %lld", static_cast<long long>(scene_.stepIndex));
      if (!untilStop_) std::fprintf(stderr, "/%lld", static_cast<long long>(total));
      std::fprintf(stderr, "  t %.4g s  broken %zu  %s", scene_.time, scene_.ruptures.size(),
                   extra.c_str());
      if (!untilStop_) std::fprintf(stderr, "ETA %.0f s", eta);
      std::fprintf(stderr, "   ");
    }
  }
  if (tty) std::fprintf(stderr, "\n");
  // Before finish: a run resumed from here continues without the rows finish() adds.
  if (checkpointAtEnd_) writeCheckpointNow();
  scene_.finish();
  wall_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeFinalCsv(scene_, scene_.outputDir + "/final.csv");
}

// The guard runs after every step: a non-finite state, a kinetic-energy runaway or energy created
// from nothing ends the run (the energy is checked every EnergyCreation::window steps and before
// every checkpoint, so that the last checkpoint passed every check)
// with one line before exploded coordinates reach the collider or the outputs. The throw unwinds
// the scene, so no output is committed (time series are removed, no summary or final.csv).
void Runner::checkStability(bool beforeCheckpoint) {
  const Bodies& b = scene_.bodies;
  std::optional<Index> body = firstNonFinite(b);
  std::string what;
  if (body) {
    const Index k = *body;
    what = !b.x[k].allFinite() ? "position" : !b.v[k].allFinite() ? "velocity" : "force";
    what = "non-finite " + what + " of body " + std::to_string(b.id[k]);
  } else if (KineticRunaway::due(scene_.stepIndex) &&
             runaway_.check(scene_.stepIndex, scene_.kineticEnergy())) {
    Index fastest = 0; // the body with the largest kinetic energy
    for (std::size_t k = 1; k < b.size(); ++k)
      if (b.m[k] * b.v[k].squaredNorm() > b.m[fastest] * b.v[fastest].squaredNorm())
        fastest = static_cast<Index>(k);
    char buf[160];
    std::snprintf(
        buf, sizeof buf,
        "kinetic energy grew %.3g-fold since step %lld (largest: body %lld, |v| %.4g m/s)",
        runaway_.growth(), static_cast<long long>(runaway_.since()),
        static_cast<long long>(b.id[fastest]), b.v[fastest].norm());
    what = buf;
  } else if (energyGuard_ && (beforeCheckpoint || scene_.stepIndex % EnergyCreation::window == 0) &&
             creation_.check(scene_.energy())) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "energy created: the balance rose by %.4g J, %.3g times the %.4g J the run was "
                  "given (an engine's energy outside the ledger: run.energy_guard = false)",
                  creation_.created(), creation_.created() / creation_.given(), creation_.given());
    what = buf;
  } else {
    return;
  }
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "unstable run stopped at step %lld (t = %.6g s): %s; dt = %.4g s, stable dt "
                "estimate %.4g s at setup, %.4g s now; last good checkpoint: %s",
                static_cast<long long>(scene_.stepIndex), scene_.time, what.c_str(), scene_.dt,
                scene_.dtCritical, criticalTimeStep(scene_),
                lastCheckpoint_.empty() ? "none" : lastCheckpoint_.c_str());
  throw RunError(buf);
}

bool changeableOnResume(const std::string& key) {
  static const std::set<std::string> keys{
      "run.steps",  "run.duration",   "run.threads",         "run.progress",
      "run.output", "run.checkpoint", "run.checkpoint_wall", "run.checkpoint_interval"};
  return keys.count(key) != 0;
}

void Runner::writeCheckpointNow() {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string path = scene_.outputDir + "/checkpoint.bin";
  StateWriter runner;
  runner.put(runaway_, creation_);
  // Without the run directory: --resume names it, and a run's checkpoint does not depend on it.
  auto input = input_;
  std::erase_if(input, [](const auto& kv) { return kv.first == "run.output"; });
  auto effective = cfg_.effective();
  effective.erase("run.output");
  checkpointBytes_ =
      static_cast<std::int64_t>(writeCheckpoint(path, scene_, input, effective, runner.bytes()));
  checkpointSeconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++checkpoints_;
  lastCheckpoint_ = path + " (step " + std::to_string(scene_.stepIndex) + ")";
}

void Runner::resume() {
  const Checkpoint ck = Checkpoint::read(resume_ + "/checkpoint.bin");
  const auto& now = cfg_.effective();
  std::set<std::string> keys;
  for (const auto& [k, v] : ck.effective) keys.insert(k);
  for (const auto& [k, v] : now) keys.insert(k);
  for (const auto& k : keys) {
    const auto a = ck.effective.find(k), b = now.find(k);
    const std::string was = a == ck.effective.end() ? "(not set)" : a->second;
    const std::string is = b == now.end() ? "(not set)" : b->second;
    if (was != is && !changeableOnResume(k))
      throw ConfigError("--resume: " + k + " = " + is + " differs from the checkpoint's " + was +
                        " (a resumed run keeps its parameters; only run.steps, run.duration, "
                        "run.threads and the checkpoint settings may change)");
  }
  ck.restore(scene_);
  StateReader r(ck.runner.data(), ck.runner.size(), "checkpoint '" + ck.path + "', runner");
  r.get(runaway_, creation_);
  resumedFrom_ = scene_.stepIndex;
  lastCheckpoint_ = ck.path + " (step " + std::to_string(scene_.stepIndex) + ")";
}

void writeFinalCsv(const Scene& s, const std::string& path) {
  AtomicFile f(path);
  auto& o = f.stream();
  o << "id,x,y,z,vx,vy,vz,radius,material,fixed,fx,fy,fz\n";
  char buf[512];
  const Bodies& b = s.bodies;
  for (std::size_t k = 0; k < b.size(); ++k) {
    std::snprintf(buf, sizeof buf,
                  "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d,%.17g,%.17g,%.17g\n",
                  static_cast<long long>(b.id[k]), b.x[k].x(), b.x[k].y(), b.x[k].z(), b.v[k].x(),
                  b.v[k].y(), b.v[k].z(), b.r[k], b.material[k], b.blocked[k] == kBlockAll ? 1 : 0,
                  b.f[k].x(), b.f[k].y(), b.f[k].z());
    o << buf;
  }
  f.commit();
}

void Runner::writeSummary() const {
  std::map<std::string, std::string> params;
  for (const auto& [k, v] : cfg_.effective()) params[k] = json::quote(v);
  std::map<std::string, std::string> out = build_.summary;
  out["parameters"] = json::object(params);
  out["version"] = json::quote(kVersion);
  out["git"] = json::quote(kGitHash);
  out["seed"] = std::to_string(seed_);
  out["threads"] = std::to_string(ThreadLimit::active());
  out["steps"] = std::to_string(scene_.stepIndex);
  out["time_s"] = json::number(scene_.time);
  out["wall_time_s"] = json::number(wall_);
  out["bodies"] = std::to_string(scene_.bodies.size());
  out["ruptures"] = std::to_string(scene_.ruptures.size());
  out["broken_bonds"] = std::to_string(scene_.ruptures.size());
  std::vector<std::string> files;
  if (dir_)
    for (const auto& f : dir_->files()) files.push_back(json::quote(f));
  out["files"] = json::array(files);
  out["checkpoints"] = std::to_string(checkpoints_);
  out["checkpoint_bytes"] = std::to_string(checkpointBytes_);
  out["checkpoint_write_s"] = json::number(checkpointSeconds_);
  if (resumedFrom_ >= 0) out["resumed_from_step"] = std::to_string(resumedFrom_);
  out["stop_reason"] = json::quote(scene_.stopRequested() ? scene_.stopReason() : "completed");
  for (const auto& e : scene_.engines()) e->reportSummary(scene_, out);
  // Written last: its presence marks the run as finished.
  writeFileAtomically(scene_.outputDir + "/" + kCompletionMarker, json::object(out) + "\n");
}

void Runner::printReport(const std::string& exe) const {
  const Scene& s = scene_;
  std::printf("%s: %lld steps (%.4g ns), %zu bodies, %zu bonds broken, wall %.1f s (%s)\n",
              exe.c_str(), static_cast<long long>(s.stepIndex), s.time * 1e9, s.bodies.size(),
              s.ruptures.size(), wall_, s.stopRequested() ? s.stopReason().c_str() : "completed");
  for (const auto& note : build_.notes) std::printf("  %s\n", note.c_str());
  for (const auto& e : s.engines()) std::fputs(e->report(s).c_str(), stdout);
  std::printf("  results in %s\n", s.outputDir.c_str());
}

} // namespace spall
