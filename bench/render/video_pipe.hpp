#pragma once
/// Raw RGBA frames piped into an ffmpeg child process that encodes a video file.
/// ffmpeg is optional: when it is not on PATH, or it fails, the pipe says so in
/// `status()` and swallows frames; it never crashes the caller (SIGPIPE is blocked
/// around each write, so a dead ffmpeg shows up as a failed write).
#include <cstdint>
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace sidestep::render {

/// The full path of an executable `program` found on $PATH, or empty.
std::filesystem::path find_on_path(const std::string& program);

class VideoPipe {
 public:
  /// Starts `ffmpeg -f rawvideo -pix_fmt rgba -s WxH -r FPS -i - ... file`, spawned
  /// directly (posix_spawnp, no shell, so any file name is safe). Odd sizes are padded
  /// to even for yuv420p.
  VideoPipe(const std::filesystem::path& file, int width, int height, double fps);
  ~VideoPipe();
  VideoPipe(const VideoPipe&) = delete;
  VideoPipe& operator=(const VideoPipe&) = delete;

  /// Whether frames are being accepted.
  bool is_open() const { return fd_ >= 0; }
  /// Writes one frame (width*height*4 bytes, rows top to bottom); false (and closed)
  /// if ffmpeg is gone or the size is wrong.
  bool write_frame(const std::vector<std::uint8_t>& rgba);
  /// Closes ffmpeg's input and waits for it; true if it exited with status 0 after at
  /// least one frame. Idempotent.
  bool finish();
  /// A human-readable state: "writing FILE", "wrote N frames to FILE", or why not.
  const std::string& status() const { return status_; }
  long frames_written() const { return frames_; }

 private:
  std::filesystem::path file_;
  std::size_t frame_bytes_ = 0;
  int fd_ = -1;
  pid_t child_ = -1;
  long frames_ = 0;
  bool ok_ = false;
  std::string status_;
};

}  // namespace sidestep::render
