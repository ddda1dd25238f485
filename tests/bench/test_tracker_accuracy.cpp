// The tracker against the simulator's ground truth: 3 two-legged people cross in front of a
// moving robot. CLEAR MOT (0.75 m gate) of the confirmed dynamic tracks, and the velocity
// RMSE of tracks older than 1 s. Uses sim::World directly; the tracker gets the scans only.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "bench/trial/stack_proposed.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"
#include "tracker/clear_mot.hpp"
#include "tracker/tracker.hpp"

using namespace sidestep;

namespace {

// A 30 x 20 m hall; the robot drives +x at 0.4 m/s from (0, 0). The people cross its path
// at x = 3.5, 5.5 and 7.5 m at 1.0, 0.8 and 1.2 m/s, alternating direction, all walking from
// t = 0 and still walking at 10 s (the routes are long enough), so every person is dynamic
// ground truth for the whole run. The hall's walls are the known map (background).
const char* kScene = R"(
map:
  bounds: {min: [-5.0, -10.0], max: [25.0, 10.0]}
  walls:
    - [[-4.5, -9.5], [24.5, -9.5], [24.5, 9.5], [-4.5, 9.5], [-4.5, -9.5]]
  grid_resolution: 0.05
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.177
  wheel_separation: 0.23
  max_v: 0.7
  max_omega: 3.14159
  max_acc_v: 1.0
  max_acc_omega: 2.0
goals:
  points: [[20.0, 0.0]]
  tolerance: 0.3
time_limit_s: 30
lidar: {fov_deg: 270, increment_deg: 0.36, range_min: 0.02, range_max: 20.0, rate_hz: 10, noise_sigma: 0.01}
physics: {rate_hz: 100, velocity_iterations: 8, position_iterations: 3}
people:
  - {model: legs, route: [[3.5, -4.0], [3.5, 7.0]], speed: 1.0}
  - {model: legs, route: [[5.5, 4.0], [5.5, -6.0]], speed: 0.8}
  - {model: legs, route: [[7.5, -5.0], [7.5, 8.0]], speed: 1.2}
)";

/// A person is ground truth in a scan when at least one return lies on it: within its leg
/// discs' radius + 0.05 m (the lidar's noise and one beam gap at 5 m), or its body disc
/// without legs. (Testing only a window around the body centre misses a person whose legs
/// are spread across the line of sight, and counted the tracker's correct track as an FP.)
bool hit_by_scan(const Scan& scan, const sim::AgentTruth& a) {
  std::vector<sim::CircleShape> parts = a.legs;
  if (parts.empty()) parts.push_back(sim::CircleShape{a.position, a.radius});
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max) continue;
    const double th = scan.sensor_pose.theta + scan.angle(i);
    const double hx = scan.sensor_pose.x + r * std::cos(th), hy = scan.sensor_pose.y + r * std::sin(th);
    for (const auto& c : parts)
      if (std::hypot(hx - c.center.x(), hy - c.center.y()) < c.radius + 0.05) return true;
  }
  return false;
}

struct Result {
  tracker::MotSummary mot;
};

Result run_scene(const tracker::TrackerParams& params) {
  const sim::Scenario sc = sim::parse_scenario(kScene, "tracker_accuracy.yaml");
  std::mt19937_64 rng(7);
  sim::World world(sc, rng);
  const OccupancyGrid& g = world.known_grid();
  tracker::Tracker trk(params, g);
  tracker::ClearMot mot(0.75);
  std::map<double, std::vector<tracker::MotObject>> truth_at;  // scan stamp -> visible moving people
  for (int tick = 0; tick < 100; ++tick) {  // 10 s
    world.set_command(0.4, 0.0);
    world.step_control_period();
    const Scan scan = world.scan();
    std::vector<tracker::MotObject> gt;
    for (const auto& a : world.agents()) {
      if (a.velocity.norm() < 0.05) continue;  // standing: not a dynamic object
      const double dx = a.position.x() - scan.sensor_pose.x, dy = a.position.y() - scan.sensor_pose.y;
      const double bearing = std::atan2(dy, dx) - scan.sensor_pose.theta;
      if (std::hypot(dx, dy) > scan.range_max || std::abs(std::remainder(bearing, 2 * M_PI)) > 0.75 * M_PI) continue;
      if (!hit_by_scan(scan, a)) continue;
      gt.push_back(tracker::MotObject{a.id, a.position.x(), a.position.y(), a.velocity.x(), a.velocity.y(), true});
    }
    truth_at[scan.stamp] = gt;
    const tracker::TrackerOutput out = trk.process(scan);
    if (out.status != tracker::ScanStatus::processed) continue;
    std::vector<tracker::MotObject> hyp;
    for (const auto& t : out.tracks) {
      if (!t.confirmed || !t.dynamic) continue;
      hyp.push_back(tracker::MotObject{t.id, t.center.x(), t.center.y(), t.velocity.x(), t.velocity.y(),
                                       t.track_time >= 1.0});
    }
    // The output describes the scan at out.stamp (one scan late with the centred median).
    mot.add_frame(truth_at.at(out.stamp), hyp);
  }
  return Result{mot.summary()};
}

