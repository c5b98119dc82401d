// Scene-file text: the INI parser, every typed getter on every key, and (for scenes of single
// spheres, whose size the input cannot blow up) the whole scene build with its cross-key checks.
#include "FuzzTarget.hpp"
#include "core/Config.hpp"
#include "core/Error.hpp"
#include "core/SceneFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace spall;
  try {
    Config c = Config::fromString(fuzz::text(data, size), "fuzz");
    if (!c.hasSection("lattice") && !c.hasSection("particles_csv")) {
      Scene s;
      buildScene(c, s, 1, Registry::global());
    }
  } catch (const ConfigError&) {
  }
  try {
    Config c = Config::fromString(fuzz::text(data, size), "fuzz");
    for (const auto& sec : c.sectionsWithPrefix("")) {
      Params p(c, sec);
      for (const char* k : {"a", "x", "radius", "size", "list", "dt"}) {
        try {
          p.real(k, 0, Range::any(), "");
        } catch (const ConfigError&) {
        }
        try {
          p.integer(k, 0, Range::any(), "");
        } catch (const ConfigError&) {
        }
        try {
          p.vec3(k, Vec3::Zero(), "");
        } catch (const ConfigError&) {
        }
        try {
          p.boolean(k, false, "");
        } catch (const ConfigError&) {
        }
        try {
          p.realOrAuto(k, Range::positive(), "");
        } catch (const ConfigError&) {
        }
      }
    }
  } catch (const ConfigError&) {
  }
  return 0;
}
