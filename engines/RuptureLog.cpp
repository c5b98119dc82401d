#include "engines/RuptureLog.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/StateIO.hpp"
#include <algorithm>
#include <charconv>
#include <cstring>

namespace spall {

namespace {
// The rows of the events [first, end) appended to out, each as snprintf's "%lld,%.17g,%u,%lld,
// %lld,%.17g,%.17g,%.17g,<cause>\n" would write it: std::to_chars with a precision formats as
// printf's %.*g in the C locale, without parsing a format or consulting the locale (snprintf took
// 0.8-1 us per row: 0.3 s for the 345k ruptures of a mass rupture of a 100k-particle block).
void appendRows(const Scene& s, std::size_t first, std::size_t end, std::string& out) {
  char row[256]; // 4 integers of <= 20 characters, 4 reals of <= 24, the cause and separators
  auto put = [](char* p, auto v) { return std::to_chars(p, p + 32, v).ptr; };
  auto real = [](char* p, double v) {
    return std::to_chars(p, p + 32, v, std::chars_format::general, 17).ptr;
  };
  const auto& id = s.bodies.id;
  for (std::size_t k = first; k < end; ++k) {
    const RuptureEvent& e = s.ruptures[k];
    char* p = put(row, static_cast<long long>(s.ruptures.step(k)));
    *p++ = ',', p = real(p, s.ruptures.time(k));
    *p++ = ',', p = put(p, e.bond);
    *p++ = ',', p = put(p, static_cast<long long>(id[s.bonds.i[e.bond]]));
    *p++ = ',', p = put(p, static_cast<long long>(id[s.bonds.j[e.bond]]));
    for (int c = 0; c < 3; ++c) *p++ = ',', p = real(p, e.midpoint[c]);
    *p++ = ',';
    const char* cause = ruptureCauseName(e.cause);
    p = std::copy(cause, cause + std::strlen(cause), p);
    *p++ = '\n';
    out.append(row, p);
  }
}
} // namespace

void RuptureLog::setup(Scene& s) {
  file_ = std::make_unique<AtomicFile>(s.outputDir + "/ruptures.csv");
  file_->stream() << "step,time,bond,id_a,id_b,x,y,z,cause\n";
  written_ = s.ruptures.size();
}

void RuptureLog::step(Scene& s) {
  // Rounds of blocks of rows formatted in parallel, then written in order: the same bytes as row
  // by row. The blocks keep their memory from step to step (fresh pages for the text of a mass
  // rupture cost as much as the formatting).
  constexpr std::size_t kBlock = 1024;
  blocks_.resize(8);
  while (written_ < s.ruptures.size()) {
    const std::size_t first = written_, end = s.ruptures.size();
    parallelFor(
        blocks_.size(),
        [&](std::size_t b) {
          blocks_[b].clear();
          const std::size_t from = std::min(first + b * kBlock, end);
          appendRows(s, from, std::min(from + kBlock, end), blocks_[b]);
        },
        1);
    for (const auto& t : blocks_)
      file_->stream().write(t.data(), static_cast<std::streamsize>(t.size()));
    written_ = std::min(first + blocks_.size() * kBlock, end);
  }
}

void RuptureLog::saveState(StateWriter& w) const {
  w.put(written_, file_->contents());
}

void RuptureLog::restoreState(StateReader& r) {
  std::string text;
  r.get(written_, text);
  file_->replace(text);
}

void RuptureLog::finish(Scene& s) {
  step(s);
  file_->commit();
}

SPALL_REGISTER_ENGINE(RuptureLog, "rupture_log", "bond ruptures as they happen (ruptures.csv)");

} // namespace spall
