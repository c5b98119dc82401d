// A particles CSV (bonded within 1.5 radii of 1e-7 m), as [particles_csv] loads it.
#include "FuzzTarget.hpp"
#include "core/Error.hpp"
#include "core/ParticleCsv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace spall;
  Scene s;
  s.materials.resize(2);
  ParticleCsvSpec spec;
  spec.path = fuzz::asFile(data, size, "particles.csv");
  spec.bondDistance = 1.5e-7;
  try {
    loadParticleCsv(s, spec);
  } catch (const ConfigError&) {
  }
  return 0;
}
