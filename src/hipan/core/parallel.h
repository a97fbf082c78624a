// the one thread pool (onetbb). work is split into fixed chunks so that any
// per-chunk result is the same whatever the thread count.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <cstdint>
#include <memory>

namespace hipan {

/// Runs fn(i) for i in [0, n) on the pool. fn must only write to slot i.
template <class Fn>
void parallel_for(int64_t n, Fn&& fn, int64_t grain = 1) {
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, n, grain),
                    [&](const tbb::blocked_range<int64_t>& r) {
                      for (int64_t i = r.begin(); i != r.end(); ++i) fn(i);
                    });
}

/// Limits the pool to `threads` threads while alive (0 = all cores).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads) {
    if (threads > 0) {
      control_ = std::make_unique<tbb::global_control>(
          tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
    }
  }

 private:
  std::unique_ptr<tbb::global_control> control_;
};

}  // namespace hipan
