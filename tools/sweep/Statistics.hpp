#pragma once
// Statistics of a sweep's finished runs per group (every axis but the seed): n, mean, sample
// standard deviation, min and max of E_r, E_s, H, h_max and broken bonds, read from each run's
// summary.json. Summed in run order, so the tables do not depend on which rank ran what.
#include "SweepSpec.hpp"
#include <optional>
#include <string>
#include <vector>

namespace spall::sweep {

struct Quantity {
  const char* key;   // summary.json member
  const char* label; // column label
  const char* unit;  // display unit in the markdown table
  double scale;      // SI value * scale = display value
};
const std::vector<Quantity>& quantities();

struct RunResult {
  std::size_t run = 0;
  std::vector<std::optional<double>> values; // per quantity; missing if the analysis failed
};

struct Stat {
  std::size_t n = 0;
  double mean = 0, std = 0, min = 0, max = 0; // std: sample (n - 1); 0 for n = 1
};

struct Group {
  std::vector<std::string> values; // the group axes' values
  std::vector<std::size_t> runs;   // finished runs, in run order
  std::vector<Stat> stats;         // per quantity
};

// Reads the summaries of the finished runs (throws ConfigError for an unreadable summary).
std::vector<RunResult> readResults(const Sweep& s);
std::vector<Group> aggregate(const Sweep& s, const std::vector<RunResult>& results);

// runs.csv, aggregate.csv and table.md in the sweep's output directory (each written under a
// temporary name and renamed).
void writeTables(const Sweep& s, const std::vector<RunResult>& results,
                 const std::vector<Group>& groups);

} // namespace spall::sweep
