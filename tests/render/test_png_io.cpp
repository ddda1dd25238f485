// Stage: png_io (libpng writing of frames, and reading them back).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "bench/render/png_io.hpp"
#include "tests/render/scene_fixtures.hpp"

namespace sidestep::render {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  const auto d = std::filesystem::path(SIDESTEP_BINARY_DIR) / "test_render_tmp" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("png_io writes a rendered frame that decodes to the same pixels") {
  RenderOptions o = testing::small_view_options();
  o.width = 120;  // not square: checks width and height are not swapped
  o.height = 80;
  FrameRenderer r(o);
  const bench::MapView map = testing::wall_map();
  r.render(testing::wall_and_robot_scene(map));
  const auto file = temp_dir("png") / "frame.png";
  write_png(file, r.width(), r.height(), r.rgba());
  const DecodedImage img = read_png(file);
  CHECK(img.width == 120);
  CHECK(img.height == 80);
  // RGB is written and read back as RGBA with opaque alpha: identical bytes.
  CHECK(img.rgba == r.rgba());
}

TEST_CASE("png_io reads back every compression level") {
  const std::vector<std::uint8_t> rgba = {255, 0, 0, 255, 0, 255, 0, 255,
                                          0, 0, 255, 255, 10, 20, 30, 255};
  const auto dir = temp_dir("levels");
  for (int level : {0, 1, 9}) {
    for (bool rle : {false, true}) {
      const auto file = dir / ("l" + std::to_string(level) + (rle ? "r" : "") + ".png");
      write_png(file, 2, 2, rgba, PngOptions{level, rle, level != 9, false});
      const DecodedImage img = read_png(file);
      CHECK(img.rgba == rgba);
    }
  }
}

TEST_CASE("png_io falls back to RGB beyond 256 colours") {
  // 20 x 20 = 400 pixels, all different: no palette fits, the RGB path must round-trip.
  std::vector<std::uint8_t> rgba;
  for (int i = 0; i < 400; ++i) {
    rgba.insert(rgba.end(), {static_cast<std::uint8_t>(i % 256), static_cast<std::uint8_t>(i / 256),
                             static_cast<std::uint8_t>(7 * i % 256), 255});
  }
  const auto dir = temp_dir("many");
  write_png(dir / "many.png", 20, 20, rgba);
  CHECK(read_png(dir / "many.png").rgba == rgba);
  // A rendered frame (a few dozen colours) is indexed: 1 byte per pixel before deflate,
  // so it is smaller than the same frame forced to RGB.
  RenderOptions o = testing::small_view_options();
  FrameRenderer r(o);
  const bench::MapView map = testing::wall_map();
  r.render(testing::wall_and_robot_scene(map));
  write_png(dir / "indexed.png", 100, 100, r.rgba());
  write_png(dir / "rgb.png", 100, 100, r.rgba(), PngOptions{1, false, false});
  CHECK(std::filesystem::file_size(dir / "indexed.png") <
        std::filesystem::file_size(dir / "rgb.png"));
  CHECK(read_png(dir / "indexed.png").rgba == read_png(dir / "rgb.png").rgba);
}

TEST_CASE("png_io writes indexed frames with row_deflate and with zlib to the same pixels") {
  // A rendered frame (runs, rows repeating the row above) and a noisy 256-colour image
  // (mostly literals): both paths must decode, through libpng and zlib's Adler-32 check,
  // to the input.
  RenderOptions o = testing::small_view_options();
  o.width = 230;
  o.height = 170;
  FrameRenderer r(o);
  const bench::MapView map = testing::wall_map();
  r.render(testing::wall_and_robot_scene(map));
  std::vector<std::uint8_t> noisy(64 * 48 * 4);
  std::uint32_t state = 12345;
  for (std::size_t i = 0; i < noisy.size(); i += 4) {
    state = state * 1664525u + 1013904223u;  // fixed LCG: the same image every run
    const auto v = static_cast<std::uint8_t>(state >> 24);
    noisy[i] = v;
    noisy[i + 1] = static_cast<std::uint8_t>(255 - v);
    noisy[i + 2] = 7;
    noisy[i + 3] = 255;
  }
  const auto dir = temp_dir("row_deflate");
  struct Image {
    const char* name;
    int width, height;
    const std::vector<std::uint8_t>* rgba;
  };
  for (const Image& im : {Image{"frame", 230, 170, &r.rgba()}, Image{"noisy", 64, 48, &noisy}}) {
    INFO(im.name);
    PngOptions ours, zlib;
    zlib.row_deflate = false;
    write_png(dir / (std::string(im.name) + "_ours.png"), im.width, im.height, *im.rgba, ours);
    write_png(dir / (std::string(im.name) + "_zlib.png"), im.width, im.height, *im.rgba, zlib);
    const DecodedImage a = read_png(dir / (std::string(im.name) + "_ours.png"));
    const DecodedImage b = read_png(dir / (std::string(im.name) + "_zlib.png"));
    CHECK(a.width == im.width);
    CHECK(a.height == im.height);
    CHECK(a.rgba == *im.rgba);
    CHECK(b.rgba == *im.rgba);
  }
  // The frame is flat colour: far below its 230 x 171 = 39330 bytes of filtered rows.
  CHECK(std::filesystem::file_size(dir / "frame_ours.png") < 4000);
}

TEST_CASE("png_io reports bad input naming the file") {
  const auto dir = temp_dir("bad");
  const auto junk = dir / "junk.png";
  std::ofstream(junk) << "not a png";
  CHECK_THROWS_WITH(read_png(junk), Catch::Contains("junk.png") && Catch::Contains("not a PNG"));
  CHECK_THROWS_WITH(read_png(dir / "missing.png"), Catch::Contains("missing.png"));
  // Truncated: a valid PNG cut in half.
  const std::vector<std::uint8_t> rgba(64 * 64 * 4, 128);
  const auto good = dir / "good.png";
  write_png(good, 64, 64, rgba, PngOptions{0, false, false});
  const auto size = std::filesystem::file_size(good);
  std::filesystem::resize_file(good, size / 2);
  CHECK_THROWS_AS(read_png(good), std::runtime_error);
  // Mismatched buffer.
  CHECK_THROWS_WITH(write_png(dir / "x.png", 3, 3, rgba), Catch::Contains("x.png"));
  CHECK_THROWS_WITH(write_png(dir / "no_such_dir" / "x.png", 64, 64, rgba),
                    Catch::Contains("cannot open"));
}

}  // namespace sidestep::render
