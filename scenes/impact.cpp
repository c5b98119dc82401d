// spall-impact: the impact scene (docs/model.md §7-8, thesis 4.1.2, 4.1.5, 4.4) as a preset of the
// runner: scenes/impact.ini with a preset (scenes/presets/impact_*.ini). A steel sphere, aimed by
// the [projectile] generator, hits a porous bonded YSZ block; `spall-run scenes/impact.ini`
// gives the same result.
#include "ImpactBase.hpp"
#include "ImpactDefault.hpp"
#include "ImpactSmoke.hpp"
#include "scenes/CommandLine.hpp"

namespace {

const char* kUsage =
    "spall-impact [scene.ini] [--preset default|smoke] [--set section.key=value]...\n"
    "A steel sphere (docs/model.md §8: 100 m/s, 90 deg, radius scaled to the box) hits a porous\n"
    "bonded YSZ block whose side faces are fixed (docs/model.md §7); writes impact.csv, "
    "fragments.csv,\n"
    "ruptures.csv, energy.csv, vtk/ and summary.json (crater depth, broken bonds, rebound or\n"
    "residual velocity, fragments) into run.output. The projectile comes from [projectile]\n"
    "(speed, angle, radius, gap, material; the old name [impact] works too).";

} // namespace

int main(int argc, char** argv) {
  const std::map<std::string, std::string> presets{{"default", kImpactDefault},
                                                   {"smoke", kImpactSmoke}};
  return spall::runScene("spall-impact", argc, argv, kUsage, kImpactBase, &presets);
}
