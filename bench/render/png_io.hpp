#pragma once
/// PNG files with libpng: writing rendered frames, and reading them back (tests, tools).
#include <cstdint>
#include <filesystem>
#include <vector>

namespace sidestep::render {

/// How a frame is compressed. Frames favour speed: zlib level 1 with the RLE strategy
/// and no row filter keeps an 800x600 frame to a few milliseconds.
struct PngOptions {
  int compression_level = 1;  ///< zlib level 0..9 (1 = Z_BEST_SPEED)
  bool rle_strategy = true;   ///< zlib Z_RLE: fast and good on flat synthetic images
};

/// Writes `rgba` (width*height*4 bytes, rows top to bottom) as an 8-bit RGB PNG (the
/// alpha channel, always opaque here, is dropped). Throws std::runtime_error naming the
/// file on any failure; a partial file is removed.
void write_png(const std::filesystem::path& file, int width, int height,
               const std::vector<std::uint8_t>& rgba, const PngOptions& options = {});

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
