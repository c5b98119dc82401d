#pragma once
// Reads back what VtkRecorder writes, for tests and tools (no VTK includes here).
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace spall {

struct VtkFrame {
  std::size_t points = 0, lines = 0, verts = 0;
  // Every array as doubles, tuples flattened (x0 y0 z0 x1 ...); components by array name.
  std::map<std::string, std::vector<double>> pointArrays, cellArrays;
  std::map<std::string, int> components;
  std::vector<std::int64_t> lineEnds; // point indices, two per line cell
  double time = 0;                    // field data "time" (NaN if absent)
  std::int64_t step = -1;             // field data "step" (-1 if absent)
};

// Throws ConfigError if the file is missing or VTK cannot read it.
VtkFrame readVtpFrame(const std::string& path);
// (timestep, file) of every DataSet in a .pvd collection, in file order; file as written
// (relative to the .pvd's directory). Throws ConfigError if the file cannot be read.
std::vector<std::pair<double, std::string>> readPvd(const std::string& path);

} // namespace spall
