#include "bench/render/png_io.hpp"

#include <png.h>
#include <zlib.h>

#include <array>
#include <csetjmp>
#include <cstring>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace sidestep::render {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

/// libpng reports errors through these: keep the message, jump back, print nothing.
struct PngErrorState {
  std::string message;
};
void on_png_error(png_structp png, png_const_charp message) {
  static_cast<PngErrorState*>(png_get_error_ptr(png))->message = message ? message : "";
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error(file.string() + ": " + what);
}

/// The image as palette indices, or false when it has more than 256 colours (ignoring
/// alpha). Consecutive equal pixels, the common case, skip the hash lookup.
bool to_indexed(const std::vector<std::uint8_t>& rgba, std::vector<std::uint8_t>& indices,
                std::vector<png_color>& palette) {
  constexpr std::size_t kSlots = 1024;  // open addressing, load <= 1/4
  std::array<std::uint32_t, kSlots> keys{};
  std::array<std::uint8_t, kSlots> values{};
  std::array<bool, kSlots> used{};
  const std::size_t n = rgba.size() / 4;
  indices.resize(n);
  palette.clear();
  std::uint32_t last_key = 0, last_word = 0;
  std::uint8_t last_index = 0;
  bool have_last = false;
  const std::uint8_t* data = rgba.data();
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t word;
    std::memcpy(&word, data + 4 * i, 4);
    if (have_last && word == last_word) {  // same RGBA as the previous pixel
      indices[i] = last_index;
      continue;
    }
    last_word = word;
    const std::uint8_t* p = data + 4 * i;
    const std::uint32_t key = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
    if (!have_last || key != last_key) {
      std::size_t slot = (key * 2654435761u) >> 22;  // top 10 bits: 0..1023
      while (used[slot] && keys[slot] != key) slot = (slot + 1) % kSlots;
      if (!used[slot]) {
        if (palette.size() == 256) return false;
        used[slot] = true;
        keys[slot] = key;
        values[slot] = static_cast<std::uint8_t>(palette.size());
        palette.push_back(png_color{p[0], p[1], p[2]});
      }
      last_key = key;
      last_index = values[slot];
      have_last = true;
    }
    indices[i] = last_index;
  }
  return true;
}

}  // namespace

void write_png(const std::filesystem::path& file, int width, int height,
               const std::vector<std::uint8_t>& rgba, const PngOptions& options) {
  PngEncoder(options).write(file, width, height, rgba);
}

void PngEncoder::write(const std::filesystem::path& file, int width, int height,
                       const std::vector<std::uint8_t>& rgba) {
  const PngOptions& options = options_;
  if (width <= 0 || height <= 0 ||
      rgba.size() != static_cast<std::size_t>(width) * height * 4) {
    fail(file, "write_png: buffer does not match " + std::to_string(width) + "x" +
                   std::to_string(height) + " RGBA");
  }
  FilePtr out(std::fopen(file.c_str(), "wb"));
  if (!out) fail(file, "cannot open for writing");
  PngErrorState error;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    fail(file, "libpng: out of memory");
  }
  std::vector<std::uint8_t>& indices = indices_;
  std::vector<png_color> palette;
  const bool indexed = options.indexed && to_indexed(rgba, indices, palette);
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    rows[static_cast<std::size_t>(y)] =
        indexed ? indices.data() + static_cast<std::size_t>(y) * width
                : const_cast<png_bytep>(rgba.data() + static_cast<std::size_t>(y) * width * 4);
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    out.reset();
    std::error_code ec;
    std::filesystem::remove(file, ec);
    fail(file, "libpng failed while writing: " + error.message);
  }
  png_init_io(png, out.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               indexed ? PNG_COLOR_TYPE_PALETTE : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (indexed) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  png_set_compression_level(png, options.compression_level);
  if (options.rle_strategy && indexed) png_set_compression_strategy(png, Z_RLE);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  if (!indexed) png_set_filler(png, 0, PNG_FILLER_AFTER);  // input rows carry a 4th byte to drop
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(out.get()) != 0) fail(file, "write failed (disk full?)");
}

DecodedImage read_png(const std::filesystem::path& file) {
  FilePtr in(std::fopen(file.c_str(), "rb"));
  if (!in) fail(file, "cannot open for reading");
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, in.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    fail(file, "not a PNG file");
  }
  PngErrorState error;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    fail(file, "libpng: out of memory");
  }
  DecodedImage image;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    fail(file, "corrupt PNG data: " + error.message);
  }
  png_init_io(png, in.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const png_byte color_type = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) == 16) png_set_strip_16(png);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA) {
    png_set_expand_gray_1_2_4_to_8(png);
    png_set_gray_to_rgb(png);
  }
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (!(color_type & PNG_COLOR_MASK_ALPHA)) png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.rgba.assign(static_cast<std::size_t>(image.width) * image.height * 4, 0);
  rows.resize(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    rows[static_cast<std::size_t>(y)] =
        image.rgba.data() + static_cast<std::size_t>(y) * image.width * 4;
  }
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace sidestep::render
