#include "bench/render/png_io.hpp"

#include "bench/render/row_deflate.hpp"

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

/// The adler32 modulus (RFC 1950).
constexpr std::uint64_t kAdlerBase = 65521;

/// Whether the 8 RGBA pixels at `p` all equal `word` (branch-free, so it vectorises).
bool same_8_pixels(const std::uint8_t* p, std::uint32_t word) {
  std::uint32_t differ = 0;
  for (int k = 0; k < 8; ++k) {
    std::uint32_t v;
    std::memcpy(&v, p + 4 * k, 4);
    differ |= v ^ word;
  }
  return differ == 0;
}

/// The image as palette indices laid out as PNG's filtered rows: each row is one filter
/// byte (0, none) and `width` indices. False when it has more than 256 colours (ignoring
/// alpha). A frame is mostly long runs of one colour: each run costs one hash lookup, a
/// scan for its end within the row (eight pixels per step), one memset, and one step of
/// the rows' Adler-32, which a run of n bytes v advances in closed form:
/// b += n a + v n (n + 1) / 2, a += n v (mod 65521).
bool to_indexed_rows(const std::vector<std::uint8_t>& rgba, int width, int height,
                     std::vector<std::uint8_t>& rows, std::vector<png_color>& palette,
                     std::uint32_t& rows_adler32) {
  constexpr std::size_t kSlots = 1024;  // open addressing, load <= 1/4
  std::array<std::uint32_t, kSlots> keys{};
  std::array<std::uint8_t, kSlots> values{};
  std::array<bool, kSlots> used{};
  const auto w = static_cast<std::size_t>(width);
  rows.resize((w + 1) * static_cast<std::size_t>(height));
  palette.clear();
  std::uint64_t a = 1, b = 0;
  for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
    const std::uint8_t* src = rgba.data() + y * w * 4;
    std::uint8_t* dst = rows.data() + y * (w + 1);
    *dst++ = 0;  // filter type none
    b = (b + a) % kAdlerBase;
    std::size_t x = 0;
    while (x < w) {
      std::uint32_t word;
      std::memcpy(&word, src + 4 * x, 4);
      std::size_t end = x + 1;
      while (end + 8 <= w && same_8_pixels(src + 4 * end, word)) end += 8;
      for (std::uint32_t one; end < w; ++end) {
        std::memcpy(&one, src + 4 * end, 4);
        if (one != word) break;
      }
      const std::uint8_t* p = src + 4 * x;
      const std::uint32_t key = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
      std::size_t slot = (key * 2654435761u) >> 22;  // top 10 bits: 0..1023
      while (used[slot] && keys[slot] != key) slot = (slot + 1) % kSlots;
      if (!used[slot]) {
        if (palette.size() == 256) return false;
        used[slot] = true;
        keys[slot] = key;
        values[slot] = static_cast<std::uint8_t>(palette.size());
        palette.push_back(png_color{p[0], p[1], p[2]});
      }
      const std::uint8_t v = values[slot];
      const std::uint64_t n = end - x;
      std::memset(dst + x, v, n);
      b = (b + n * a + v * (n * (n + 1) / 2)) % kAdlerBase;
      a = (a + n * v) % kAdlerBase;
      x = end;
    }
  }
  rows_adler32 = static_cast<std::uint32_t>((b << 16) | a);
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
  std::vector<png_color> palette;
  std::uint32_t rows_adler32 = 0;
  const bool indexed = options.indexed &&
                       to_indexed_rows(rgba, width, height, indexed_rows_, palette, rows_adler32);
  const auto row_stride = static_cast<std::size_t>(width) + 1;  // indexed: filter byte + row
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    rows[static_cast<std::size_t>(y)] =
        indexed ? indexed_rows_.data() + static_cast<std::size_t>(y) * row_stride + 1
                : const_cast<png_bytep>(rgba.data() + static_cast<std::size_t>(y) * width * 4);
  }
  // Deflate reaches back at most 32 KB: wider rows (never a frame, <= 8192 px) use zlib.
  // volatile: read after setjmp (GCC's -Wclobbered).
  const volatile bool own_deflate = indexed && options.row_deflate && row_stride <= 32768;
  if (own_deflate) {
    deflate_rows(indexed_rows_.data(), indexed_rows_.size(), row_stride, rows_adler32, idat_);
  }
  PngErrorState error;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    fail(file, "libpng: out of memory");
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
  if (own_deflate) {
    // libpng writes the signature, IHDR, PLTE and every chunk's CRC; the image data is
    // already one zlib stream of the filtered rows, written as a single IDAT chunk.
    png_write_info(png, info);
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), idat_.data(), idat_.size());
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  } else {
    png_set_compression_level(png, options.compression_level);
    if (options.rle_strategy && indexed) png_set_compression_strategy(png, Z_RLE);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    // The indices come from the palette built above: libpng's per-byte range check is moot.
    if (indexed) png_set_check_for_invalid_index(png, 0);
    png_write_info(png, info);
    if (!indexed) png_set_filler(png, 0, PNG_FILLER_AFTER);  // input rows carry a 4th byte to drop
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
  }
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
