#include "common/helper_thread.h"

#include <stdexcept>

namespace mexi {

HelperThread::HelperThread() : thread_([this] { Loop(); }) {}

HelperThread::~HelperThread() {
  {
    std::unique_lock lock(mutex_);
    finished_.wait(lock, [this] { return !busy_; });
    stop_ = true;
  }
  posted_.notify_one();
  thread_.join();
}

void HelperThread::Post(Job job, void* arg) {
  {
    std::lock_guard lock(mutex_);
    if (busy_) throw std::logic_error("HelperThread::Post: the previous job was not waited for");
    job_ = job;
    arg_ = arg;
    busy_ = true;
  }
  posted_.notify_one();
}

void HelperThread::Wait() {
  std::unique_lock lock(mutex_);
  finished_.wait(lock, [this] { return !busy_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void HelperThread::Loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    posted_.wait(lock, [this] { return busy_ || stop_; });
    if (stop_) return;
    // the job runs unlocked: Wait() sleeps on busy_ meanwhile
    lock.unlock();
    std::exception_ptr error;
    try {
      job_(arg_);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    error_ = error;
    busy_ = false;
    finished_.notify_one();
  }
}

}  // namespace mexi
