#pragma once
/// Turns a stream of snapshots into PNG frames (DIR/frame_TTTTTT.png, TTTTTT = the
/// snapshot's tick) and, optionally, a video through ffmpeg. Nothing is created before
/// the first frame is due: no thread, no GL context, no ffmpeg process; a sink that is
/// never fed costs nothing. By default a due snapshot is copied and drawn on a render
/// thread, so the trial runs on while llvmpipe draws; only pixels and files are made
/// there, no simulated value is touched, so trials keep their bits.
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "bench/io/work_queue.hpp"
#include "bench/render/async_png_writer.hpp"
#include "bench/render/frame_renderer.hpp"
#include "bench/render/png_io.hpp"
#include "bench/render/video_pipe.hpp"
#include "bench/snapshot/snapshot.hpp"

namespace sidestep::render {

struct FrameSinkOptions {
  std::filesystem::path frames_dir;  ///< PNG frames go here (created); empty: no PNGs
  int every = 1;                     ///< render every N-th snapshot, starting with the first
  RenderOptions render;              ///< frame size and what to draw
  PngOptions png;                    ///< compression (fast by default)
  bool background_png = true;        ///< encode PNGs on a worker thread (files only)
  bool background_render = true;     ///< draw on a render thread (snapshots are copied)
  int max_pending_snapshots = 4;     ///< with background_render: queued before consume() waits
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

  /// Counts the snapshot; renders and writes it if it is due (with background_render:
  /// copies it for the render thread). Throws std::runtime_error with the first failure
  /// of an earlier frame.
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
  /// A due snapshot with its own copies of what FrameSnapshot points to.
  struct OwnedSnapshot {
    bench::FrameSnapshot snapshot;
    std::optional<bench::MapView> map;
    std::optional<Scan> scan;
    std::vector<bench::Vec2> robot_trail;
  };
  /// Renders `snapshot` and hands the frame to the PNG writer and the video.
  void draw_and_write(const bench::FrameSnapshot& snapshot);
  /// Keeps the first failure's message (later ones are consequences).
  void latch_error(const std::string& message);
  void throw_if_failed();

  FrameSinkOptions options_;
  std::ostream* log_;
  bool want_video_ = false;
  bool finished_ = false;
  std::unique_ptr<FrameRenderer> renderer_;  // used by the render thread only, while it runs
  PngEncoder png_;                          // background_png == false
  std::unique_ptr<AsyncPngWriter> writer_;  // background_png == true, made with the renderer
  std::unique_ptr<VideoPipe> video_;
  mutable std::mutex mutex_;                // guards what follows
  FrameSinkStats stats_;
  std::string error_;                       // the first failure
  bool error_thrown_ = false;               // error_ already left as an exception (report it once)
  std::unique_ptr<bench::WorkQueue> render_queue_;  // background_render, made at the first due frame
};

/// Parses "WxH" (e.g. "800x600", 16..8192 per side) for `--size`. Throws
/// sidestep::InputError naming `option` and the text.
std::pair<int, int> parse_frame_size(const std::string& text, const std::string& option = "--size");

}  // namespace sidestep::render
