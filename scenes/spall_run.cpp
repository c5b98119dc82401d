// spall-run: the generic scene runner. Builds a scene from INI files (format in README.md; later
// files override earlier ones, e.g. a scene and a preset), or without one the built-in
// scenes/default_impact.ini, runs it and writes the engines' outputs plus final.csv and
// summary.json into run.output.
#include "DefaultImpact.hpp"
#include "scenes/CommandLine.hpp"

int main(int argc, char** argv) {
  return spall::runScene("spall-run", argc, argv, "spall-run [scene.ini]... [options]",
                         kDefaultScene, nullptr);
}
