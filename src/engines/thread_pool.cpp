// Persistent worker threads and a spinning barrier (see thread_pool.hpp).
#include "engines/thread_pool.hpp"

#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define RHEO_PAUSE() _mm_pause()
#else
#define RHEO_PAUSE() ((void)0)
#endif

namespace rheo {
namespace {
// Waiting: a short pause loop (the usual case when both threads have a core
// and the peer is about to arrive), then yielding (a peer that shares this
// core, or was descheduled, gets the CPU at once) for up to kAwake, then
// sleeping on the word so an idle engine gives its core back. kAwake bridges
// the gaps of a real-time loop down to 500 Hz: waking a sleeping vCPU costs
// about 100 us on the machine we measured, a whole 10 kHz period.
constexpr int kPauses = 2000;
constexpr auto kAwake = std::chrono::milliseconds(2);
}  // namespace

void SpinBarrier::waitWhile(std::atomic<std::uint32_t>& word, std::uint32_t value) {
  std::chrono::steady_clock::time_point since{};
  for (int i = 0; word.load(std::memory_order_acquire) == value; ++i) {
    if (i < kPauses) {
      RHEO_PAUSE();
      continue;
    }
    if (i == kPauses) since = std::chrono::steady_clock::now();
    if ((i & 63) == 0 && std::chrono::steady_clock::now() - since > kAwake) {
      word.wait(value, std::memory_order_acquire);
    } else {
      std::this_thread::yield();
    }
  }
}

ThreadPool::ThreadPool(int threads) : size_(threads < 1 ? 1 : threads) {
  workers_.reserve(static_cast<std::size_t>(size_ - 1));
  for (int t = 1; t < size_; ++t) workers_.emplace_back([this, t] { workerLoop(t); });
}

ThreadPool::~ThreadPool() {
  quit_.store(true, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_acq_rel);
  generation_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void ThreadPool::run(const std::function<void(int)>& task) {
  if (size_ == 1) {
    task(0);
    return;
  }
  task_ = &task;
  pending_.store(size_ - 1, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_acq_rel);  // releases the workers
  generation_.notify_all();
  task(0);
  while (pending_.load(std::memory_order_acquire) != 0) RHEO_PAUSE();
}

void ThreadPool::workerLoop(int index) {
  std::uint32_t seen = 0;
  for (;;) {
    SpinBarrier::waitWhile(generation_, seen);
    seen = generation_.load(std::memory_order_acquire);
    if (quit_.load(std::memory_order_acquire)) return;
    (*task_)(index);
    pending_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

}  // namespace rheo
