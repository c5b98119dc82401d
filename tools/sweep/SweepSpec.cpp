#include "SweepSpec.hpp"
#include "core/Config.hpp"
#include "core/Error.hpp"
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <thread>

namespace fs = std::filesystem;

namespace spall::sweep {
namespace {

// Axis values: whitespace- or comma-separated, or '|'-separated when a value has spaces itself
// (a vector such as lattice.size).
std::vector<std::string> splitValues(Config& cfg, const std::string& key) {
  const std::string text = cfg.text(key, "", "list of values");
  if (text.find('|') == std::string::npos) return cfg.words(key, "", "list of values");
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t bar = text.find('|', start);
    std::string v = text.substr(start, bar == std::string::npos ? std::string::npos : bar - start);
    v.erase(0, v.find_first_not_of(" \t"));
    v.erase(v.find_last_not_of(" \t") + 1);
    if (v.empty()) cfg.fail(key, "empty value between '|' separators");
    out.push_back(v);
    if (bar == std::string::npos) return out;
    start = bar + 1;
  }
}

double number(Config& cfg, const std::string& key, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size()) cfg.fail(key, "'" + v + "' is not a number");
  return x;
}

// "sweep.ini:12: axes.lattice.radius"
std::string where(const Config& cfg, const std::string& fileKey) {
  return cfg.origin(fileKey) + ": " + fileKey;
}

void addAxis(Sweep& s, Config& cfg, const std::string& fileKey, const std::string& sceneKey,
             const std::string& label, const Range* range = nullptr) {
  Axis a{sceneKey, label, splitValues(cfg, fileKey), where(cfg, fileKey)};
  if (a.values.empty()) cfg.fail(fileKey, "empty axis (give at least one value)");
  std::set<std::string> seen;
  for (const auto& v : a.values) {
    if (!seen.insert(v).second) cfg.fail(fileKey, "value '" + v + "' is listed twice");
    if (range && !range->contains(number(cfg, fileKey, v)))
      cfg.fail(fileKey, v + " is out of range (must be " + range->describe() + ")");
  }
  s.axes.push_back(std::move(a));
}

// Scene executables live next to spall-sweep when installed, in the build tree's scenes/
// otherwise; a name with a '/' is a path.
std::string resolveExecutable(Config& cfg, const std::string& name, const std::string& selfExe) {
  std::vector<fs::path> candidates;
  if (name.find('/') != std::string::npos) {
    candidates.push_back(name);
  } else {
    candidates.push_back(fs::path(selfExe).parent_path() / name);
    candidates.push_back(fs::path(SPALL_SWEEP_SCENES_DIR) / name);
  }
  for (const auto& c : candidates)
    if (fs::is_regular_file(c)) return fs::absolute(c).lexically_normal().string();
  cfg.fail("sweep.executable",
           "'" + name + "' not found (looked in " + candidates.front().parent_path().string() +
               (candidates.size() > 1 ? " and " SPALL_SWEEP_SCENES_DIR : "") + ")");
}

// Run directory names say what the run is: porosity-0.15_p_max-3e-3_seed-2, or the case's name
// first: elastic_dense_seed-2.
std::string runName(const std::vector<Axis>& axes, const std::vector<std::string>& values) {
  std::string name;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    std::string v = values[k];
    for (char& c : v)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '+' && c != '-') c = '-';
    name += (k ? "_" : "") + (axes[k].key == kCaseAxis ? values[k] : axes[k].label + "-" + v);
  }
  return name;
}

// [case.NAME] sections: each case is a set of scene keys; the cases are the outermost axis.
// Keys of a section are "case.NAME.section.key": NAME is the text up to the next '.'.
void addCases(Sweep& s, Config& cfg) {
  std::vector<std::pair<long, std::string>> names; // by line: the cases run in file order
  for (const auto& key : cfg.keysInSection("case")) {
    const auto dot = key.find('.');
    const std::string name = key.substr(0, dot), sceneKey = key.substr(dot + 1);
    const std::string fileKey = "case." + key;
    if (dot == std::string::npos || sceneKey.find('.') == std::string::npos)
      cfg.fail(fileKey, "expected [case.NAME] with scene keys section.key (a case name has "
                        "letters, digits, '_', '+' or '-', no '.')");
    for (char c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '+' && c != '-')
        cfg.fail(fileKey, "case name '" + name + "': use letters, digits, '_', '+' or '-'");
    if (sceneKey == "run.output") cfg.fail(fileKey, "each run's directory is set by the sweep");
    const std::string origin = cfg.origin(fileKey); // "sweep.ini:12"
    if (!s.cases.count(name))
      names.emplace_back(std::stol(origin.substr(origin.rfind(':') + 1)), name);
    s.cases[name].push_back(
        {sceneKey, cfg.text(fileKey, "", "value for the case's runs"), where(cfg, fileKey)});
  }
  if (names.empty()) return;
  std::sort(names.begin(), names.end());
  Axis a{kCaseAxis, kCaseAxis, {}, "[case.NAME] sections"};
  for (const auto& [line, name] : names) a.values.push_back(name);
  s.axes.push_back(std::move(a));
}

