#pragma once
// Writes a file under a temporary name and renames it into place on commit(), so a crash or an
// error never leaves a half-written file that looks complete.
#include <fstream>
#include <string>

namespace spall {

class AtomicFile {
public:
  explicit AtomicFile(std::string path);
  ~AtomicFile(); // removes the temporary file if not committed
  std::ofstream& stream() { return out_; }
  void commit(); // throws ConfigError on I/O failure
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool done_ = false;
};

void writeFileAtomically(const std::string& path, const std::string& content);

} // namespace spall
