#include "exact/worker_team.hpp"

#include <algorithm>
#include <utility>

namespace tspcn::exact {

WorkerTeam::WorkerTeam(int threads) : size_(std::max(1, threads)), start_(size_), finish_(size_) {
  for (int k = 1; k < size_; ++k)
    threads_.emplace_back([this, k] {
      for (;;) {
        start_.arrive_and_wait();
        if (!job_) return;
        call(k);
        finish_.arrive_and_wait();
      }
    });
}

WorkerTeam::~WorkerTeam() {
  if (threads_.empty()) return;
  job_ = nullptr;
  start_.arrive_and_wait();
  for (auto& t : threads_) t.join();
}

void WorkerTeam::call(int thread) noexcept {
  try {
    (*job_)(thread);
  } catch (...) {
    const std::lock_guard<std::mutex> lock(error_mutex_);
    if (!error_) error_ = std::current_exception();
  }
}

void WorkerTeam::run(const std::function<void(int)>& job) {
  if (threads_.empty()) {
    job(0);
    return;
  }
  job_ = &job;
  start_.arrive_and_wait();
  call(0);
  finish_.arrive_and_wait();
  job_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace tspcn::exact
