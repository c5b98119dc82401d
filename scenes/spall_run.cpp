// spall-run: the generic scene runner. Builds a scene from an INI file (format in README.md),
// (or, without one, the built-in scenes/default_impact.ini), runs it and writes the engines'
// outputs plus final.csv and summary.json into run.output.
#include "DefaultImpact.hpp"
#include "scenes/CommandLine.hpp"
#include <iostream>

int main(int argc, char** argv) {
  return spall::guardedMain("spall-run", [&] {
    auto cl = spall::parseCommandLine(argc, argv, "spall-run [scene.ini] [options]", kDefaultScene,
                                      spall::Defaults::WhenNoFile);
    if (cl.stop) return 0;
    spall::Runner run(cl.config, cl.options);
    run.execute();
    run.writeSummary();
    std::cout << "spall-run: " << run.scene().stepIndex << " steps, " << run.scene().ruptures.size()
              << " bonds broken, " << run.wallSeconds() << " s; results in " << run.outputDir()
              << "\n";
    return 0;
  });
}
