// A P-h curve: readPhCsv and the Oliver-Pharr analysis of whatever it accepts.
#include "FuzzTarget.hpp"
#include "analysis/OliverPharr.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace op = spall::analysis;
  try {
    op::analyze(op::readPhCsv(spall::fuzz::asFile(data, size, "ph.csv")), {});
  } catch (const op::AnalysisError&) {
  }
  return 0;
}
