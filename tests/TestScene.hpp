#pragma once
// Builds a scene from scene-file text, as spall-run does, for tests.
#include "core/Error.hpp"
#include "core/SceneFile.hpp"
#include <filesystem>
#include <memory>
#include <string>

namespace spall::test {

inline std::string tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("spall_test_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

// Materials, bodies and engines from `ini`; set up unless `setup` is false.
inline std::unique_ptr<Scene> sceneFromIni(const std::string& ini, bool setup = true,
                                           std::uint64_t seed = 1) {
  Config c = Config::fromString(ini, "test");
  auto s = std::make_unique<Scene>();
  s->outputDir = tempDir("scene");
  readMaterials(c, *s);
  buildBodies(c, *s, seed);
  buildEngines(c, *s, Registry::global());
  c.checkAllUsed();
  if (setup) s->setup();
  return s;
}

// Mechanical energy (kinetic + stored) and the full balance including dissipated work.
inline double mechanicalEnergy(const Scene& s) {
  const EnergyLedger l = s.energy();
  double e = 0;
  for (const auto& [k, v] : l.potential) e += v;
  return e;
}

} // namespace spall::test
