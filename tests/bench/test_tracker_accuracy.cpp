// The tracker against the simulator's ground truth: 3 two-legged people cross in front of a
// moving robot. CLEAR MOT (0.75 m gate) of the confirmed dynamic tracks, and the velocity
// RMSE of tracks older than 1 s. Uses sim::World directly; the tracker gets the scans only.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>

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

/// A person at range d and bearing b (sensor frame) is visible when a beam within +-0.25 m of
/// its centre (laterally) returns within 0.4 m of d: hidden people are not ground truth
/// (leg_tracker's annotators, too, only mark people they can see in the scan).
bool visible(const Scan& scan, double d, double b) {
  const double half = std::atan2(0.25, d);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (std::abs(scan.angle(i) - b) > half) continue;
    if (std::abs(scan.ranges[i] - d) < 0.4) return true;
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
  const sim::KnownMapGrid& g = world.known_grid();
  tracker::Tracker trk(params, tracker::BackgroundMap{g.origin, g.resolution, g.width, g.height, g.occupied});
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
      if (!visible(scan, std::hypot(dx, dy), std::remainder(bearing, 2 * M_PI))) continue;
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

}  // namespace

TEST_CASE("tracker_accuracy: 3 people crossing in front of a moving robot, default tracker") {
  // The paper's centred 3x3 median erases the swinging leg (2x walking speed: 0.2 m per scan
  // at 1 m/s), so the circle jumps between legs and the velocity is noisy. Measured (seed 7):
  // MOTA 0.905, velocity RMSE 0.26 m/s. The issue's 0.15 m/s target is NOT met with the
  // paper's median; see the spatial-median case below.
  const Result r = run_scene(tracker::TrackerParams{});
  INFO("MOTA " << r.mot.mota << " MOTP " << r.mot.motp << " misses " << r.mot.misses << " fp "
               << r.mot.false_positives << " idsw " << r.mot.id_switches << " vel RMSE " << r.mot.velocity_rmse
               << " (" << r.mot.velocity_samples << " samples) gt " << r.mot.gt_objects);
  REQUIRE(r.mot.gt_objects > 150);  // 3 people visible for most of the 10 s
  CHECK(r.mot.mota >= 0.9);
  CHECK(r.mot.velocity_samples > 50);
  CHECK(r.mot.velocity_rmse <= 0.3);
}

TEST_CASE("tracker_accuracy: spatial-only median meets the velocity target") {
  // Measured (seed 7): MOTA 0.895, velocity RMSE 0.12 m/s.
  tracker::TrackerParams p;
  p.preprocess.median_mode = tracker::MedianMode::spatial;
  const Result r = run_scene(p);
  INFO("MOTA " << r.mot.mota << " MOTP " << r.mot.motp << " misses " << r.mot.misses << " fp "
               << r.mot.false_positives << " idsw " << r.mot.id_switches << " vel RMSE " << r.mot.velocity_rmse);
  CHECK(r.mot.mota >= 0.85);
  CHECK(r.mot.velocity_rmse <= 0.15);
}

TEST_CASE("tracker_accuracy: the least-squares circle variant on the same scene") {
  tracker::TrackerParams p;
  p.classification.circle_variant = tracker::CircleVariant::least_squares;
  const Result r = run_scene(p);
  INFO("MOTA " << r.mot.mota << " MOTP " << r.mot.motp << " misses " << r.mot.misses << " fp "
               << r.mot.false_positives << " idsw " << r.mot.id_switches << " vel RMSE " << r.mot.velocity_rmse);
  CHECK(r.mot.mota >= 0.85);
  CHECK(r.mot.velocity_rmse <= 0.3);
}
