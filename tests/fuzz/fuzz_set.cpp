// --set section.key=value assignments (one per input line) over a valid scene, then the build.
#include "FuzzTarget.hpp"
#include "core/Config.hpp"
#include "core/Error.hpp"
#include "core/SceneFile.hpp"
#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace spall;
  try {
    Config c = Config::fromString("[sphere.a]\nradius = 1e-7\n[sphere.b]\nradius = 1e-7\n"
                                  "position = 3e-7 0 0\n[engines]\nlist = collider hertz_law rk4\n"
                                  "[rk4]\ndt = 1e-12\n",
                                  "base");
    std::istringstream in(fuzz::text(data, size));
    for (std::string line; std::getline(in, line);) c.set(line);
    if (c.hasSection("lattice") || c.hasSection("particles_csv")) return 0; // size from input
    Scene s;
    buildScene(c, s, 1, Registry::global());
  } catch (const ConfigError&) {
  }
  return 0;
}
