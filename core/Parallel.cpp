#include "core/Parallel.hpp"
#include <tbb/global_control.h>

namespace spall {

struct ThreadLimit::Control {
  tbb::global_control gc;
};

ThreadLimit::ThreadLimit(int n) {
  if (n > 0)
    gc_.reset(new Control{tbb::global_control(tbb::global_control::max_allowed_parallelism,
                                              static_cast<std::size_t>(n))});
}
ThreadLimit::~ThreadLimit() = default;

int ThreadLimit::active() {
  return static_cast<int>(
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

} // namespace spall
