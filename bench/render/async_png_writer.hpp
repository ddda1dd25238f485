#pragma once
/// PNG encoding on a background thread, so the trial and the renderer do not wait for
/// it: submit() takes the frame (moved, or copied into a pooled buffer) and returns; a
/// worker (a WorkQueue) writes the files in submission order and recycles the buffers.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <vector>

#include "bench/io/work_queue.hpp"
#include "bench/render/png_io.hpp"

namespace sidestep::render {

class AsyncPngWriter {
 public:
  /// Starts the worker. `max_pending` frames may wait before submit() blocks.
  explicit AsyncPngWriter(PngOptions options = {}, int max_pending = 3);
  /// Drains the queue and joins; a pending error is dropped here (call drain() to see it).
  ~AsyncPngWriter() = default;
  AsyncPngWriter(const AsyncPngWriter&) = delete;
  AsyncPngWriter& operator=(const AsyncPngWriter&) = delete;

  /// Queues `rgba` (copied) for `file`. Rethrows the first failed write's exception, if an
  /// earlier frame failed (later frames are then not written).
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
  void recycle(std::vector<std::uint8_t>&& buffer);

  PngEncoder encoder_;
  std::atomic<long> written_{0};
  std::mutex spare_mutex_;
  std::vector<std::vector<std::uint8_t>> spare_;  // recycled frame buffers
  bench::WorkQueue queue_;  // last: its worker joins before the members it uses go
};

}  // namespace sidestep::render
