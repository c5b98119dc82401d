#include "core/CsvSeries.hpp"
#include <cstdio>

namespace spall {

void CsvSeries::open(const std::string& path, const std::vector<std::string>& columns) {
  file_ = std::make_unique<AtomicFile>(path);
  auto& out = file_->stream();
  for (std::size_t k = 0; k < columns.size(); ++k) out << (k ? "," : "") << columns[k];
  out << '\n';
}

void CsvSeries::row(const std::vector<double>& values) {
  auto& out = file_->stream();
  char buf[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.17g", values[k]);
    out << (k ? "," : "") << buf;
  }
  out << '\n';
  if (++rows_ % 64 == 0) out.flush();
}

void write(StateWriter& w, const CsvSeries& c) {
  w.put(static_cast<std::uint8_t>(c.isOpen()), c.rows_);
  if (c.isOpen()) w.put(c.file_->contents());
}

void read(StateReader& r, CsvSeries& c) {
  std::uint8_t open = 0;
  r.get(open, c.rows_);
  if (open != c.isOpen()) r.fail("a time series is open in one and closed in the other");
  std::string text;
  if (open) r.get(text), c.file_->replace(text);
}

void CsvSeries::close() {
  if (!file_) return;
  file_->commit();
  file_.reset();
}

} // namespace spall
