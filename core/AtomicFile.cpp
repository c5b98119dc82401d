#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include <cstdio>
#include <unistd.h>

namespace spall {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp" + std::to_string(::getpid())) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw ConfigError("cannot write '" + tmp_ + "' (check the output directory)");
}

AtomicFile::~AtomicFile() {
  if (!done_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  out_.close();
  if (!out_ || std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw ConfigError("failed to write '" + path_ + "' (disk full or not writable?)");
  done_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream() << content;
  f.commit();
}

} // namespace spall
