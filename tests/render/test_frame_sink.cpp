// Stage: frame_sink (every N-th snapshot -> PNG frames, optional video through ffmpeg).
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/render/frame_sink.hpp"
#include "core/input_error.hpp"
#include "core/output_error.hpp"
#include "tests/render/scene_fixtures.hpp"
#include "tests/render/video_probe.hpp"
#include "tests/skip.hpp"

namespace sidestep::render {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const auto d = fs::path(SIDESTEP_BINARY_DIR) / "test_render_tmp" / "sink" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

long count_files(const fs::path& dir) {
  long n = 0;
  if (fs::is_directory(dir))
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

/// Sets PATH for the scope of a test, restoring it after (tests run one at a time).
struct ScopedPath {
  std::string saved;
  explicit ScopedPath(const std::string& path) {
    if (const char* p = std::getenv("PATH")) saved = p;
    ::setenv("PATH", path.c_str(), 1);
  }
  ~ScopedPath() { ::setenv("PATH", saved.c_str(), 1); }
};

/// A stand-in `ffmpeg` shell script in `dir` running `body`.
void fake_ffmpeg(const fs::path& dir, const std::string& body) {
  const auto f = dir / "ffmpeg";
  std::ofstream(f) << "#!/bin/sh\n" << body << "\n";
  ::chmod(f.c_str(), 0755);
}

FrameSinkOptions small_options(const fs::path& frames) {
  FrameSinkOptions o;
  o.frames_dir = frames;
  o.render = testing::small_view_options();
  return o;
}

}  // namespace

TEST_CASE("frame_sink creates nothing before a frame is due") {
  const auto dir = fresh_dir("lazy") / "frames";
  FrameSink sink(small_options(dir));
  // The directory exists (created up front, so a bad --frames fails before the trial),
  // but no GL context and no file until the first snapshot.
  CHECK(fs::is_directory(dir));
  CHECK_FALSE(sink.stats().renderer_created);
  CHECK(count_files(dir) == 0);
  const bench::MapView map = testing::wall_map();
  sink.consume(testing::wall_and_robot_scene(map));
  sink.finish();  // PNGs are encoded in the background: wait for them
  CHECK(sink.stats().renderer_created);
  CHECK(count_files(dir) == 1);
}

TEST_CASE("frame_sink renders every N-th snapshot into frame_TICK.png") {
  const auto dir = fresh_dir("every");
  FrameSinkOptions o = small_options(dir);
  o.every = 3;
  FrameSink sink(o);
  const bench::MapView map = testing::wall_map();
  bench::FrameSnapshot s = testing::wall_and_robot_scene(map);
  // Ticks 10..16 (7 snapshots): the 1st, 4th and 7th are due -> ticks 10, 13, 16.
  for (int k = 10; k <= 16; ++k) {
    s.tick = k;
    sink.consume(s);
  }
  sink.finish();
  CHECK(sink.stats().snapshots_seen == 7);
  CHECK(sink.stats().frames_rendered == 3);
  CHECK(sink.stats().pngs_written == 3);
  CHECK(count_files(dir) == 3);
  for (int k : {10, 13, 16}) CHECK(fs::exists(dir / ("frame_0000" + std::to_string(k) + ".png")));
  const DecodedImage img = read_png(sink.frame_path(13));
  CHECK(img.width == 100);
  CHECK(img.height == 100);
  // Decoded robot centre (pixel 70, 79; see scene_fixtures.hpp) keeps the robot colour.
  const std::size_t i = (79 * 100 + 70) * 4;
  CHECK(Rgba{img.rgba[i], img.rgba[i + 1], img.rgba[i + 2], img.rgba[i + 3]} == colors::robot);
}

TEST_CASE("frame_sink writes the same files with and without the background threads") {
  // Four ways: render thread on/off x PNG writer thread on/off; the decoded frames must
  // be identical, and differ from frame to frame (the robot moves).
  const bench::MapView map = testing::wall_map();
  Scan scan;  // the render thread draws from its own copy of the scan and the map
  scan.angle_min = -1.0;
  scan.angle_increment = 0.1;
  scan.range_min = 0.05;
  scan.range_max = 20.0;
  scan.ranges.assign(21, 1.5);
  std::vector<std::vector<std::vector<std::uint8_t>>> decoded;
  for (int way = 0; way < 4; ++way) {
    const auto dir = fresh_dir("ways" + std::to_string(way));
    FrameSinkOptions o = small_options(dir);
    o.background_png = (way & 1) != 0;
    o.background_render = (way & 2) != 0;
    FrameSink sink(o);
    bench::FrameSnapshot s = testing::wall_and_robot_scene(map);
    s.scan = &scan;
    for (int k = 0; k < 5; ++k) {
      s.tick = k;
      s.robot_pose.x = 2.0 + k;  // a different frame each time
      scan.sensor_pose = s.robot_pose;
      sink.consume(s);
    }
    sink.finish();
    CHECK(sink.stats().pngs_written == 5);
    CHECK(sink.stats().frames_rendered == 5);
    decoded.emplace_back();
    for (int k = 0; k < 5; ++k) decoded.back().push_back(read_png(sink.frame_path(k)).rgba);
  }
  for (int way = 1; way < 4; ++way) CHECK(decoded[static_cast<std::size_t>(way)] == decoded[0]);
  CHECK(decoded[0][0] != decoded[0][1]);
}

TEST_CASE("frame_sink reports a PNG that cannot be written, naming the file") {
  const auto dir = fresh_dir("unwritable");
  FrameSink sink(small_options(dir));
  fs::remove_all(dir);  // the directory disappears under the running sink
  std::ofstream(dir) << "now a file";
  const bench::MapView map = testing::wall_map();
  // The background writer fails; the error surfaces at the latest in finish().
  CHECK_THROWS_WITH(([&] {
                      for (int k = 0; k < 5; ++k) sink.consume(testing::wall_and_robot_scene(map));
                      sink.finish();
                    }()),
                    Catch::Contains("frame_000000.png"));
  fs::remove(dir);
}

TEST_CASE("frame_sink rejects bad options naming the option") {
  const auto dir = fresh_dir("bad");
  FrameSinkOptions o = small_options(dir);
  o.every = 0;
  CHECK_THROWS_WITH(FrameSink(o), Catch::Contains("--every") && Catch::Contains("'0'"));
  std::ofstream(dir / "a_file") << "x";
  o = small_options(dir / "a_file" / "frames");
  CHECK_THROWS_AS(FrameSink(o), OutputError);  // a path it cannot create is an I/O error
  CHECK(parse_frame_size("800x600") == std::pair<int, int>(800, 600));
  for (const char* bad : {"800", "800x", "x600", "800x600x", "8x8", "800 x 600", "-800x600"}) {
    INFO(bad);
    CHECK_THROWS_WITH(parse_frame_size(bad), Catch::Contains("--size"));
  }
}

TEST_CASE("frame_sink says clearly when ffmpeg is missing and keeps the PNG frames") {
  const auto dir = fresh_dir("noffmpeg");
  const auto empty_bin = fresh_dir("empty_bin");
  ScopedPath path(empty_bin.string());
  FrameSinkOptions o = small_options(dir / "frames");
  o.video_file = dir / "out.mp4";
  std::ostringstream log;
  FrameSink sink(o, &log);
  CHECK_THAT(log.str(), Catch::Contains("ffmpeg is not installed") &&
                            Catch::Contains("apt-get install ffmpeg") &&
                            Catch::Contains("PNG frames are still written"));
  const bench::MapView map = testing::wall_map();
  sink.consume(testing::wall_and_robot_scene(map));
  sink.finish();
  CHECK(sink.stats().pngs_written == 1);
  CHECK(sink.stats().video_frames == 0);
  CHECK_FALSE(fs::exists(dir / "out.mp4"));
  // The pipe on its own says the same and swallows frames.
  VideoPipe pipe(dir / "direct.mp4", 100, 100, 10.0);
  CHECK_FALSE(pipe.is_open());
  CHECK_THAT(pipe.status(), Catch::Contains("ffmpeg is not installed") &&
                                Catch::Contains("direct.mp4"));
  CHECK_FALSE(pipe.write_frame(std::vector<std::uint8_t>(100 * 100 * 4, 0)));
  CHECK_FALSE(pipe.finish());
}

TEST_CASE("frame_sink pipes raw RGBA frames to ffmpeg") {
  const auto dir = fresh_dir("pipe");
  const auto bin = fresh_dir("pipe_bin");
  // The stand-in writes its stdin to the last argument, the output file.
  fake_ffmpeg(bin, "for last; do :; done\n/bin/cat > \"$last\"");
  ScopedPath path(bin.string());
  FrameSinkOptions o = small_options(dir / "frames");
  o.video_file = dir / "out.mp4";
  std::ostringstream log;
  {
    FrameSink sink(o, &log);
    const bench::MapView map = testing::wall_map();
    for (int k = 0; k < 4; ++k) sink.consume(testing::wall_and_robot_scene(map));
    sink.finish();
    CHECK(sink.stats().video_frames == 4);
  }
  // 4 frames x 100 x 100 px x 4 bytes = 160000 bytes of raw video.
  CHECK(fs::file_size(dir / "out.mp4") == 160000);
  CHECK_THAT(log.str(), Catch::Contains("wrote 4 frames"));
}

TEST_CASE("frame_sink writes a real mp4 through ffmpeg") {
  if (find_on_path("ffmpeg").empty()) {
    SIDESTEP_SKIP("ffmpeg is not on PATH (apt-get install ffmpeg)");
  }
  const auto dir = fresh_dir("real_video");
  FrameSinkOptions o;  // video only: no PNG directory
  o.render = testing::small_view_options();
  o.render.width = 101;  // odd on both sides: ffmpeg pads to 102 x 76 for yuv420p
  o.render.height = 75;
  o.video_file = dir / "trial.mp4";
  std::ostringstream log;
  const bench::MapView map = testing::wall_map();
  bench::FrameSnapshot s = testing::wall_and_robot_scene(map);
  {
    FrameSink sink(o, &log);
    for (int k = 0; k < 12; ++k) {
      s.tick = k;
      s.robot_pose.x = 1.0 + 0.5 * k;  // the robot drives along the wall
      sink.consume(s);
    }
    sink.finish();
    CHECK(sink.stats().video_frames == 12);
    CHECK(sink.stats().pngs_written == 0);
  }
  CHECK_THAT(log.str(), Catch::Contains("wrote 12 frames to") && Catch::Contains("trial.mp4"));
  REQUIRE(fs::exists(o.video_file));
  CHECK(testing::has_mp4_header(o.video_file));
  const fs::path ffprobe = find_on_path("ffprobe");
  if (ffprobe.empty()) {
    SIDESTEP_SKIP("ffprobe not on PATH: frame count and size of the mp4 not checked");
  }
  const testing::VideoProbe probe = testing::probe_video(ffprobe, o.video_file);
  CHECK(probe.ok);
  CHECK(probe.frames == 12);
  CHECK(probe.width == 102);
  CHECK(probe.height == 76);
}

TEST_CASE("frame_sink survives an ffmpeg that dies (no SIGPIPE crash)") {
  const auto dir = fresh_dir("dies");
  const auto bin = fresh_dir("dies_bin");
  fake_ffmpeg(bin, "exit 1");
  ScopedPath path(bin.string());
  FrameSinkOptions o = small_options(dir / "frames");
  o.video_file = dir / "out.mp4";
  std::ostringstream log;
  FrameSink sink(o, &log);
  const bench::MapView map = testing::wall_map();
  // 40 KB per frame: the pipe buffer (64 KB) fills after two frames, then writes fail.
  for (int k = 0; k < 20; ++k) REQUIRE_NOTHROW(sink.consume(testing::wall_and_robot_scene(map)));
  sink.finish();
  CHECK(sink.stats().pngs_written == 20);
  CHECK(sink.stats().video_frames < 20);
  CHECK_THAT(log.str(), Catch::Contains("video:"));
}

}  // namespace sidestep::render
