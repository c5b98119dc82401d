#pragma once
// Checkpoint files (format in docs/checkpoint.md): everything a run needs to continue bit for bit
// (bodies, bonds, contacts, ruptures, RNG, clock, the configuration, every engine's state). The
// header holds a magic word, the format version and the build (version and git hash): a file of
// another format version or another build is refused with one line, because engine state and
// floating-point results are only reproducible with the same code.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace spall {

class Scene;

// 2: no break steps; 3: body groups; 4: b0 table; 5: the energy guard's state
inline constexpr std::uint32_t kCheckpointFormat = 6;

struct Checkpoint {
  std::string path;
  std::vector<std::pair<std::string, std::string>> config; // the run's input (Config::given)
  std::map<std::string, std::string> effective;            // every parameter's value as used
  std::string runner; // the runner's own state (stability guard)
  std::string scene;  // scene and engine state (restore())

  // Reads and checks path (magic, format version, build, length, CRC-32); ConfigError otherwise.
  static Checkpoint read(const std::string& path);
  // Restores scene (set up from the same configuration) from this checkpoint.
  void restore(Scene& s) const;
};

// Writes the checkpoint of s atomically (temporary file, then rename); returns its size in bytes.
std::size_t writeCheckpoint(const std::string& path, const Scene& s,
                            const std::vector<std::pair<std::string, std::string>>& config,
                            const std::map<std::string, std::string>& effective,
                            const std::string& runner);

} // namespace spall
