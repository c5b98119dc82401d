#include "scenes/CommandLine.hpp"
#include "core/Checkpoint.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Registry.hpp"
#include <iostream>

namespace spall {

namespace po = cli::po;

namespace {
struct EngineDoc {
  std::string name, summary, stage;
  bool required = false; // construction with defaults failed: has required parameters
  std::vector<Config::Doc> params;
};

// Documents every engine by constructing it with defaults: the parameter records are what the
// engine's getters were told (default, type, range, choices, unit), so nothing is restated here.
std::vector<EngineDoc> documentEngines(const RunOptions& opt) {
  Registry& r = Registry::global();
  for (const auto& p : opt.plugins) r.loadPlugin(p);
  std::vector<EngineDoc> out;
  for (const auto& name : r.names()) {
    EngineDoc d{name, r.summary(name), "", false, {}};
    Config c;
    Params p(c, name);
    try {
      d.stage = stageName(r.create(name, p)->stage());
    } catch (const ConfigError&) {
      d.required = true;
    }
    for (auto doc : c.docs()) {
      doc.key = doc.key.substr(name.size() + 1);
      d.params.push_back(std::move(doc));
    }
    out.push_back(std::move(d));
  }
  return out;
}

void listEngines(const RunOptions& opt) {
  for (const auto& e : documentEngines(opt)) {
    std::cout << e.name << " - " << e.summary << (e.stage.empty() ? "" : " [" + e.stage + "]")
              << "\n";
    if (e.required) std::cout << "    (has required parameters)\n";
    for (const auto& d : e.params) {
      std::string facts = d.type;
      if (!d.unit.empty()) facts += ", " + d.unit;
      if (!d.range.empty()) facts += ", " + d.range;
      const char* lead = d.type == "groups" ? ", any of " : ", one of ";
      for (std::size_t k = 0; k < d.choices.size(); ++k) facts += (k ? "|" : lead) + d.choices[k];
      if (d.type == "groups") facts += ", or all";
      std::cout << "    " << d.key << " = " << (d.required ? "(required)" : d.def) << "    ; "
                << d.doc << " (" << facts << ")\n";
    }
  }
}

void listEnginesJson(const RunOptions& opt) {
  std::vector<std::string> engines;
  for (const auto& e : documentEngines(opt)) {
    std::vector<std::string> params;
    for (const auto& d : e.params) {
      std::vector<std::string> choices;
      for (const auto& c : d.choices) choices.push_back(json::quote(c));
      params.push_back(json::object({{"key", json::quote(d.key)},
                                     {"default", d.required ? "null" : json::quote(d.def)},
                                     {"required", d.required ? "true" : "false"},
                                     {"type", json::quote(d.type)},
                                     {"unit", json::quote(d.unit)},
                                     {"range", json::quote(d.range)},
                                     {"choices", json::array(choices)},
                                     {"doc", json::quote(d.doc)}}));
    }
    engines.push_back(json::object({{"name", json::quote(e.name)},
                                    {"summary", json::quote(e.summary)},
                                    {"stage", e.stage.empty() ? "null" : json::quote(e.stage)},
                                    {"parameters", json::array(params)}}));
  }
  std::cout << json::array(engines) << "\n";
}
} // namespace

namespace {
CommandLine parse(int argc, char** argv, const std::string& usage, const std::string& defaults,
                  Defaults mode, const std::map<std::string, std::string>* presets) {
  po::options_description desc("options");
  desc.add_options()("help,h", "print this help")(
      "set,s", po::value<std::vector<std::string>>()->composing(),
      "override a parameter: section.key=value")("threads,t", po::value<int>()->default_value(0),
                                                 "worker threads (0: all cores)")(
      "plugin,p", po::value<std::vector<std::string>>()->composing(),
      "load an engine plugin library")("list-engines", "list engines and their parameters")(
      "json", "with --list-engines: as JSON (name, summary, stage, parameters with key, default, "
              "type, unit, range, choices, doc)")("no-progress", "no progress line")(
      "overwrite", "replace a finished run in run.output (its files are removed first)")(
      "check", "check the configuration (build the scene, run nothing, write nothing) and exit")(
      "resume", po::value<std::string>(),
      "continue the run in RUN_DIR from its checkpoint (--set may change run.steps, "
      "run.duration, run.threads and the checkpoint settings)");
  if (presets)
    desc.add_options()("preset", po::value<std::string>()->default_value("default"),
                       "named preset");
  const po::variables_map vm = cli::parse(argc, argv, desc, "scene");
  const auto files = cli::positionals(vm, "scene");
  CommandLine cl;
  cl.options.threads = vm["threads"].as<int>();
  if (cl.options.threads < 0) throw ConfigError("--threads must be >= 0");
  cl.options.progress = !vm.count("no-progress");
  cl.options.overwrite = vm.count("overwrite") != 0;
  cl.check = vm.count("check") != 0;
  if (vm.count("plugin")) cl.options.plugins = vm["plugin"].as<std::vector<std::string>>();
  if (vm.count("help")) {
    std::cout << usage << "\n" << desc << "\n";
    cl.stop = true;
    return cl;
  }
  if (vm.count("json") && !vm.count("list-engines"))
    throw ConfigError("--json goes with --list-engines");
  if (vm.count("list-engines")) {
    vm.count("json") ? listEnginesJson(cl.options) : listEngines(cl.options);
    cl.stop = true;
    return cl;
  }
  const bool haveFile = !files.empty();
  if (vm.count("resume")) {
    if (haveFile || (presets && !vm["preset"].defaulted()))
      throw ConfigError("--resume continues a run with its own configuration: give no scene file "
                        "or --preset");
    const std::string dir = vm["resume"].as<std::string>();
    for (const auto& [k, v] : Checkpoint::read(dir + "/checkpoint.bin").config)
      cl.config.setValue(k, v, "checkpoint in " + dir);
    if (vm.count("set"))
      for (const auto& a : vm["set"].as<std::vector<std::string>>()) {
        Config one;
        one.set(a);
        const std::string key = one.given().front().first;
        if (!changeableOnResume(key))
          throw ConfigError("--resume: " + key +
                            " cannot change (only run.steps, run.duration, "
                            "run.threads and the checkpoint settings may)");
        cl.config.merge(one);
      }
    cl.config.setValue("run.output", dir, "--resume");
    cl.options.resume = dir;
    cl.options.input = cl.config.given();
    return cl;
  }
  if (mode == Defaults::Underlay || !haveFile)
    cl.config = Config::fromString(defaults, "built-in scene");
  if (presets) {
    const auto name = vm["preset"].as<std::string>();
    const auto it = presets->find(name);
    if (it == presets->end()) {
      std::string known;
      for (const auto& [k, v] : *presets) known += (known.empty() ? "" : ", ") + k;
      throw ConfigError("unknown preset '" + name + "' (known: " + known + ")");
    }
    cl.config.merge(Config::fromString(it->second, "preset " + name));
    cl.config.setValue("run.preset", name, "--preset");
  }
  if (haveFile) // later files override earlier ones key by key (a scene, then a preset)
    for (const auto& f : files) cl.config.merge(Config::fromFile(f));
  if (vm.count("set"))
    for (const auto& a : vm["set"].as<std::vector<std::string>>()) cl.config.set(a);
  cl.options.input = cl.config.given();
  return cl;
}
} // namespace

CommandLine parseCommandLine(int argc, char** argv, const std::string& usage,
                             const std::string& defaults, Defaults mode) {
  return parse(argc, argv, usage, defaults, mode, nullptr);
}

CommandLine parseCommandLine(int argc, char** argv, const std::string& usage,
                             const std::string& base,
                             const std::map<std::string, std::string>& presets) {
  return parse(argc, argv, usage, base, Defaults::Underlay, &presets);
}

int runScene(const char* exe, int argc, char** argv, const std::string& usage,
             const std::string& base, const std::map<std::string, std::string>* presets,
             const std::function<void(Config&)>& adapt) {
  return cli::guardedMain(exe, [&] {
    auto cl = presets ? parseCommandLine(argc, argv, usage, base, *presets)
                      : parseCommandLine(argc, argv, usage, base, Defaults::WhenNoFile);
    if (cl.stop) return 0;
    if (adapt) adapt(cl.config);
    Runner runner(cl.config, cl.options); // raises every configuration error
    if (cl.check) {
      std::cout << exe << ": configuration ok\n";
      return 0;
    }
    runner.execute();
    runner.writeSummary();
    runner.printReport(exe);
    return 0;
  });
}

} // namespace spall
