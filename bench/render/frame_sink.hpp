#pragma once
/// Turns a stream of snapshots into PNG frames (DIR/frame_TTTTTT.png, TTTTTT = the
/// snapshot's tick) and, optionally, a video through ffmpeg. Nothing is created before
/// the first frame is due: no GL context, no ffmpeg process; a sink that is never fed
/// costs nothing.
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "bench/render/async_png_writer.hpp"
#include "bench/render/frame_renderer.hpp"
#include "bench/render/png_io.hpp"
#include "bench/render/video_pipe.hpp"
#include "bench/snapshot.hpp"

namespace sidestep::render {

struct FrameSinkOptions {
  std::filesystem::path frames_dir;  ///< PNG frames go here (created); empty: no PNGs
  int every = 1;                     ///< render every N-th snapshot, starting with the first
  RenderOptions render;              ///< frame size and what to draw
  PngOptions png;                    ///< compression (fast by default)
  bool background_png = true;        ///< encode PNGs on a worker thread (files only)
  std::filesystem::path video_file;  ///< e.g. run.mp4; empty: no video
  double video_fps = 10.0;           ///< [1/s] playback rate; 10 / every is real time at 10 Hz
};

/// What a sink has done so far.
struct FrameSinkStats {
  long snapshots_seen = 0;     ///< every snapshot passed to consume()
  long frames_rendered = 0;    ///< snapshots that were due and got drawn
  long pngs_written = 0;       ///< files completed (with background_png: so far)
  long video_frames = 0;
  bool renderer_created = false;  ///< whether the OSMesa context exists
};

class FrameSink {
 public:
  /// Validates the options and creates frames_dir. Throws sidestep::InputError naming
  /// the option and value (`every` < 1, a directory that cannot be created). When a video
  /// is asked for and ffmpeg is not on PATH, says so on `log` once, here.
  explicit FrameSink(FrameSinkOptions options, std::ostream* log = nullptr);
  ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  /// Counts the snapshot; renders and writes it if it is due.
  void consume(const bench::FrameSnapshot& snapshot);
  /// Waits for the queued PNGs, closes the video (waits for ffmpeg) and reports the
  /// video's fate on `log`. Idempotent. Throws std::runtime_error naming the file if a PNG
  /// could not be written (consume() throws it too, once it is known).
  void finish();

  FrameSinkStats stats() const;
  const FrameSinkOptions& options() const { return options_; }
  /// The PNG path for `tick` (DIR/frame_000123.png).
  std::filesystem::path frame_path(std::int64_t tick) const;

 private:
  FrameSinkOptions options_;
  std::ostream* log_;
  bool want_video_ = false;
  bool finished_ = false;
  std::unique_ptr<FrameRenderer> renderer_;
  PngEncoder png_;                          // background_png == false
  std::unique_ptr<AsyncPngWriter> writer_;  // background_png == true, made with the renderer
  std::unique_ptr<VideoPipe> video_;
  FrameSinkStats stats_;
};

/// Parses "WxH" (e.g. "800x600", 16..8192 per side) for `--size`. Throws
/// sidestep::InputError naming `option` and the text.
std::pair<int, int> parse_frame_size(const std::string& text, const std::string& option = "--size");

}  // namespace sidestep::render
