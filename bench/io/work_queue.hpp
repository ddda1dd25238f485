#pragma once
/// The one background work queue (the experiment runner's trials, the frame sink's
/// rendering, the PNG writer): a bounded FIFO run by worker threads with a first-error
/// latch. Only work off the simulated loop runs here, so trials keep their bits.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sidestep::bench {

class WorkQueue {
 public:
  /// Starts `workers` threads (at least 1); submit() blocks while `max_pending` jobs wait.
  WorkQueue(int workers, int max_pending);
  /// Runs what is queued, then joins. A latched error is dropped here: wait() reports it.
  ~WorkQueue();
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;

  /// Queues `job`, in order. Once a job has thrown, the queued jobs are dropped and submit()
  /// rethrows that first exception instead of queuing.
  void submit(std::function<void()> job);
  /// Blocks until every submitted job has run (or was dropped); rethrows the first exception.
  void wait();
  /// Whether a job has thrown.
  bool failed() const;

 private:
  void work();

  std::size_t max_pending_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> queue_;
  int running_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;  // the first job's exception
  std::vector<std::thread> workers_;
};

}  // namespace sidestep::bench
