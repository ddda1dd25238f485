// Stage: frame_recorder (trial -> FrameSink wiring; rendering off by default and free when off).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "bench/experiment/frame_recorder.hpp"
#include "bench/trial/trial.hpp"
#include "sim/scenario.hpp"
#include "tests/render/video_probe.hpp"
#include "tests/skip.hpp"

using namespace sidestep;

namespace {

namespace fs = std::filesystem;

/// The robot at the origin, goal 20 m away in open space: the `direct` stack times out
/// after time_limit_s = 1.0 s, i.e. after the control ticks 0..9 (10 snapshots).
sim::Scenario open_scenario() {
  const std::string text =
      "map:\n"
      "  bounds: {min: [-5, -5], max: [25, 5]}\n"
      "  walls: [[[-5, -5], [25, -5]], [[-5, 5], [25, 5]]]\n"
      "robot: {start: [0, 0, 0]}\n"
      "goals: {points: [[20, 0]]}\n"
      "time_limit_s: 1.0\n";
  return sim::parse_scenario(text, "open.yaml");
}

fs::path fresh_dir(const std::string& name) {
  const auto d = fs::path(SIDESTEP_BINARY_DIR) / "test_bench_tmp" / "frames" / name;
  fs::remove_all(d);
  return d;
}

long count_files(const fs::path& dir) {
  long n = 0;
  if (fs::is_directory(dir))
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

render::FrameSinkOptions small_sink(const fs::path& dir, int every) {
  render::FrameSinkOptions o;
  o.frames_dir = dir;
  o.every = every;
  o.render.width = 80;
  o.render.height = 60;
  return o;
}

}  // namespace

TEST_CASE("frame_recorder combine_observers stays empty when nothing observes") {
  // run_trial builds snapshots only when TrialRequest::observer is set; an empty
  // combination must stay empty so a trial without --frames/--record builds none.
  CHECK_FALSE(static_cast<bool>(bench::combine_observers({})));
  CHECK_FALSE(static_cast<bool>(bench::combine_observers({bench::TickObserver{}, bench::TickObserver{}})));
  CHECK_FALSE(static_cast<bool>(bench::frame_observer(nullptr)));
  CHECK_FALSE(static_cast<bool>(bench::TrialRequest{}.observer));  // off by default
  int a = 0, b = 0;
  const auto both = bench::combine_observers(
      {[&](const bench::FrameSnapshot&) { ++a; }, {}, [&](const bench::FrameSnapshot&) { b += 2; }});
  both(bench::FrameSnapshot{});
  CHECK(a == 1);
  CHECK(b == 2);
}

TEST_CASE("frame_recorder a trial without an observer never touches the renderer") {
  const sim::Scenario s = open_scenario();
  const auto dir = fresh_dir("off");
  auto sink = std::make_shared<render::FrameSink>(small_sink(dir, 1));
  bench::TrialRequest req;
  req.scenario = &s;
  req.method = "direct";
  const bench::TrialResult without = bench::run_trial(req);  // observer not set
  CHECK(without.outcome == bench::Outcome::timeout);
  CHECK(sink->stats().snapshots_seen == 0);
  CHECK_FALSE(sink->stats().renderer_created);  // no GL context was ever made
  CHECK(count_files(dir) == 0);

  // The same trial observed: 10 snapshots (ticks 0..9), each one a frame at every = 1.
  req.observer = bench::frame_observer(sink);
  const bench::TrialResult with = bench::run_trial(req);
  sink->finish();
  CHECK(sink->stats().snapshots_seen == 10);
  CHECK(sink->stats().pngs_written == 10);
  CHECK(count_files(dir) == 10);
  // Rendering does not change the trial: same outcome, same bits.
  CHECK(with.outcome == without.outcome);
  CHECK(with.path_length_m == without.path_length_m);
  CHECK(with.sim_time_s == without.sim_time_s);

  // every = 4: the 1st, 5th and 9th snapshots -> ticks 0, 4, 8.
  const auto dir4 = fresh_dir("every4");
  auto sink4 = std::make_shared<render::FrameSink>(small_sink(dir4, 4));
  req.observer = bench::frame_observer(sink4);
  bench::run_trial(req);
  sink4->finish();
  CHECK(sink4->stats().frames_rendered == 3);
  for (const char* f : {"frame_000000.png", "frame_000004.png", "frame_000008.png"}) {
    CHECK(fs::exists(dir4 / f));
  }
  CHECK(render::read_png(dir4 / "frame_000004.png").width == 80);
}

TEST_CASE("frame_recorder writes a short trial as an mp4 through ffmpeg") {
  if (render::find_on_path("ffmpeg").empty()) {
    SIDESTEP_SKIP("ffmpeg is not on PATH (apt-get install ffmpeg)");
  }
  const sim::Scenario s = open_scenario();
  const auto dir = fresh_dir("video");
  fs::create_directories(dir);
  render::FrameSinkOptions o = small_sink(fs::path(), 2);  // video only, every 2nd tick
  o.video_file = dir / "open.mp4";
  o.video_fps = 5.0;
  auto sink = std::make_shared<render::FrameSink>(o);
  bench::TrialRequest req;
  req.scenario = &s;
  req.method = "direct";
  const bench::TrialResult without = bench::run_trial(req);
  req.observer = bench::frame_observer(sink);
  const bench::TrialResult with = bench::run_trial(req);
  sink->finish();
  // Ticks 0..9, every 2nd: 0, 2, 4, 6, 8 -> 5 frames of 80 x 60 (even: no padding).
  CHECK(sink->stats().video_frames == 5);
  CHECK(with.path_length_m == without.path_length_m);
  CHECK(with.min_clearance_m == without.min_clearance_m);
  REQUIRE(fs::exists(o.video_file));
  CHECK(render::testing::has_mp4_header(o.video_file));
  const fs::path ffprobe = render::find_on_path("ffprobe");
  if (ffprobe.empty()) {
    SIDESTEP_SKIP("ffprobe not on PATH: frame count and size of the mp4 not checked");
  }
  const auto probe = render::testing::probe_video(ffprobe, o.video_file);
  CHECK(probe.ok);
  CHECK(probe.frames == 5);
  CHECK(probe.width == 80);
  CHECK(probe.height == 60);
}
