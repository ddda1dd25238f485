#pragma once
/// PNG encoding on a background thread, so the trial and the renderer do not wait for
/// it: submit() takes the frame (moved, or copied into a pooled buffer) and returns; a
/// worker writes the files in submission order and recycles the buffers. Only files are written off-thread; no simulated value is
/// touched, so trials keep their bits.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bench/render/png_io.hpp"

namespace sidestep::render {

class AsyncPngWriter {
 public:
  /// Starts the worker. `max_pending` frames may wait before submit() blocks.
  explicit AsyncPngWriter(PngOptions options = {}, int max_pending = 3);
  /// Drains the queue and joins; a pending error is dropped here (call drain() to see it).
  ~AsyncPngWriter();
  AsyncPngWriter(const AsyncPngWriter&) = delete;
  AsyncPngWriter& operator=(const AsyncPngWriter&) = delete;

  /// Queues `rgba` (copied) for `file`. Throws std::runtime_error with the first failed
  /// write's message, if an earlier frame failed.
  void submit(const std::filesystem::path& file, int width, int height,
              const std::vector<std::uint8_t>& rgba);
  /// As above, queuing the buffer itself (no copy).
  void submit(const std::filesystem::path& file, int width, int height,
              std::vector<std::uint8_t>&& rgba);
  /// The buffer of a frame already written, to draw a new frame into; empty when none is
  /// free yet.
  std::vector<std::uint8_t> recycled_buffer();
  /// Waits until every queued frame is written; throws the first failure as submit().
  void drain();
  /// Frames written so far.
  long written() const;

 private:
  struct Job {
    std::filesystem::path file;
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
  };
  void work();
  void throw_if_failed_locked();

  PngEncoder encoder_;
  std::size_t max_pending_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::vector<std::vector<std::uint8_t>> spare_;  // recycled frame buffers
  bool busy_ = false;
  bool stopping_ = false;
  long written_ = 0;
  std::string error_;
  std::thread worker_;
};

}  // namespace sidestep::render
