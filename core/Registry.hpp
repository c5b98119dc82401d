#pragma once
// Creates engines by name. Built-in engines register in engines/Builtin.cpp; plugins (shared
// libraries) export `extern "C" void spall_register_engines(spall::Registry&)`.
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
  static Registry& global(); // built-ins registered on first use
  void add(const std::string& name, const std::string& summary, EngineFactory f);
  bool has(const std::string& name) const;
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
  std::set<std::string> loaded_; // plugin files already loaded
};

void registerBuiltinEngines(Registry& r); // engines/Builtin.cpp

} // namespace spall
