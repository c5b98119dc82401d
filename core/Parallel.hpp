#pragma once
// Thin helpers over oneTBB. Loops are element-wise (each index writes only its own outputs), so
// results never depend on how TBB splits the range.
#include <cstddef>
#include <memory>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace spall {

template <class F> void parallelFor(std::size_t n, F&& f, std::size_t grain = 1024) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) f(k);
  });
}

// f(begin, end) over ranges covering [0, n), for loops kept in vectorised free functions.
template <class F> void parallelRanges(std::size_t n, F&& f, std::size_t grain = 1024) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                    [&](const auto& r) { f(r.begin(), r.end()); });
}

// Limits TBB to n worker threads while the returned object lives (n <= 0: no limit).
class ThreadLimit {
public:
  explicit ThreadLimit(int n);
  ~ThreadLimit();
  static int active(); // the current maximum parallelism

private:
  struct Control; // holds a tbb::global_control
  std::unique_ptr<Control> gc_;
};

} // namespace spall
