// Scenario keys of issue 11 (delays, odometry and localization error, motion profiles,
// social force): defaults, --set, and exit-2 errors naming the key and value.
#include <catch2/catch.hpp>

#include <numbers>

#include "scenario_text.hpp"
#include "core/input_error.hpp"

using namespace sidestep;
using sidestep::testing::error_of;

namespace {

std::vector<std::string> with_lines(const std::vector<std::string>& extra) {
  auto lines = testing::base_scenario_lines();
  lines.insert(lines.end(), extra.begin(), extra.end());
  return lines;
}

}  // namespace

TEST_CASE("scenario_realism defaults are off") {
  const sim::Scenario s = testing::scenario_from(with_lines({"people:", "  - {route: [[-2, 2], [-2, 8]]}"}));
  CHECK(s.delays.perception_s == 0.0);
  CHECK(s.delays.actuation_s == 0.0);
  CHECK(s.delays.jitter_s == 0.0);
  CHECK(s.delays.compute_scale == 0.0);
  CHECK(s.robot.odometry_noise_v == 0.0);
  CHECK(s.robot.odometry_noise_omega == 0.0);
  CHECK(s.robot.localization_error_sigma_xy == 0.0);
  CHECK(s.robot.localization_error_sigma_theta == 0.0);
  CHECK(s.robot.localization_error_tau_s == 5.0);
  CHECK(s.people[0].behaviour == sim::PersonBehaviour::scripted);
  CHECK(s.people[0].robot_awareness == 1.0);
  CHECK(s.people[0].route.motion.profile == sim::MotionProfile::constant);
  CHECK(s.people[0].route.motion.speed_jitter == 0.0);
  CHECK(s.social_force.force_factor_social == 5.0);
  CHECK(s.social_force.relaxation_time == 0.5);
}

TEST_CASE("scenario_realism every new key is settable with --set") {
  const sim::Scenario s = testing::scenario_from(
      with_lines({"obstacles:", "  - {path: [[5, 5], [-5, 5]]}", "people:", "  - {route: [[-2, 2], [-2, 8]]}"}),
      {"delays.perception_s=0.05", "delays.actuation_s=0.2", "delays.jitter_s=0.01", "delays.compute_scale=10",
       "robot.odometry_noise_v=0.02", "robot.odometry_noise_omega=0.05", "robot.localization_error_sigma_xy=0.1",
       "robot.localization_error_sigma_theta=0.02", "robot.localization_error_tau_s=3",
       "obstacles.0.motion.profile=weave", "obstacles.0.motion.amplitude=0.4", "obstacles.0.motion.speed_jitter=0.1",
       "people.0.behaviour=social_force", "people.0.robot_awareness=0", "social_force.force_factor_robot=2"});
  CHECK(s.delays.actuation_s == 0.2);
  CHECK(s.delays.compute_scale == 10.0);
  CHECK(s.robot.localization_error_tau_s == 3.0);
  CHECK(s.obstacles[0].route.motion.profile == sim::MotionProfile::weave);
  CHECK(s.obstacles[0].route.motion.amplitude == 0.4);
  CHECK(s.people[0].behaviour == sim::PersonBehaviour::social_force);
  CHECK(s.people[0].robot_awareness == 0.0);
  CHECK(s.social_force.force_factor_robot == 2.0);
}

TEST_CASE("scenario_realism bad values name the key and the value") {
  const auto base = with_lines({"obstacles:", "  - {path: [[5, 5], [-5, 5]]}", "people:", "  - {route: [[-2, 2], [-2, 8]]}"});
  struct Case {
    std::string set, key, message;
  };
  const std::vector<Case> cases = {
      {"delays.actuation_s=-0.1", "delays.actuation_s", "must not be negative"},
      {"delays.perception_s=abc", "delays.perception_s", "expected a number"},
      {"delays.jitter_s=.nan", "delays.jitter_s", "must be finite"},
      {"delays.latency=1", "delays.latency", "unknown key"},
      {"robot.odometry_noise_v=-1", "robot.odometry_noise_v", "must not be negative"},
      {"robot.localization_error_tau_s=0", "robot.localization_error_tau_s", "must be positive"},
      {"obstacles.0.motion.profile=zigzag", "obstacles.0.motion.profile", "expected one of"},
      {"obstacles.0.motion.turn_max=2", "obstacles.0.motion.turn_max", "below pi/2"},
      {"obstacles.0.motion.period_s=0", "obstacles.0.motion.period_s", "must be positive"},
      {"people.0.behaviour=panic", "people.0.behaviour", "expected one of"},
      {"people.0.robot_awareness=-1", "people.0.robot_awareness", "must not be negative"},
      {"social_force.max_speed_ratio=0.5", "social_force.max_speed_ratio", "at least 1"},
      {"social_force.relaxation_time=0", "social_force.relaxation_time", "must be positive"},
      {"social_force.force_factor=1", "social_force.force_factor", "unknown key"},
  };
  for (const Case& c : cases) {
    INFO(c.set);
    const std::string e = error_of(base, {c.set});
    CHECK_THAT(e, Catch::Contains(c.key));
    CHECK_THAT(e, Catch::Contains(c.message));
    // An unknown key's "value" is the key itself (the strict reader's convention).
    if (c.message != "unknown key") CHECK_THAT(e, Catch::Contains("value '" + c.set.substr(c.set.find('=') + 1) + "'"));
  }
}

TEST_CASE("scenario_realism a file error names the line") {
  const std::string e = error_of(with_lines({"delays:", "  actuation_s: -0.2"}));
  CHECK_THAT(e, Catch::Contains("test.yaml:14:"));
  CHECK_THAT(e, Catch::Contains("delays.actuation_s"));
  CHECK_THAT(e, Catch::Contains("-0.2"));
}

TEST_CASE("scenario_realism a social_force person takes no motion profile") {
  const std::string e = error_of(
      with_lines({"people:", "  - {route: [[-2, 2], [-2, 8]], behaviour: social_force, motion: {profile: weave}}"}));
  CHECK_THAT(e, Catch::Contains("people.0.motion.profile"));
  CHECK_THAT(e, Catch::Contains("only the constant profile"));
}
