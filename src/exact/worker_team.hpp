// A fixed team of threads for the branch and bound's batches (internal): run(job) calls
// job(k) once on each thread k = 0 .. size()-1, the caller being thread 0, and returns when
// every call has returned (rethrowing the first exception one threw). One thread: no threads
// are started and run() is a plain call.
#pragma once

#include <barrier>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tspcn::exact {

class WorkerTeam {
 public:
  explicit WorkerTeam(int threads);
  ~WorkerTeam();
  WorkerTeam(const WorkerTeam&) = delete;
  WorkerTeam& operator=(const WorkerTeam&) = delete;

  int size() const { return size_; }
  void run(const std::function<void(int)>& job);

 private:
  void call(int thread) noexcept;  // job_(thread), an exception kept in error_

  int size_;
  std::barrier<> start_, finish_;
  const std::function<void(int)>* job_ = nullptr;  // null: the workers stop
  std::mutex error_mutex_;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

}  // namespace tspcn::exact
