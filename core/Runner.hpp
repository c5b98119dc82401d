#pragma once
// One run of a scene described by a configuration: builds it, runs it with a progress line, and
// writes final.csv and summary.json (every parameter, seed, version, git hash, wall time) next to
// the engines' own outputs. All configuration errors are raised by the constructor, before the
// output directory is touched.
#include "core/Config.hpp"
#include "core/Parallel.hpp"
#include "core/RunDirectory.hpp"
#include "core/SceneFile.hpp"
#include "core/Stability.hpp"
#include <functional>
#include <map>
#include <memory>

namespace spall {

// Limits on derived counts, so a typo cannot wrap an integer or request an endless run.
inline constexpr double kMaxThreads = 4096;
inline constexpr double kMaxSteps = 1e12;

struct RunOptions {
  int threads = 0;                  // 0: all cores
  std::vector<std::string> plugins; // extra plugin libraries (--plugin)
  bool progress = true;             // progress line on a terminal
  bool overwrite = false;           // replace a finished run in run.output (--overwrite)
  std::string resume{};             // run directory to continue from its checkpoint (--resume)
  // The configuration as given, before an executable derived keys from it (stored in the
  // checkpoint, so a resumed run derives them again); empty: the configuration itself.
  std::vector<std::pair<std::string, std::string>> input{};
};

// Parameters a resumed run may change (how long, how fast, where); every other parameter must
// equal the checkpoint's.
bool changeableOnResume(const std::string& key);

class Runner {
public:
  Runner(Config& cfg, const RunOptions& opt, Registry& reg = Registry::global());
  Scene& scene() { return scene_; }
  const BuildReport& build() const { return build_; }
  const std::string& outputDir() const { return scene_.outputDir; }
  // setup (and, with --resume, the checkpoint's state), steps until run.steps / run.duration or a
  // stop request (run.steps = until_stop: the stop request only) with checkpoints on the way,
  // finish, final.csv.
  void execute();
  // summary.json: parameters, run facts, the generators' and engines' reports.
  void writeSummary() const;
  // The report on stdout: "<exe>: steps, time, bodies, broken bonds, wall time (why it ended)",
  // the generators' notes, every engine's report lines, and where the results are.
  void printReport(const std::string& exe) const;
  double wallSeconds() const { return wall_; }

private:
  void checkStability(bool beforeCheckpoint);
  void writeCheckpointNow();
  void resume();
  Config& cfg_;
  std::unique_ptr<ThreadLimit> threads_;
  Scene scene_;
  BuildReport build_;
  std::int64_t steps_ = 0;
  bool untilStop_ = false; // run.steps = until_stop
  std::optional<double> duration_;
  std::uint64_t seed_ = 0;
  bool progress_;
  bool overwrite_;
  std::optional<RunDirectory> dir_;
  double wall_ = 0;
  std::string resume_; // run directory to continue, or empty
  std::vector<std::pair<std::string, std::string>> input_;
  std::int64_t checkpointInterval_ = 0;
  double checkpointWall_ = 0;
  bool checkpointAtEnd_ = true;
  KineticRunaway runaway_;
  bool energyGuard_ = true; // run.energy_guard
  EnergyCreation creation_;
  std::string lastCheckpoint_; // path and step of the last checkpoint written, for the guard
  std::int64_t checkpoints_ = 0, checkpointBytes_ = 0, resumedFrom_ = -1;
  double checkpointSeconds_ = 0; // wall time spent writing checkpoints
};

void writeFinalCsv(const Scene& s, const std::string& path);

} // namespace spall
