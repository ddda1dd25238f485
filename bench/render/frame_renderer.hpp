#pragma once
/// Off-screen top-down rendering of one FrameSnapshot with OSMesa (software OpenGL:
/// no X, no GPU). The renderer only reads the const snapshot; sim, tracker and planner
/// do not know it exists. Fixed-function GL 1.x, no blending, no antialiasing: every
/// pixel is exactly one of the named colours in colors.hpp.
#include <cstdint>
#include <optional>
#include <vector>

#include "bench/render/colors.hpp"
#include "bench/snapshot/snapshot.hpp"

namespace sidestep::render {

using planner::Vec2;

/// An axis-aligned world rectangle [m].
struct ViewBox {
  Vec2 min = Vec2::Zero();  ///< [m] lower-left corner
  Vec2 max = Vec2::Zero();  ///< [m] upper-right corner
};

/// What to draw and how. Sizes in pixels are independent of the world scale.
struct RenderOptions {
  int width = 800;                 ///< [px] frame width
  int height = 600;                ///< [px] frame height
  std::optional<ViewBox> view;     ///< [m] fixed world extent; unset: the map's bounds,
                                   ///< else everything in the snapshot, padded by `margin_m`
  double margin_m = 0.5;           ///< [m] padding around the automatic extent
  bool draw_scan_area = true;      ///< the pale polygon the lidar sees (as Fig. 5)
  bool draw_scan_hits = true;      ///< one dot per finite return
  bool draw_scan_beams = false;    ///< one line per beam (busy with 751 beams)
  double wall_width_px = 3.0;      ///< [px] map wall line width
  double line_width_px = 2.0;      ///< [px] paths, segments, outlines
  double velocity_arrow_s = 1.0;   ///< [s] a track's arrow is its velocity times this
  int label_cell_px = 2;           ///< [px] side of one cell of the 3x5 digit font
  bool draw_clock = true;          ///< sim time in the top-left corner
  /// llvmpipe rasterizer threads (its LP_NUM_THREADS) when the process makes its first
  /// context, unless the environment already sets it; -1: llvmpipe's default, one per
  /// core. 0 draws in the calling thread: on 2 shared cores handing each frame to 2
  /// threads cost more CPU (0.87 against 0.75 ms per 800x600 frame) than it saved, and a
  /// FrameSink already draws on its own thread.
  int rasterizer_threads = 0;
};

/// Sets LP_NUM_THREADS to `threads` unless it is set or `threads` < 0. llvmpipe reads it
/// once, at the process's first context; call it before that, and before other threads
/// might read the environment.
void default_rasterizer_threads(int threads);

/// One OSMesa context and RGBA buffer of a fixed size, created once and reused for every
/// frame. Not copyable; use one per thread.
class FrameRenderer {
 public:
  /// Creates the context. Throws std::runtime_error if OSMesa cannot create it or the
  /// size is not positive.
  explicit FrameRenderer(const RenderOptions& options = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// Draws `snapshot` into the buffer (replacing the previous frame).
  void render(const bench::FrameSnapshot& snapshot);

  int width() const { return options_.width; }
  int height() const { return options_.height; }
  /// RGBA, 4 bytes per pixel, rows top to bottom (row 0 is the top of the image).
  const std::vector<std::uint8_t>& rgba() const { return buffer_; }
  /// Hands out the buffer holding the last frame and renders from now on into `next`
  /// (resized to the frame size; its contents do not matter): a sink passes frames on
  /// without copying them. rgba() is `next` until the next render().
  std::vector<std::uint8_t> exchange_buffer(std::vector<std::uint8_t> next);
  /// The pixel at column x, row y (row 0 at the top).
  Rgba pixel(int x, int y) const;
  /// The world extent of the last frame (the requested extent widened to the aspect ratio).
  const ViewBox& view() const { return view_; }
  /// The pixel (column, row from the top) that covers world point p in the last frame,
  /// or nullopt if p is outside it.
  std::optional<std::pair<int, int>> world_to_pixel(const Vec2& p) const;
  /// Frames drawn by this renderer so far.
  long frames_rendered() const { return frames_rendered_; }

 private:
  RenderOptions options_;
  std::vector<std::uint8_t> buffer_;
  void* context_ = nullptr;  // OSMesaContext, kept opaque so callers need no GL headers
  const std::uint8_t* bound_buffer_ = nullptr;  // the buffer OSMesa draws into
  ViewBox view_;
  long frames_rendered_ = 0;
};

/// The world extent `render` uses for `snapshot` before widening to the aspect ratio.
ViewBox automatic_view(const bench::FrameSnapshot& snapshot, double margin_m);

/// `box` grown symmetrically along one axis so that its aspect ratio is width:height.
ViewBox fit_aspect(const ViewBox& box, int width, int height);

}  // namespace sidestep::render
