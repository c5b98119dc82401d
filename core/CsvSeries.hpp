#pragma once
// A time-series CSV written while a run goes on, through an AtomicFile: rows go to a temporary
// file that close() renames into place, and that is removed if the run fails, so an interrupted
// run never leaves a file that looks complete.
#include "core/AtomicFile.hpp"
#include "core/StateIO.hpp"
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
  // Checkpoint: the rows so far; restoring replaces the file's rows with them, so the series
  // continues with no gap and no duplicate.
  friend void write(StateWriter& w, const CsvSeries& c);
  friend void read(StateReader& r, CsvSeries& c);

private:
  std::unique_ptr<AtomicFile> file_;
  std::size_t rows_ = 0;
};

} // namespace spall
