#pragma once
// One run of a sweep on disk. The scene executable writes into <name>.partial/; only a run that
// exited successfully with its summary.json is renamed to <name>/, so a directory under the
// final name is always complete, and a killed sweep leaves at most .partial directories, which
// the next sweep removes and runs again.
#include "SweepSpec.hpp"
#include <string>

namespace spall::sweep {

struct RunOutcome {
  bool ok = false;
  double wallSeconds = 0;
  std::string error; // the executable's last output line when it failed
};

std::string runDirectory(const Sweep& s, const RunSpec& r);
bool isFinished(const Sweep& s, const RunSpec& r);

// Runs the scene executable as a child process (killed with the sweep: PR_SET_PDEATHSIG) and
// renames its directory into place when it succeeded. Thread-safe; blocks until the run ends.
// rank (the MPI rank, 0 locally) is recorded in the run's sweep_run.json.
RunOutcome executeRun(const Sweep& s, const RunSpec& r, int rank = 0);

// Every run not finished yet is built by the executable without running (`--check`, `slots` at a
// time), so that a key or value the scene refuses stops the sweep before its first run. Throws
// ConfigError with the first failing run's error, naming the sweep file's line when it comes
// from the sweep's [set] or axes.
void checkRuns(const Sweep& s, int slots);

// Creates sweep.output and its parents; ConfigError (one line) if it cannot be a directory.
void createOutput(const Sweep& s);

} // namespace spall::sweep
