#include "bench/render/frame_sink.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <ostream>
#include <system_error>

#include "core/input_error.hpp"
#include "core/output_error.hpp"  // header-only error type; no sim code is linked

namespace sidestep::render {

FrameSink::FrameSink(FrameSinkOptions options, std::ostream* log)
    : options_(std::move(options)), log_(log), png_(options_.png) {
  if (options_.every < 1) {
    throw InputError(describe_input_error("", 0, "--every", "must be a whole number >= 1",
                                          std::to_string(options_.every)));
  }
  if (!(options_.video_fps > 0.0)) {
    throw InputError(describe_input_error("", 0, "video_fps", "must be > 0",
                                          std::to_string(options_.video_fps)));
  }
  if (!options_.frames_dir.empty()) {
    require_writable_dir(options_.frames_dir, "--frames");
  }
  // Here, on the caller's thread, before the render thread exists.
  if (!options_.frames_dir.empty() || !options_.video_file.empty()) {
    default_rasterizer_threads(options_.render.rasterizer_threads);
  }
  if (!options_.video_file.empty()) {
    if (find_on_path("ffmpeg").empty()) {
      if (log_) {
        *log_ << "sidestep: ffmpeg is not installed (apt-get install ffmpeg): not writing "
              << options_.video_file.string()
              << (options_.frames_dir.empty()
                      ? std::string()
                      : "; the PNG frames are still written to " + options_.frames_dir.string())
              << "\n";
      }
    } else {
      want_video_ = true;
    }
  }
}

FrameSink::~FrameSink() {
  const bool reported = error_thrown_;
  try {
    finish();
  } catch (const std::exception& e) {
    if (log_ && !reported) *log_ << "sidestep: " << e.what() << "\n";  // else reported by the throw
  }
}

FrameSinkStats FrameSink::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  FrameSinkStats s = stats_;
  if (writer_) s.pngs_written = writer_->written();
  return s;
}

std::filesystem::path FrameSink::frame_path(std::int64_t tick) const {
  char name[40];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(tick));
  return options_.frames_dir / name;
}

void FrameSink::throw_if_failed() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!error_.empty()) {
    error_thrown_ = true;
    throw OutputError(error_);
  }
}

void FrameSink::consume(const bench::FrameSnapshot& snapshot) {
  bool due = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    due = stats_.snapshots_seen % options_.every == 0;
    ++stats_.snapshots_seen;
  }
  if (!due || finished_) return;
  if (options_.frames_dir.empty() && !want_video_) return;
  if (!options_.background_render) {
    draw_and_write(snapshot);
    return;
  }
  auto owned = std::make_shared<OwnedSnapshot>(
      OwnedSnapshot{snapshot, std::nullopt, std::nullopt, {snapshot.robot_trail.begin(), snapshot.robot_trail.end()}});
  if (snapshot.map) owned->map.emplace(*snapshot.map);
  if (snapshot.scan) owned->scan.emplace(*snapshot.scan);
  // Point the snapshot at its own copies.
  if (owned->map) owned->snapshot.map = &*owned->map;
  if (owned->scan) owned->snapshot.scan = &*owned->scan;
  owned->snapshot.robot_trail = owned->robot_trail;
  if (!render_queue_) render_queue_ = std::make_unique<bench::WorkQueue>(1, options_.max_pending_snapshots);
  try {
    render_queue_->submit([this, owned] { draw_and_write(owned->snapshot); });
  } catch (const std::exception& e) {  // an earlier frame failed: the rest are dropped
    latch_error(e.what());
    throw_if_failed();
  }
}

void FrameSink::latch_error(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_.empty()) error_ = message;
}

void FrameSink::draw_and_write(const bench::FrameSnapshot& snapshot) {
  if (!renderer_) {
    auto renderer = std::make_unique<FrameRenderer>(options_.render);
    std::lock_guard<std::mutex> lock(mutex_);
    renderer_ = std::move(renderer);
    stats_.renderer_created = true;
    if (options_.background_png && !options_.frames_dir.empty()) {
      writer_ = std::make_unique<AsyncPngWriter>(options_.png);
    }
  }
  renderer_->render(snapshot);
  bool video_frame = false;
  if (want_video_) {
    if (!video_) {
      video_ = std::make_unique<VideoPipe>(options_.video_file, renderer_->width(),
                                           renderer_->height(), options_.video_fps);
    }
    video_frame = video_->write_frame(renderer_->rgba());
  }
  bool png_written = false;
  if (!options_.frames_dir.empty()) {
    if (writer_) {
      // The frame's buffer itself goes to the writer; the next frame is drawn into one the
      // writer has finished with.
      writer_->submit(frame_path(snapshot.tick), renderer_->width(), renderer_->height(),
                      renderer_->exchange_buffer(writer_->recycled_buffer()));
    } else {
      png_.write(frame_path(snapshot.tick), renderer_->width(), renderer_->height(),
                 renderer_->rgba());
      png_written = true;
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.frames_rendered;
  if (video_frame) ++stats_.video_frames;
  if (png_written) ++stats_.pngs_written;
}

void FrameSink::finish() {
  if (finished_) return;
  finished_ = true;
  try {
    if (render_queue_) render_queue_->wait();  // draws what is queued first
  } catch (const std::exception& e) {
    latch_error(e.what());
  }
  render_queue_.reset();
  if (video_) {
    video_->finish();
    if (log_) *log_ << "sidestep: " << video_->status() << "\n";
  }
  try {
    if (writer_) writer_->drain();
  } catch (const std::exception& e) {
    latch_error(e.what());
  }
  throw_if_failed();
}

std::pair<int, int> parse_frame_size(const std::string& text, const std::string& option) {
  int w = 0, h = 0;
  char tail = 0;
  const bool parsed = std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) == 2;
  if (!parsed || w < 16 || h < 16 || w > 8192 || h > 8192) {
    throw InputError(describe_input_error(
        "", 0, option, "expected WIDTHxHEIGHT in pixels, 16..8192 each, e.g. 800x600", text));
  }
  return {w, h};
}

}  // namespace sidestep::render
