// Determinism: the same scenario and seed give the same bits; another seed does not.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>

#include "bench/trial/trial.hpp"
#include "sim/world.hpp"

using namespace sidestep;

namespace {

/// FNV-1a over the bytes of doubles.
struct Hash {
  std::uint64_t h = 1469598103934665603ull;
  void add(double x) {
    unsigned char b[sizeof x];
    std::memcpy(b, &x, sizeof x);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  }
};

/// The canonical 20 s trial: person.yaml (Z map, a triggered walker, standing people, pose
/// and start jitter, lidar noise) with 20 % dropout, driven by a fixed command schedule;
/// hashes the robot pose and every scan at each of the 200 control ticks.
std::uint64_t canonical_hash(std::uint64_t seed) {
  const sim::Scenario s = sim::load_scenario(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios/person.yaml",
                                             {"lidar.dropout_prob=0.2", "robot.pose_noise_xy=0.02"});
  std::mt19937_64 rng(seed);
  sim::World world(s, rng);
  Hash hash;
  Scan scan;
  for (int k = 0; k < 200; ++k) {
    const double t = world.time_s();
    world.set_command(0.6, 0.5 * std::sin(0.7 * t));
    world.scan_into(scan);
    const Pose2 est = world.estimated_pose();
    const sim::RobotTruth r = world.robot();
    for (double x : {r.pose.x, r.pose.y, r.pose.theta, r.v, r.omega, est.x, est.y, scan.stamp}) hash.add(x);
    for (double x : scan.ranges) hash.add(x);
    for (const auto& a : world.agents()) hash.add(a.position.x()), hash.add(a.position.y());
    world.step_control_period();
  }
  hash.add(world.collided() ? 1.0 : 0.0);
  return hash.h;
}

}  // namespace

TEST_CASE("determinism canonical 20 s trial hashes equal over two runs") {
  const std::uint64_t a = canonical_hash(11);
  const std::uint64_t b = canonical_hash(11);
  CHECK(a == b);
}

TEST_CASE("determinism a different seed changes the hash") {
  CHECK(canonical_hash(11) != canonical_hash(12));
}

TEST_CASE("determinism run_trial repeats every metric for a seed") {
  const sim::Scenario s = sim::load_scenario(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios/headon.yaml");
  bench::TrialRequest req;
  req.scenario = &s;
  req.seed = 1;
  const bench::TrialResult a = bench::run_trial(req);
  const bench::TrialResult b = bench::run_trial(req);
  CHECK(a.outcome == b.outcome);
  CHECK(a.sim_time_s == b.sim_time_s);
  CHECK(a.path_length_m == b.path_length_m);  // bit-equal, not approximately
  CHECK(a.min_clearance_m == b.min_clearance_m);
  CHECK(a.angular_velocity_variation == b.angular_velocity_variation);
  req.seed = 2;
  const bench::TrialResult c = bench::run_trial(req);
  CHECK(c.path_length_m != a.path_length_m);  // start jitter and obstacle offset differ
}
