#pragma once
/// PNG files with libpng: writing rendered frames, and reading them back (tests, tools).
#include <cstdint>
#include <filesystem>
#include <vector>

namespace sidestep::render {

/// How a frame is compressed. Frames favour speed: a rendered frame has a few dozen flat
/// colours, so it is written as an 8-bit indexed PNG (a quarter of the RGBA bytes) whose
/// rows go through row_deflate.hpp (runs and copies of the row above, fixed Huffman codes)
/// instead of zlib. Without `row_deflate`, or for RGB images, zlib compresses at
/// `compression_level` (with Z_RLE for indexed images when `rle_strategy`).
struct PngOptions {
  int compression_level = 1;  ///< zlib level 0..9 (1 = Z_BEST_SPEED), zlib path only
  bool rle_strategy = true;   ///< zlib Z_RLE for indexed images (never for RGB: no runs)
  bool indexed = true;        ///< palette PNG when the image has <= 256 colours, else RGB
  bool row_deflate = true;    ///< indexed images: our row/run deflate instead of zlib
};

/// Writes `rgba` (width*height*4 bytes, rows top to bottom) as an 8-bit indexed or RGB
/// PNG (the alpha channel, always opaque in rendered frames, is dropped). Throws std::runtime_error naming the
/// file on any failure; a partial file is removed.
void write_png(const std::filesystem::path& file, int width, int height,
               const std::vector<std::uint8_t>& rgba, const PngOptions& options = {});

/// write_png with scratch buffers kept between calls: a frame sink writes hundreds of
/// frames of one size, and reusing the index and output buffers saves allocations (and
/// their page faults) per frame.
class PngEncoder {
 public:
  explicit PngEncoder(PngOptions options = {}) : options_(options) {}
  /// As write_png.
  void write(const std::filesystem::path& file, int width, int height,
             const std::vector<std::uint8_t>& rgba);

 private:
  PngOptions options_;
  std::vector<std::uint8_t> indexed_rows_;  // filter byte + indices, per row
  std::vector<std::uint8_t> idat_;          // the zlib stream of indexed_rows_
};

/// A decoded image, RGBA 8-bit, rows top to bottom.
struct DecodedImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

/// Reads any 8/16-bit PNG and converts it to RGBA8. Throws std::runtime_error naming
/// the file when it cannot be opened or is not a valid PNG.
DecodedImage read_png(const std::filesystem::path& file);

}  // namespace sidestep::render
