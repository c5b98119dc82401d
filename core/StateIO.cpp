#include "core/StateIO.hpp"
#include "core/Error.hpp"

namespace spall {

void StateReader::raw(void* p, std::size_t n) {
  if (n > left()) fail("truncated");
  if (n == 0) return; // an empty vector's data() may be null, which memcpy may not be given
  std::memcpy(p, p_, n);
  p_ += n;
}

void StateReader::fail(const std::string& why) const {
  throw ConfigError(what_ + ": " + why + " (written by another engine version?)");
}

void read(StateReader& r, std::string& s) {
  std::uint64_t n = 0;
  read(r, n);
  if (n > r.left()) r.fail("truncated");
  s.resize(n);
  r.raw(s.data(), n);
}

} // namespace spall
