#pragma once
// A small fork-join pool for the fixed engine: run(fn) calls fn(worker) on
// `threads` workers (the caller is worker 0) and returns when all are done.
// Work is split by the caller into fixed ranges per worker, so results never
// depend on scheduling. Workers sleep on a C++20 atomic wait between calls.
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace rheo::fixed {

class ForkJoin {
 public:
  explicit ForkJoin(int threads);
  ~ForkJoin();
  ForkJoin(const ForkJoin&) = delete;
  ForkJoin& operator=(const ForkJoin&) = delete;

  int threads() const { return threads_; }
  /// Calls fn(w) for w = 0..threads-1, concurrently; returns when all returned.
  void run(const std::function<void(int)>& fn);

  /// [begin, end) of worker w when n items are split into equal blocks.
  static std::pair<std::size_t, std::size_t> block(std::size_t n, int w, int workers) {
    const std::size_t per = n / workers, extra = n % workers;
    const std::size_t uw = static_cast<std::size_t>(w);
    const std::size_t begin = uw * per + (uw < extra ? uw : extra);
    return {begin, begin + per + (uw < extra ? 1 : 0)};
  }

 private:
  void worker(int w);
  int threads_;
  std::vector<std::thread> pool_;
  const std::function<void(int)>* job_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> quit_{false};
};

}  // namespace rheo::fixed
