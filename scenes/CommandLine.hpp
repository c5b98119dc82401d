#pragma once
// Command line shared by the scene executables (parsed by cli/Options, like every executable's):
//   <exe> [scene.ini]... [--set section.key=value]... [--threads N] [--plugin lib.so]...
//         [--preset NAME] [--list-engines [--json]] [--resume RUN_DIR] [--check] [--help]
// The configuration is the executable's embedded default, then the scene files in order, then
// --set; with --resume, the configuration stored in RUN_DIR/checkpoint.bin.
#include "cli/Options.hpp"
#include "core/Config.hpp"
#include "core/Runner.hpp"
#include <functional>
#include <map>
#include <string>

namespace spall {

struct CommandLine {
  Config config;
  RunOptions options;
  bool stop = false;  // --help or --list-engines handled; exit 0
  bool check = false; // --check: build the scene to raise its configuration errors, then exit 0
};

// How the executable's embedded INI text combines with a scene file given on the command line.
enum class Defaults {
  Underlay,  // the file overrides the defaults key by key (scene executables)
  WhenNoFile // a complete scene used only when no file is given (spall-run)
};

// Parses argv; throws ConfigError for bad arguments.
CommandLine parseCommandLine(int argc, char** argv, const std::string& usage,
                             const std::string& defaults, Defaults mode = Defaults::Underlay);

// For scene executables with named presets (INI texts layered over `base`): adds
// --preset NAME (default "default"; the choice is recorded as run.preset).
CommandLine parseCommandLine(int argc, char** argv, const std::string& usage,
                             const std::string& base,
                             const std::map<std::string, std::string>& presets);

// The whole of a scene executable: parses the command line (with `presets` layered over `base`,
// or without presets `base` as the scene when no file is given), lets `adapt` adjust the
// configuration, runs it (core/Runner), writes summary.json and prints the report.
int runScene(const char* exe, int argc, char** argv, const std::string& usage,
             const std::string& base, const std::map<std::string, std::string>* presets,
             const std::function<void(Config&)>& adapt = {});

} // namespace spall
