// The robot as the stack sees it: odometry noise and the Gauss-Markov localization error.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "scenario_text.hpp"
#include "sim/localization_error.hpp"
#include "sim/world.hpp"

using namespace sidestep;

namespace {

struct Moments {
  double mean = 0.0, variance = 0.0;
};
Moments moments(const std::vector<double>& x) {
  Moments m;
  for (double v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  for (double v : x) m.variance += (v - m.mean) * (v - m.mean);
  m.variance /= static_cast<double>(x.size() - 1);
  return m;
}

/// Sample autocorrelation of x at `lag` samples.
double autocorrelation(const std::vector<double>& x, std::size_t lag) {
  const Moments m = moments(x);
  double c = 0.0;
  for (std::size_t i = 0; i + lag < x.size(); ++i) c += (x[i] - m.mean) * (x[i + lag] - m.mean);
  return c / static_cast<double>(x.size() - lag) / m.variance;
}

}  // namespace

TEST_CASE("localization_error Gauss-Markov variance is sigma^2 and the correlation time tau") {
  // sigma = 0.2 m, tau = 2 s, sampled every dt = 0.1 s for N = 200000 samples (20000 s).
  // Var e = sigma^2 = 0.04. About N dt / (2 tau) = 5000 independent samples: the variance's
  // relative standard error is sqrt(2 / 5000) = 2 %, so +-8 % is 4 SE.
  // Corr at lag tau (20 samples) = e^-1 = 0.368; its SE ~ sqrt(1 / 5000) = 0.014: +-0.05.
  // Lag one sample: phi = exp(-0.05) = 0.95123, SE sqrt((1 - phi^2) / N) = 0.0007, so
  // tau_hat = -dt / ln(phi_hat) has SE 0.1 / (phi ln^2 phi) * 0.0007 = 0.03 s: +-0.1 s (3 SE).
  const double sigma = 0.2, tau = 2.0, dt = 0.1;
  sim::GaussMarkovError e(sigma, tau);
  std::mt19937_64 rng(2024);
  std::vector<double> x;
  for (int i = 0; i < 200000; ++i) x.push_back(e.at(i * dt, rng));
  const Moments m = moments(x);
  CHECK(m.mean == Approx(0.0).margin(0.02));  // SE of the mean sigma / sqrt(5000) = 0.003
  CHECK(m.variance == Approx(sigma * sigma).epsilon(0.08));
  CHECK(autocorrelation(x, 20) == Approx(std::exp(-1.0)).margin(0.05));
  const double tau_hat = -dt / std::log(autocorrelation(x, 1));
  CHECK(tau_hat == Approx(tau).margin(0.1));
}

TEST_CASE("localization_error is stationary from the start and off at sigma 0") {
  // e(0) ~ N(0, sigma^2): across 20000 processes the first sample's variance is sigma^2
  // (relative SE sqrt(2 / 20000) = 1 %: +-5 %).
  std::mt19937_64 rng(5);
  std::vector<double> first;
  for (int i = 0; i < 20000; ++i) first.push_back(sim::GaussMarkovError(0.3, 1.0).at(0.0, rng));
  CHECK(moments(first).variance == Approx(0.09).epsilon(0.05));
  // Repeating a time returns the same error without a draw; sigma 0 never draws.
  sim::GaussMarkovError e(0.3, 1.0);
  const double a = e.at(1.0, rng);
  const std::mt19937_64 before = rng;
  CHECK(e.at(1.0, rng) == a);
  CHECK(rng == before);
  sim::GaussMarkovError off(0.0, 1.0);
  CHECK(off.at(3.0, rng) == 0.0);
  CHECK(rng == before);
}

TEST_CASE("localization_error default estimate and odometry are ground truth, drawing nothing") {
  const sim::Scenario s = testing::scenario_from(testing::base_scenario_lines());
  std::mt19937_64 rng(3);
  sim::World world(s, rng);
  world.set_command(0.3, 0.2);
  world.step_control_period();
  const std::mt19937_64 before = rng;
  const sim::RobotTruth truth = world.robot();
  const sim::RobotTruth odom = world.odometry();
  const Pose2 est = world.estimated_pose();
  CHECK(odom.v == truth.v);
  CHECK(odom.omega == truth.omega);
  CHECK(est.x == truth.pose.x);
  CHECK(est.y == truth.pose.y);
  CHECK(est.theta == truth.pose.theta);
  CHECK(rng == before);
}

TEST_CASE("localization_error odometry noise has the configured sigma and no bias") {
  // At rest (truth v = omega = 0), n = 20000 readings: mean within 4 sigma / sqrt(n)
  // (0.1 -> 0.0028), sample sigma within 3 % (its relative SE 1 / sqrt(2n) = 0.5 %).
  const sim::Scenario s = testing::scenario_from(testing::base_scenario_lines(),
                                                 {"robot.odometry_noise_v=0.1", "robot.odometry_noise_omega=0.2"});
  std::mt19937_64 rng(9);
  sim::World world(s, rng);
  std::vector<double> v, w;
  for (int i = 0; i < 20000; ++i) {
    const sim::RobotTruth o = world.odometry();
    v.push_back(o.v);
    w.push_back(o.omega);
  }
  CHECK(moments(v).mean == Approx(0.0).margin(4 * 0.1 / std::sqrt(20000.0)));
  CHECK(std::sqrt(moments(v).variance) == Approx(0.1).epsilon(0.03));
  CHECK(moments(w).mean == Approx(0.0).margin(4 * 0.2 / std::sqrt(20000.0)));
  CHECK(std::sqrt(moments(w).variance) == Approx(0.2).epsilon(0.03));
  // The pose the stack gets is untouched by odometry noise.
  CHECK(world.estimated_pose().x == world.robot().pose.x);
}

TEST_CASE("localization_error shifts the estimated pose slowly") {
  // sigma_xy 0.1 m, tau 5 s: consecutive control ticks (0.1 s) differ by about
  // sigma sqrt(2 (1 - exp(-0.02))) = 0.02 m, far less than the error itself.
  const sim::Scenario s = testing::scenario_from(
      testing::base_scenario_lines(),
      {"robot.localization_error_sigma_xy=0.1", "robot.localization_error_sigma_theta=0.05",
       "robot.localization_error_tau_s=5"});
  std::mt19937_64 rng(4);
  sim::World world(s, rng);
  std::vector<double> ex, steps;
  double last = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double e = world.estimated_pose().x - world.robot().pose.x;
    if (k > 0) steps.push_back(e - last);
    ex.push_back(e);
    last = e;
    world.step_control_period();
  }
  // 300 s = 60 tau: about 30 independent samples, so only a loose check of the scale.
  CHECK(std::sqrt(moments(ex).variance) == Approx(0.1).epsilon(0.5));
  CHECK(std::sqrt(moments(steps).variance) == Approx(0.1 * std::sqrt(2 * (1 - std::exp(-0.02)))).epsilon(0.1));
}
