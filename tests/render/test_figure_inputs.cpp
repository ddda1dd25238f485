// Stage: figure_inputs (Fig. 7/8 panels from a trial's ticks).
#include <catch2/catch.hpp>

#include <numbers>

#include "bench/render/figure_inputs.hpp"

namespace sidestep::render {
namespace {

/// 31 ticks at 10 Hz (t = 0.0 .. 3.0 s): the robot at x = 0.07 k with its heading creeping
/// past +pi at tick 20 (kept wrapped, as recorded), obstacle 3 at x = 5 - 0.08 k.
TrialRecording recording() {
  TrialRecording rec;
  rec.method = "tracker";
  rec.scenario = "head_on.yaml";
  for (int k = 0; k <= 30; ++k) {
    double theta = 3.0 + 0.01 * k;  // 3.20 at k = 20 > pi: wrapped
    if (theta > std::numbers::pi) theta -= 2.0 * std::numbers::pi;
    RecordedTick t;
    t.tick = k;
    t.t = 0.1 * k;
    t.robot = Pose2{0.07 * k, 0.0, theta};
    t.v = 0.7;
    t.omega = 0.1;
    t.agents.push_back(RecordedAgent{3, "cylinder", Vec2(5.0 - 0.08 * k, 0.1), Vec2(-0.8, 0.0), 0.3});
    rec.ticks.push_back(t);
  }
  return rec;
}

}  // namespace

TEST_CASE("figure_inputs samples footprints every 0.2 s") {
  const TrialRecording rec = recording();
  const TrajectoryPanel p = trajectory_panel(rec, "(a)");
  // t = 0.0, 0.2, ..., 3.0: 16 footprints each for the robot and obstacle 3.
  REQUIRE(p.series.size() == 2);
  CHECK(p.series[0].is_robot);
  CHECK(p.series[0].samples.size() == 16);
  CHECK(p.series[1].label == "cylinder 3");
  CHECK(p.series[1].radius == Approx(0.3));
  CHECK(p.series[1].samples.size() == 16);
  CHECK(p.series[0].samples[3].t == Approx(0.6));
  CHECK(p.series[0].samples[3].position.x() == Approx(0.42));  // tick 6: 0.07 * 6
  // Every 0.5 s instead: t = 0, 0.5, ..., 3.0 -> 7.
  CHECK(trajectory_panel(rec, "", 0.177, 0.5).series[0].samples.size() == 7);
}

TEST_CASE("figure_inputs unwraps the heading for Fig. 8") {
  const TrialRecording rec = recording();
  const MotionPanel m = motion_panel(rec, "(a)");
  REQUIRE(m.samples.size() == 31);
  // Unwrapped: theta_k = 3.0 + 0.01 k, continuous through pi: 3.30 at k = 30.
  CHECK(m.samples[30].theta == Approx(3.30).margin(1e-6));
  CHECK(m.samples[30].v == Approx(0.7));
  CHECK(m.samples[30].omega == Approx(0.1));
}

}  // namespace sidestep::render
