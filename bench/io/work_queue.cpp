#include "bench/io/work_queue.hpp"

#include <algorithm>

namespace sidestep::bench {

WorkQueue::WorkQueue(int workers, int max_pending)
    : max_pending_(static_cast<std::size_t>(std::max(1, max_pending))) {
  for (int i = 0; i < std::max(1, workers); ++i) workers_.emplace_back([this] { work(); });
}

WorkQueue::~WorkQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (auto& t : workers_) t.join();
}

void WorkQueue::submit(std::function<void()> job) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < max_pending_ || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
}

void WorkQueue::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  // A failure clears the queue, so this also ends the wait after an error.
  changed_.wait(lock, [this] { return queue_.empty() && running_ == 0; });
  if (error_) std::rethrow_exception(error_);
}

bool WorkQueue::failed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<bool>(error_);
}

void WorkQueue::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping and drained
    std::function<void()> job = std::move(queue_.front());
    queue_.pop_front();
    ++running_;
    lock.unlock();
    std::exception_ptr failure;
    try {
      job();
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    --running_;
    if (failure && !error_) {
      error_ = failure;
      queue_.clear();  // the latch: what is queued behind a failure is dropped
    }
    changed_.notify_all();
  }
}

}  // namespace sidestep::bench