std::string describe(const tracker::MotSummary& m) {
  std::ostringstream o;
  o << "MOTA " << m.mota << " MOTP " << m.motp << " misses " << m.misses << " fp " << m.false_positives << " idsw "
    << m.id_switches << " vel RMSE " << m.velocity_rmse << " (" << m.velocity_samples << " samples) gt " << m.gt_objects;
  return o.str();
}

}  // namespace

// Measured at seed 7 (lidar noise), the figures the README quotes; `build/tests/test_bench
// "tracker_accuracy*" -s` prints them. With seeds 1..5 instead (not run here) the RMSE of
// the experiments' tracker ranged 0.097..0.170 m/s (a least-squares fit on 3..8 returns of
// a 0.06 m leg is noisy) and that of the chord-midpoint variant 0.088..0.090.

TEST_CASE("tracker_accuracy: the experiments' tracker meets MOTA >= 0.9 and velocity RMSE <= 0.15") {
  // experiment_tracker_params(): least-squares circles, Mahalanobis gate, accel_std 0.5,
  // spatial median. Measured: MOTA 0.963, MOTP 0.058 m, 9 misses, 2 FP, 0 ID switches,
  // RMSE 0.132 m/s.
  const Result r = run_scene(bench::experiment_tracker_params());
  INFO(describe(r.mot));
  REQUIRE(r.mot.gt_objects > 250);  // 3 people visible for most of the 10 s (100 scans)
  CHECK(r.mot.velocity_samples > 200);
  CHECK(r.mot.mota >= 0.9);
  CHECK(r.mot.velocity_rmse <= 0.15);
}

TEST_CASE("tracker_accuracy: the paper's chord-midpoint circle on the experiments' tracker") {
  // The issue's comparison of the two circle variants on moving legs. Measured: MOTA 0.963,
  // MOTP 0.070 m, RMSE 0.061 m/s: on walking legs the chord midpoint is the steadier centre
  // (on static posts it slides with the viewpoint; see stack_proposed.cpp).
  tracker::TrackerParams p = bench::experiment_tracker_params();
  p.classification.circle_variant = tracker::CircleVariant::chord_midpoint;
  const Result r = run_scene(p);
  INFO(describe(r.mot));
  CHECK(r.mot.mota >= 0.9);
  CHECK(r.mot.velocity_rmse <= 0.15);
}

TEST_CASE("tracker_accuracy: the paper as printed loses walking people") {
  // TrackerParams{}: eq. (4) printed, Algorithm 1's point-count rule (a person nearer than
  // ~5 m is >= T_N points: a line, or pieces), no circle merging (two legs, two tracks), the
  // 5 m / 3 m gates (a new leg becomes a fission of the nearest track). Measured: MOTA 0.49,
  // RMSE 0.97 m/s. It must stay far below the experiments' tracker: that gap is why the
  // experiments use the variants.
  const Result paper = run_scene(tracker::TrackerParams{});
  const Result ours = run_scene(bench::experiment_tracker_params());
  INFO("paper: " << describe(paper.mot) << "; experiments: " << describe(ours.mot));
  // Same scene; the paper's centred median reports each scan one scan later, so its last scan
  // (3 people in view) is never scored.
  CHECK(paper.mot.gt_objects + 3 == ours.mot.gt_objects);
  CHECK(paper.mot.mota < ours.mot.mota - 0.2);
  CHECK(paper.mot.velocity_rmse > ours.mot.velocity_rmse);
}

TEST_CASE("tracker_accuracy: one variant at a time on the experiments' tracker") {
  const Result ours = run_scene(bench::experiment_tracker_params());
  SECTION("eq. (2)'s centred median instead of the spatial one") {
    // Measured: MOTA 0.942, 15 misses against 9: the centred median reads three scans
    // and drops a leg that moved more than its width meanwhile, and it reports a scan late.
    tracker::TrackerParams p = bench::experiment_tracker_params();
    p.preprocess.median_mode = tracker::MedianMode::centered;
    const Result r = run_scene(p);
    INFO(describe(r.mot));
    CHECK(r.mot.misses > ours.mot.misses);
    CHECK(r.mot.mota < ours.mot.mota);
  }
  SECTION("motion gate and accel_std 1.0 instead of Mahalanobis and 0.5") {
    // Measured: MOTA 0.929, RMSE 0.277 m/s: a coasting track's gate grows 2.5 m/s x time,
    // grabs the next person's leg, then fuses with that person's track.
    tracker::TrackerParams p = bench::experiment_tracker_params();
    p.association.gate = tracker::GateVariant::motion_gate;
    p.kalman.accel_std = 1.0;
    const Result r = run_scene(p);
    INFO(describe(r.mot));
    CHECK(r.mot.velocity_rmse > 0.15);
    CHECK(r.mot.velocity_rmse > ours.mot.velocity_rmse);
  }
}
