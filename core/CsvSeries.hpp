#pragma once
// A time-series CSV written while a run goes on, through an AtomicFile: rows go to a temporary
// file that close() renames into place, and that is removed if the run fails, so an interrupted
// run never leaves a file that looks complete.
#include "core/AtomicFile.hpp"
#include <memory>
#include <string>
#include <vector>

namespace spall {

class CsvSeries {
public:
  void open(const std::string& path, const std::vector<std::string>& columns);
  bool isOpen() const { return file_ != nullptr; }
  void row(const std::vector<double>& values); // %.17g, flushed now and then
  void close();                                // throws ConfigError on I/O failure

private:
  std::unique_ptr<AtomicFile> file_;
  std::size_t rows_ = 0;
};

} // namespace spall
