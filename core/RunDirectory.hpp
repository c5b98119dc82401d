#pragma once
// A run directory and its completion marker. summary.json is written last and names every file
// of the run ("files"); a directory without it holds an interrupted (or still running) run and
// every tool that reads results reports it as incomplete. A finished run is never replaced
// silently: a rerun into it is refused unless overwrite is asked for, which moves the marker
// aside first (so an interrupted overwrite is incomplete too), then the old run's files. They are
// deleted once the new run's setup succeeds, and put back if it fails: a scene that is refused at
// setup leaves the finished run as it was.
#include <string>
#include <vector>

namespace spall {

inline constexpr const char* kCompletionMarker = "summary.json";

bool isFinishedRun(const std::string& dir);
// Throws ConfigError if dir holds a finished run and overwrite is false (nothing is touched).
void refuseFinishedRun(const std::string& dir, bool overwrite);

class RunDirectory {
public:
  // Creates dir (remembering whether it existed), clears a finished run if overwrite, and
  // removes temporary files left by processes that no longer exist. resume: dir holds the run
  // being continued (--resume): its marker is removed (the run is unfinished again) and its files
  // are kept and count as this run's.
  RunDirectory(std::string dir, bool overwrite, bool resume = false);
  // After a failure before the first step: removes the directory if this run created it, or
  // removes this run's files and puts back the finished run it was to replace.
  void abandon();
  // The run's setup succeeded: the replaced run's files are deleted.
  void dropReplaced();
  // The files this process committed under the directory, relative to it (sorted).
  std::vector<std::string> files() const;
  const std::string& path() const { return dir_; }

private:
  std::string dir_;
  bool created_ = false;
  std::string aside_; // the replaced run's files until dropReplaced or abandon ("" if none)
};

} // namespace spall
