#pragma once
// One thread beside the caller's that runs one job at a time: the caller posts a job, does its
// own share of the work, then waits for the job. Used where a tick's work splits in two equal
// halves (the two eyes' perception). Nothing is allocated per job: a job is a function pointer
// and its argument.

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

namespace mexi {

class HelperThread {
 public:
  using Job = void (*)(void* arg);

  /// Starts the thread; it sleeps until a job is posted.
  HelperThread();
  /// Waits for a posted job, then stops and joins the thread.
  ~HelperThread();
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  /// Hands `job(arg)` to the thread. At most one job at a time: Wait() before the next Post().
  void Post(Job job, void* arg);
  /// Returns when the posted job has finished (at once when none is); rethrows what it threw.
  void Wait();

 private:
  void Loop();

  std::mutex mutex_;
  std::condition_variable posted_, finished_;
  Job job_ = nullptr;
  void* arg_ = nullptr;
  bool busy_ = false, stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace mexi
