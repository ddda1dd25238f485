#include "bench/render/async_png_writer.hpp"

#include <memory>

namespace sidestep::render {

AsyncPngWriter::AsyncPngWriter(PngOptions options, int max_pending) : encoder_(options), queue_(1, max_pending) {}

void AsyncPngWriter::submit(const std::filesystem::path& file, int width, int height,
                            const std::vector<std::uint8_t>& rgba) {
  std::vector<std::uint8_t> copy = recycled_buffer();
  copy.assign(rgba.begin(), rgba.end());
  submit(file, width, height, std::move(copy));
}

void AsyncPngWriter::submit(const std::filesystem::path& file, int width, int height,
                            std::vector<std::uint8_t>&& rgba) {
  auto frame = std::make_shared<std::vector<std::uint8_t>>(std::move(rgba));
  queue_.submit([this, file, width, height, frame] {
    encoder_.write(file, width, height, *frame);
    ++written_;
    recycle(std::move(*frame));
  });
}

std::vector<std::uint8_t> AsyncPngWriter::recycled_buffer() {
  std::lock_guard<std::mutex> lock(spare_mutex_);
  if (spare_.empty()) return {};
  std::vector<std::uint8_t> buffer = std::move(spare_.back());
  spare_.pop_back();
  return buffer;
}

void AsyncPngWriter::recycle(std::vector<std::uint8_t>&& buffer) {
  std::lock_guard<std::mutex> lock(spare_mutex_);
  spare_.push_back(std::move(buffer));
}

void AsyncPngWriter::drain() { queue_.wait(); }

long AsyncPngWriter::written() const { return written_.load(); }

}  // namespace sidestep::render
