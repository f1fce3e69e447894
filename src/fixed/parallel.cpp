// Fork-join pool of the fixed engine (see parallel.hpp).
#include "fixed/parallel.hpp"

namespace rheo::fixed {

ForkJoin::ForkJoin(int threads) : threads_(threads < 1 ? 1 : threads) {
  for (int w = 1; w < threads_; ++w) pool_.emplace_back([this, w] { worker(w); });
}

ForkJoin::~ForkJoin() {
  quit_.store(true);
  generation_.fetch_add(1);
  generation_.notify_all();
  for (std::thread& t : pool_) t.join();
}

void ForkJoin::run(const std::function<void(int)>& fn) {
  if (threads_ == 1) {
    fn(0);
    return;
  }
  job_ = &fn;
  pending_.store(threads_ - 1);
  generation_.fetch_add(1);
  generation_.notify_all();
  fn(0);
  for (int left = pending_.load(); left != 0; left = pending_.load()) pending_.wait(left);
  job_ = nullptr;
}

void ForkJoin::worker(int w) {
  std::uint64_t seen = 0;
  for (;;) {
    generation_.wait(seen);
    seen = generation_.load();
    if (quit_.load()) return;
    (*job_)(w);
    if (pending_.fetch_sub(1) == 1) pending_.notify_one();
  }
}

}  // namespace rheo::fixed
