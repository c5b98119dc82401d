#pragma once
// A parameter sweep read from an INI file (docs/sweeps.md): the base scene (executable, optional
// scene file, preset), the axes and the output directory. Every permutation of the axes is one
// run of the scene executable in its own directory.
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace spall::sweep {

// One --set of a run, with where the sweep file gives it: "sweep.ini:12: axes.lattice.radius".
struct Setting {
  std::string key, value, from;
};

inline const std::string kCaseAxis = "case"; // the axis of the [case.NAME] sections

struct Axis {
  std::string key;                 // scene key, e.g. lattice.porosity ("run.seed" for seeds;
                                   // kCaseAxis: the values are case names)
  std::string label;               // column and run-name label, e.g. porosity
  std::vector<std::string> values; // as written in the sweep file
  std::string from;                // where the sweep file gives the axis
};

struct RunSpec {
  std::size_t index = 0;
  std::string name;                // directory name under the sweep's output directory
  std::vector<std::string> values; // one per axis, in Sweep::axes order
};

inline constexpr int kMaxCount = 4096; // most threads per run, most runs at a time

struct Sweep {
  std::string file;           // the sweep file as given
  std::string executable;     // resolved path of the scene executable
  std::string scene;          // optional scene file passed to the executable
  std::string preset;         // optional --preset
  std::string output;         // output directory of the sweep
  int threads = 1;            // threads per run
  int jobs = 0;               // concurrent runs on one machine (0: cores / threads)
  std::vector<Setting> fixed; // [set]: the same for every run
  std::map<std::string, std::vector<Setting>> cases; // [case.NAME] sections by name
  std::vector<Axis> axes;                            // cases first, seeds last
  std::vector<RunSpec> runs;                         // every permutation, seeds innermost

  // Axes other than the seed: the statistics group runs by these.
  std::vector<std::size_t> groupAxes() const;
  // Every --set of a run in command-line order (later ones win): [set], its case, the axes.
  std::vector<Setting> settings(const RunSpec& run) const;
  // The executable's command line for one run writing into outputDir.
  std::vector<std::string> command(const RunSpec& run, const std::string& outputDir) const;
};

// Reads and checks a sweep file; throws ConfigError (one line) for any problem, before any run.
// selfExe is this program's path, used to find scene executables next to it.
Sweep readSweep(const std::string& path, const std::string& selfExe);

} // namespace spall::sweep
