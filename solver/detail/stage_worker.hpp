#pragma once
/// A second thread for the stage-parallel parts of a C/GMRES evaluation (the terms of every
/// stage, evaluated in batches: independent across stages). run(n, f) calls f(0, m) on the
/// calling thread and f(m, n) on the helper, m = n / 2, and returns when both are done. Each
/// stage is computed by exactly the same code on either thread, so results are bit-identical to
/// f(0, n) on one thread (as long as f writes per-stage results only).
///
/// The helper spins briefly for the next job (the next fork comes within microseconds inside one
/// update) and then sleeps on an atomic wait, so an idle solver costs no CPU. Disabled (one
/// thread), run(n, f) is f(0, n).

#include <atomic>
#include <thread>

namespace mpcb::solver {

class StageWorker {
 public:
  explicit StageWorker(bool enabled);
  ~StageWorker();
  StageWorker(const StageWorker&) = delete;
  StageWorker& operator=(const StageWorker&) = delete;

  bool enabled() const { return thread_.joinable(); }

  template <class F>
  void run(int n, F&& f) {
    if (!enabled() || n < 2) {
      f(0, n);
      return;
    }
    const int m = n / 2;
    Job job{[](void* ctx, int begin, int end) { (*static_cast<F*>(ctx))(begin, end); }, &f, m, n};
    post(job);
    f(0, m);
    wait_done();
  }

 private:
  struct Job {
    void (*call)(void*, int, int) = nullptr;
    void* context = nullptr;
    int begin = 0, end = 0;
  };
  void post(const Job& job);
  void wait_done();
  void loop();

  Job job_;
  std::atomic<unsigned> posted_{0};   ///< jobs posted (the helper runs each once)
  std::atomic<unsigned> finished_{0};  ///< jobs the helper has finished
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace mpcb::solver
