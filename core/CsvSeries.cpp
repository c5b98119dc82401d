#include "core/CsvSeries.hpp"
#include "core/Error.hpp"
#include <cstdio>

namespace spall {

void CsvSeries::open(const std::string& path, const std::vector<std::string>& columns) {
  path_ = path;
  out_.open(path + ".part", std::ios::trunc);
  if (!out_) throw ConfigError("cannot write '" + path + ".part' (check the output directory)");
  for (std::size_t k = 0; k < columns.size(); ++k) out_ << (k ? "," : "") << columns[k];
  out_ << '\n';
}

void CsvSeries::row(const std::vector<double>& values) {
  char buf[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.17g", values[k]);
    out_ << (k ? "," : "") << buf;
  }
  out_ << '\n';
  if (++rows_ % 64 == 0) out_.flush();
}

void CsvSeries::close() {
  if (!out_.is_open()) return;
  out_.close();
  if (!out_ || std::rename((path_ + ".part").c_str(), path_.c_str()) != 0)
    throw ConfigError("failed to write '" + path_ + "'");
}

} // namespace spall
