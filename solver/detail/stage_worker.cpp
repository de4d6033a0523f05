#include "solver/detail/stage_worker.hpp"

namespace mpcb::solver {

namespace {
/// Polls before sleeping: the forks of one update come microseconds apart.
constexpr int kSpins = 20000;
}  // namespace

StageWorker::StageWorker(bool enabled) {
  if (enabled) thread_ = std::thread([this] { loop(); });
}

StageWorker::~StageWorker() {
  if (!thread_.joinable()) return;
  stop_.store(true, std::memory_order_release);
  posted_.fetch_add(1, std::memory_order_acq_rel);
  posted_.notify_one();
  thread_.join();
}

void StageWorker::post(const Job& job) {
  job_ = job;
  posted_.fetch_add(1, std::memory_order_release);  // publishes job_
  posted_.notify_one();
}

void StageWorker::wait_done() {
  const unsigned target = posted_.load(std::memory_order_relaxed);
  for (int i = 0; i < kSpins; ++i) {
    if (finished_.load(std::memory_order_acquire) == target) return;
  }
  for (unsigned seen = finished_.load(std::memory_order_acquire); seen != target;
       seen = finished_.load(std::memory_order_acquire)) {
    finished_.wait(seen, std::memory_order_acquire);
  }
}

void StageWorker::loop() {
  unsigned done = 0;
  for (;;) {
    unsigned now = posted_.load(std::memory_order_acquire);
    for (int i = 0; i < kSpins && now == done; ++i) now = posted_.load(std::memory_order_acquire);
    while (now == done) {
      posted_.wait(done, std::memory_order_acquire);
      now = posted_.load(std::memory_order_acquire);
    }
    if (stop_.load(std::memory_order_acquire)) return;
    job_.call(job_.context, job_.begin, job_.end);
    done = now;
    finished_.store(done, std::memory_order_release);
    finished_.notify_one();
  }
}

}  // namespace mpcb::solver
