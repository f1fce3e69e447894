#pragma once
// The one thread pool of the engines (fast, fixed): persistent worker
// threads and a spinning barrier. Threads are created once with the engine; a
// step never creates, joins or locks. Waiting pauses briefly, then yields for
// up to 2 ms, then sleeps on the word (futex through std::atomic::wait): a
// real-time loop keeps its workers awake, an idle engine costs no CPU, and a
// peer that shares the core with the waiter runs at once. Work is split by the
// caller into fixed ranges per thread, so results never depend on scheduling.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

namespace rheo {

/// A reusable barrier for a fixed number of threads; the last thread to
/// arrive runs `completion` before any thread is released.
class SpinBarrier {
 public:
  explicit SpinBarrier(int count) : count_(count) {}
  /// Blocks until `count` threads arrived; `completion` runs once per phase.
  template <class F>
  void arriveAndWait(F&& completion) {
    const std::uint32_t phase = phase_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == count_) {
      completion();
      arrived_.store(0, std::memory_order_relaxed);
      phase_.store(phase + 1, std::memory_order_release);
      phase_.notify_all();
      return;
    }
    waitWhile(phase_, phase);
  }
  void arriveAndWait() { arriveAndWait([] {}); }

  /// Pauses, then yields, then sleeps, while `word` equals `value`.
  static void waitWhile(std::atomic<std::uint32_t>& word, std::uint32_t value);

 private:
  int count_;
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<std::uint32_t> phase_{0};
};

/// Threads 1..n-1 live as long as the pool; run() executes a task on all n
/// threads (the caller is thread 0) and returns when every thread is done.
class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return size_; }
  /// Runs task(t) for t = 0..size()-1, t = 0 on the calling thread.
  void run(const std::function<void(int)>& task);

 private:
  void workerLoop(int index);

  int size_;
  std::vector<std::thread> workers_;
  const std::function<void(int)>* task_ = nullptr;
  alignas(64) std::atomic<std::uint32_t> generation_{0};
  alignas(64) std::atomic<int> pending_{0};
  std::atomic<bool> quit_{false};
};

/// [begin, end) of worker w when n items are split into `workers` equal
/// blocks (the first n % workers blocks one item longer).
inline std::pair<std::size_t, std::size_t> blockRange(std::size_t n, int w, int workers) {
  const std::size_t per = n / workers, extra = n % workers;
  const std::size_t uw = static_cast<std::size_t>(w);
  const std::size_t begin = uw * per + (uw < extra ? uw : extra);
  return {begin, begin + per + (uw < extra ? 1 : 0)};
}

}  // namespace rheo
