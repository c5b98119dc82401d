#include "core/Runner.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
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
    : cfg_(cfg), progress_(opt.progress), overwrite_(opt.overwrite) {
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
  steps_ = run.integer("steps", 1000, Range::closed(1, kMaxSteps),
                       "number of time steps (if duration not given)");
  if (cfg.has("run.duration"))
    duration_ = run.real("duration", 0, Range::positive(), "simulated time [s]; overrides steps");
  run.text("preset", "", "preset of the scene executable (set by --preset)");
  progress_ = progress_ && run.boolean("progress", true, "progress line on a terminal");
  auto plugins = run.words("plugins", "", "plugin libraries to load (paths)");
  plugins.insert(plugins.end(), opt.plugins.begin(), opt.plugins.end());
  for (const auto& p : plugins) reg.loadPlugin(p);
  build_ = buildScene(cfg, scene_, seed_, reg);
  refuseFinishedRun(scene_.outputDir, overwrite_);
}

void Runner::execute() {
  dir_.emplace(scene_.outputDir, overwrite_);
  const auto t0 = std::chrono::steady_clock::now();
  std::int64_t total = 0;
  try {
    scene_.setup();
    total = duration_ ? stepsFor(*duration_, scene_.dt) : steps_;
  } catch (...) { // a setup error leaves no run directory behind
    scene_ = Scene();
    dir_->discardIfNew();
    throw;
  }
  const bool tty = progress_ && ::isatty(2);
  auto lastPrint = t0;
  while (scene_.stepIndex < total && !scene_.stopRequested()) {
    scene_.step();
    const auto now = std::chrono::steady_clock::now();
    if (tty && now - lastPrint > std::chrono::milliseconds(500)) {
      lastPrint = now;
      const double el = std::chrono::duration<double>(now - t0).count();
      const double eta = el / static_cast<double>(scene_.stepIndex) *
                         static_cast<double>(total - scene_.stepIndex);
      std::fprintf(stderr, "\rstep %lld/%lld  t %.4g s  broken %zu  %s ETA %.0f s   ",
                   static_cast<long long>(scene_.stepIndex), static_cast<long long>(total),
                   scene_.time, scene_.ruptures.size(),
                   progressExtra ? progressExtra(scene_).c_str() : "", eta);
    }
  }
  if (tty) std::fprintf(stderr, "\n");
  scene_.finish();
  wall_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeFinalCsv(scene_, scene_.outputDir + "/final.csv");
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

void Runner::writeSummary(const std::map<std::string, std::string>& extra) const {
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
  std::vector<std::string> files;
  if (dir_)
    for (const auto& f : dir_->files()) files.push_back(json::quote(f));
  out["files"] = json::array(files);
  out["stop_reason"] = json::quote(scene_.stopRequested() ? scene_.stopReason() : "completed");
  for (const auto& e : scene_.engines()) e->reportSummary(scene_, out);
  for (const auto& [k, v] : extra) out[k] = v;
  // Written last: its presence marks the run as finished.
  writeFileAtomically(scene_.outputDir + "/" + kCompletionMarker, json::object(out) + "\n");
}

} // namespace spall
