#include "bench/render/frame_sink.hpp"

#include <cstdio>
#include <ostream>
#include <system_error>

#include "sim/input_error.hpp"  // header-only error type; no sim code is linked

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
    std::error_code ec;
    std::filesystem::create_directories(options_.frames_dir, ec);
    if (ec || !std::filesystem::is_directory(options_.frames_dir)) {
      throw InputError(describe_input_error("", 0, "--frames", "cannot create the directory: " +
                                                                   ec.message(),
                                            options_.frames_dir.string()));
    }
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
  try {
    finish();
  } catch (const std::exception& e) {
    if (log_) *log_ << "sidestep: " << e.what() << "\n";
  }
}

FrameSinkStats FrameSink::stats() const {
  FrameSinkStats s = stats_;
  if (writer_) s.pngs_written = writer_->written();
  return s;
}

std::filesystem::path FrameSink::frame_path(std::int64_t tick) const {
  char name[40];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(tick));
  return options_.frames_dir / name;
}

void FrameSink::consume(const bench::FrameSnapshot& snapshot) {
  const bool due = stats_.snapshots_seen % options_.every == 0;
  ++stats_.snapshots_seen;
  if (!due || finished_) return;
  if (options_.frames_dir.empty() && !want_video_) return;
  if (!renderer_) {
    renderer_ = std::make_unique<FrameRenderer>(options_.render);
    stats_.renderer_created = true;
    if (options_.background_png && !options_.frames_dir.empty()) {
      writer_ = std::make_unique<AsyncPngWriter>(options_.png);
    }
  }
  renderer_->render(snapshot);
  ++stats_.frames_rendered;
  if (want_video_) {
    if (!video_) {
      video_ = std::make_unique<VideoPipe>(options_.video_file, renderer_->width(),
                                           renderer_->height(), options_.video_fps);
    }
    if (video_->write_frame(renderer_->rgba())) ++stats_.video_frames;
  }
  if (!options_.frames_dir.empty()) {
    if (writer_) {
      // The frame's buffer itself goes to the writer; the next frame is drawn into one the
      // writer has finished with.
      writer_->submit(frame_path(snapshot.tick), renderer_->width(), renderer_->height(),
                      renderer_->exchange_buffer(writer_->recycled_buffer()));
    } else {
      png_.write(frame_path(snapshot.tick), renderer_->width(), renderer_->height(),
                 renderer_->rgba());
      ++stats_.pngs_written;
    }
  }
}

void FrameSink::finish() {
  if (finished_) return;
  finished_ = true;
  if (video_) {
    video_->finish();
    if (log_) *log_ << "sidestep: " << video_->status() << "\n";
  }
  if (writer_) writer_->drain();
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
