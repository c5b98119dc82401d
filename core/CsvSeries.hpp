#pragma once
// A time-series CSV written while a run goes on. Rows go to "<path>.part"; close() renames it to
// <path>, so an interrupted run never leaves a file that looks complete.
#include <fstream>
#include <string>
#include <vector>

namespace spall {

class CsvSeries {
public:
  CsvSeries() = default;
  void open(const std::string& path, const std::vector<std::string>& columns);
  bool isOpen() const { return out_.is_open(); }
  void row(const std::vector<double>& values); // %.17g, flushed now and then
  void close();                                // throws ConfigError on I/O failure

private:
  std::string path_;
  std::ofstream out_;
  std::size_t rows_ = 0;
};

} // namespace spall
