#include "bench/render/async_png_writer.hpp"

#include <algorithm>
#include <stdexcept>

namespace sidestep::render {

AsyncPngWriter::AsyncPngWriter(PngOptions options, int max_pending)
    : encoder_(options), max_pending_(static_cast<std::size_t>(std::max(1, max_pending))) {
  worker_ = std::thread([this] { work(); });
}

AsyncPngWriter::~AsyncPngWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void AsyncPngWriter::throw_if_failed_locked() {
  if (!error_.empty()) throw std::runtime_error(error_);
}

void AsyncPngWriter::submit(const std::filesystem::path& file, int width, int height,
                            const std::vector<std::uint8_t>& rgba) {
  std::vector<std::uint8_t> copy = recycled_buffer();
  copy.assign(rgba.begin(), rgba.end());
  submit(file, width, height, std::move(copy));
}

void AsyncPngWriter::submit(const std::filesystem::path& file, int width, int height,
                            std::vector<std::uint8_t>&& rgba) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < max_pending_ || !error_.empty(); });
  throw_if_failed_locked();
  queue_.push_back(Job{file, width, height, std::move(rgba)});
  lock.unlock();
  changed_.notify_all();
}

std::vector<std::uint8_t> AsyncPngWriter::recycled_buffer() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (spare_.empty()) return {};
  std::vector<std::uint8_t> buffer = std::move(spare_.back());
  spare_.pop_back();
  return buffer;
}

void AsyncPngWriter::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return (queue_.empty() && !busy_) || !error_.empty(); });
  throw_if_failed_locked();
}

long AsyncPngWriter::written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

void AsyncPngWriter::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping and drained
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    std::string failure;
    try {
      encoder_.write(job.file, job.width, job.height, job.rgba);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    lock.lock();
    busy_ = false;
    if (failure.empty()) {
      ++written_;
    } else if (error_.empty()) {
      error_ = failure;
    }
    spare_.push_back(std::move(job.rgba));
    changed_.notify_all();
  }
}

}  // namespace sidestep::render