void enumerateRuns(Sweep& s, const std::string& file) {
  std::vector<std::size_t> digit(s.axes.size(), 0);
  std::set<std::string> names;
  for (std::size_t index = 0;; ++index) {
    RunSpec r;
    r.index = index;
    for (std::size_t k = 0; k < s.axes.size(); ++k) r.values.push_back(s.axes[k].values[digit[k]]);
    r.name = runName(s.axes, r.values);
    if (!names.insert(r.name).second)
      throw ConfigError(file + ": two runs would share the directory '" + r.name +
                        "' (axis values that differ only in punctuation)");
    s.runs.push_back(std::move(r));
    std::size_t k = s.axes.size();
    while (k > 0 && ++digit[k - 1] == s.axes[k - 1].values.size()) digit[--k] = 0;
    if (k == 0) return;
  }
}

} // namespace

std::vector<std::size_t> Sweep::groupAxes() const {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < axes.size(); ++k)
    if (axes[k].key != "run.seed") out.push_back(k);
  return out;
}

std::vector<Setting> Sweep::settings(const RunSpec& run) const {
  std::vector<Setting> out = fixed;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    if (axes[k].key == kCaseAxis) {
      const auto& c = cases.at(run.values[k]);
      out.insert(out.end(), c.begin(), c.end());
    } else {
      out.push_back({axes[k].key, run.values[k], axes[k].from});
    }
  }
  return out;
}

std::vector<std::string> Sweep::command(const RunSpec& run, const std::string& outputDir) const {
  std::vector<std::string> cmd{executable};
  if (!scene.empty()) cmd.push_back(scene);
  if (!preset.empty()) cmd.insert(cmd.end(), {"--preset", preset});
  cmd.insert(cmd.end(), {"--threads", std::to_string(threads), "--no-progress"});
  for (const auto& x : settings(run)) cmd.insert(cmd.end(), {"--set", x.key + "=" + x.value});
  cmd.insert(cmd.end(), {"--set", "run.output=" + outputDir});
  return cmd;
}

Sweep readSweep(const std::string& path, const std::string& selfExe) {
  Config cfg = Config::fromFile(path);
  Sweep s;
  s.file = path;
  s.executable = resolveExecutable(
      cfg, cfg.text("sweep.executable", "spall-nanoindent", "scene executable"), selfExe);
  s.scene = cfg.text("sweep.scene", "", "scene file given to the executable (optional)");
  s.preset = cfg.text("sweep.preset", "", "preset of the executable (optional)");
  if (!cfg.has("sweep.output"))
    throw ConfigError(path + ": sweep.output: required value missing (output directory)");
  s.output = cfg.text("sweep.output", "", "output directory");
  s.threads = static_cast<int>(
      cfg.integer("sweep.threads", 1, Range::closed(1, kMaxCount), "threads per run"));
  const auto jobs = cfg.realOrAuto("sweep.jobs", Range::closed(1, kMaxCount),
                                   "concurrent runs on one machine (auto: cores / threads)");
  s.jobs = jobs ? static_cast<int>(*jobs) : 0;

  addCases(s, cfg);
  const Range porosity = Range::halfOpen(0, 1), load = Range::positive();
  if (cfg.has("sweep.porosity"))
    addAxis(s, cfg, "sweep.porosity", "lattice.porosity", "porosity", &porosity);
  if (cfg.has("sweep.p_max")) addAxis(s, cfg, "sweep.p_max", "indenter_load.p_max", "p_max", &load);
  for (const auto& key : cfg.keysInSection("axes")) {
    if (key == "lattice.porosity" || key == "indenter_load.p_max" || key == "run.seed" ||
        key == "run.output")
      cfg.fail("axes." + key, "set this axis with porosity, p_max or seeds in [sweep]");
    addAxis(s, cfg, "axes." + key, key, key.substr(key.rfind('.') + 1));
  }
  if (cfg.has("sweep.seeds") && cfg.has("sweep.seed_list"))
    cfg.fail("sweep.seed_list", "give either seeds (a count) or seed_list, not both");
  if (cfg.has("sweep.seed_list")) {
    const Range seedRange = Range::nonNegative();
    addAxis(s, cfg, "sweep.seed_list", "run.seed", "seed", &seedRange);
  } else if (s.cases.empty() || cfg.has("sweep.seeds")) { // cases may set run.seed themselves
    const auto n = cfg.integer("sweep.seeds", 1, Range::closed(1, 1e6), "number of seeds (1..n)");
    Axis a{"run.seed", "seed", {}, where(cfg, "sweep.seeds")};
    for (std::int64_t k = 1; k <= n; ++k) a.values.push_back(std::to_string(k));
    s.axes.push_back(std::move(a));
  }
  auto notAnAxis = [&](const std::string& fileKey, const std::string& key) {
    for (const auto& a : s.axes)
      if (a.key == key) cfg.fail(fileKey, "also an axis of the sweep");
  };
  for (const auto& [name, settings] : s.cases)
    for (const auto& x : settings) notAnAxis("case." + name + "." + x.key, x.key);
  for (const auto& key : cfg.keysInSection("set")) {
    if (key == "run.output") cfg.fail("set.run.output", "each run's directory is set by the sweep");
    notAnAxis("set." + key, key);
    s.fixed.push_back(
        {key, cfg.text("set." + key, "", "value for every run"), where(cfg, "set." + key)});
  }
  cfg.checkAllUsed();
  enumerateRuns(s, path);
  return s;
}

} // namespace spall::sweep
