#pragma once
// Creates engines by name. A built-in engine registers itself with one line beside its class, at
// namespace scope in its own .cpp:
//   SPALL_REGISTER_ENGINE(BondForce, "bond_force", "sine-law cohesive bonds with rupture");
// Core knows no engine by name. Plugins (shared libraries) export
// `extern "C" void spall_register_engines(spall::Registry&)`.
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#define SPALL_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

namespace spall {

using EngineFactory = std::function<std::unique_ptr<Engine>(Params&)>;

class Registry {
public:
  // The built-in engines: every SPALL_REGISTER_ENGINE line linked into the program.
  static Registry& builtins();
  // The process's registry: a copy of the built-ins taken at first use, plus loaded plugins.
  static Registry& global();
  void add(const std::string& name, const std::string& summary, EngineFactory f);
  // A name that is no longer an engine: create() says `hint` (what to use instead).
  void retire(const std::string& name, const std::string& hint);
  bool has(const std::string& name) const;
  // Retired names and what to use instead.
  const std::map<std::string, std::string>& retired() const { return retired_; }
  // Throws ConfigError for an unknown name, listing the known ones.
  std::unique_ptr<Engine> create(const std::string& name, Params& p) const;
  std::vector<std::string> names() const;
  const std::string& summary(const std::string& name) const;
  // Loads a plugin library (absolute or relative path) and lets it register its engines.
  // Throws ConfigError if the file cannot be loaded or lacks the entry point.
  void loadPlugin(const std::string& path);

private:
  struct Item {
    std::string summary;
    EngineFactory make;
  };
  std::map<std::string, Item> items_;
  std::map<std::string, std::string> retired_; // name -> hint
  std::set<std::string> loaded_;               // plugin files already loaded
};

// Adds one built-in at static initialisation (SPALL_REGISTER_ENGINE). A name registered twice is
// a programming error: it prints one line and aborts before main.
struct BuiltinEngine {
  BuiltinEngine(const char* name, const char* summary, EngineFactory make);
};
// A retired built-in name (SPALL_RETIRED_ENGINE), beside the engines that replace it.
struct RetiredEngine {
  RetiredEngine(const char* name, const char* hint);
};

} // namespace spall

#define SPALL_REGISTER_ENGINE(Class, name, summary)                                                \
  static const ::spall::BuiltinEngine spallBuiltin_##Class(                                        \
      name, summary, [](::spall::Params& p) -> std::unique_ptr<::spall::Engine> {                  \
        return std::make_unique<Class>(p);                                                         \
      })

// At namespace scope in the .cpp of an engine that replaces `name`; `id` makes the object unique.
#define SPALL_RETIRED_ENGINE(id, name, hint)                                                       \
  static const ::spall::RetiredEngine spallRetired_##id(name, hint)
