#include <catch2/catch.hpp>

#include "tracker/kalman.hpp"

#include <cstring>
#include <random>

using namespace sidestep::tracker;

TEST_CASE("kalman: F, G, H of eq. (8), (9), (11)") {
  const Matrix6 f = transition_matrix(0.1);
  CHECK(f(0, 1) == 0.1);
  CHECK(f(2, 3) == 0.1);
  CHECK(f(4, 5) == 0.1);
  CHECK(f(0, 2) == 0.0);
  CHECK(f.diagonal() == Eigen::Matrix<double, 6, 1>::Ones());
  const auto g = noise_gain(0.2);
  // B = [s^2 / 2; s] = [0.02; 0.2] in each block.
  CHECK(g(0, 0) == Approx(0.02));
  CHECK(g(1, 0) == Approx(0.2));
  CHECK(g(4, 2) == Approx(0.02));
  CHECK(g(0, 1) == 0.0);
  const auto h = measurement_matrix();
  CHECK(h(0, 0) == 1.0);
  CHECK(h(1, 2) == 1.0);
  CHECK(h(2, 4) == 1.0);
  CHECK(h.sum() == 3.0);
}

TEST_CASE("kalman: predict over the actual sampling period, eq. (15) and (18)") {
  TrackerParams::Kalman p;
  p.accel_std = 2.0;  // q = 4
  KalmanState k;
  k.x << 1, 2, 0, -1, 0.3, 0;
  k.P.setIdentity();
  kalman_predict(k, 0.5, p);
  // x: 1 + 0.5 * 2 = 2; y: 0 + 0.5 * -1 = -0.5.
  CHECK(k.x(0) == Approx(2.0));
  CHECK(k.x(2) == Approx(-0.5));
  CHECK(k.x(4) == Approx(0.3));
  // P = F I F^T + G Q G^T: P00 = 1 + s^2 + (s^2/2)^2 q = 1 + 0.25 + 0.015625 * 4 = 1.3125;
  // P01 = s + (s^2/2) s q = 0.5 + 0.0625 * 4 = 0.75; P11 = 1 + s^2 q = 2.
  CHECK(k.P(0, 0) == Approx(1.3125));
  CHECK(k.P(0, 1) == Approx(0.75));
  CHECK(k.P(1, 1) == Approx(2.0));
  // s <= 0 (a repeated stamp) leaves the state as it is.
  const KalmanState before = k;
  kalman_predict(k, 0.0, p);
  CHECK(k.x == before.x);
  CHECK(k.P == before.P);
}

TEST_CASE("kalman: maneuver noise redoes the prediction's x-y process noise with maneuver_accel_std") {
  TrackerParams::Kalman p;
  p.accel_std = 0.5;           // q = 0.25
  p.maneuver_accel_std = 3.0;  // q_m = 9: dq = 8.75
  KalmanState k;
  k.x << 1, 2, 0, -1, 0.3, 0.1;
  k.P.setIdentity();
  kalman_add_maneuver_noise(k, 0.1, p);
  // G dq G^T with B = [s^2/2; s] = [0.005; 0.1]: P00 += 8.75 * 0.005^2 = 2.1875e-4,
  // P01 += 8.75 * 0.005 * 0.1 = 4.375e-3, P11 += 8.75 * 0.01 = 0.0875; the same for y; r untouched.
  CHECK(k.P(0, 0) == Approx(1.0 + 2.1875e-4));
  CHECK(k.P(0, 1) == Approx(4.375e-3));
  CHECK(k.P(1, 0) == Approx(4.375e-3));
  CHECK(k.P(1, 1) == Approx(1.0875));
  CHECK(k.P(2, 2) == Approx(1.0 + 2.1875e-4));
  CHECK(k.P(3, 3) == Approx(1.0875));
  CHECK(k.P(4, 4) == 1.0);
  CHECK(k.P(5, 5) == 1.0);
  CHECK(k.P(0, 2) == 0.0);
  CHECK(k.x == (Eigen::Matrix<double, 6, 1>() << 1, 2, 0, -1, 0.3, 0.1).finished());
  // No period, or a maneuver noise not above the model's, changes nothing.
  const KalmanState before = k;
  kalman_add_maneuver_noise(k, 0.0, p);
  p.maneuver_accel_std = 0.5;
  kalman_add_maneuver_noise(k, 0.1, p);
  CHECK(k.P == before.P);
}

TEST_CASE("kalman: update, eq. (14), (16), (19)") {
  TrackerParams::Kalman p;
  p.position_std = 0.08;  // R = 0.0064
  KalmanState k;
  k.x.setZero();
  k.P.setIdentity();
  kalman_update(k, Eigen::Vector3d(1.0, 0.0, 0.0), p);
  // With P = I the x block is scalar: K = 1 / (1 + 0.0064); x = K * 1 = 0.993641;
  // P00 = 1 - K = 0.0064 / 1.0064 = 0.006359; xd is uncorrelated: unchanged.
  CHECK(k.x(0) == Approx(1.0 / 1.0064));
  CHECK(k.P(0, 0) == Approx(0.0064 / 1.0064));
  CHECK(k.x(1) == 0.0);
  CHECK(k.P(1, 1) == Approx(1.0));
}

TEST_CASE("kalman: a constant-velocity target's velocity is recovered") {
  // Target at (t * 0.8, 2 - t * 0.5), radius 0.2, measured exactly every 0.1 s for 3 s.
  TrackerParams::Kalman p;
  KalmanState k = kalman_init(Eigen::Vector3d(0, 2, 0.2), p);
  for (int i = 1; i <= 30; ++i) {
    const double t = 0.1 * i;
    kalman_predict(k, 0.1, p);
    kalman_update(k, Eigen::Vector3d(0.8 * t, 2 - 0.5 * t, 0.2), p);
  }
  CHECK(k.x(1) == Approx(0.8).margin(0.01));
  CHECK(k.x(3) == Approx(-0.5).margin(0.01));
  CHECK(k.x(4) == Approx(0.2).margin(1e-6));
  CHECK(k.P.isApprox(k.P.transpose()));
}

TEST_CASE("kalman: the block-wise predict equals the dense eq. (15) and (18) bit for bit") {
  // A full covariance (cross-block terms too) and an odd sampling period: the dense
  // F P F^T + G Q G^T with the matrices of eq. (8), (9), (12) must give identical bits.
  TrackerParams::Kalman p;
  p.accel_std = 0.7;
  p.radius_rate_std = 0.13;
  KalmanState k;
  k.x << 1.25, -0.4, 3.5, 0.9, 0.31, 0.02;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) k.P(i, j) = 0.01 * (1 + i + j) + (i == j ? 0.5 : 0.0) + 0.001 * i * j;
  for (double s : {0.1, 0.0999, 0.37}) {
    const Matrix6 f = transition_matrix(s);
    const Eigen::Matrix<double, 6, 3> g = noise_gain(s);
    const Eigen::Matrix<double, 6, 1> x_dense = f * k.x;
    const Matrix6 p_dense = f * k.P * f.transpose() + g * process_noise(p) * g.transpose();
    KalmanState blockwise = k;
    kalman_predict(blockwise, s, p);
    CHECK(blockwise.x == x_dense);
    CHECK(blockwise.P == p_dense);
  }
}

TEST_CASE("kalman: the selective update equals the dense eq. (14), (16), (19) bit for bit") {
  // Seeded random states: full covariances (A A^T + I / 10) and block-diagonal ones with exact
  // zero cross terms (the tracker's P), random means and measurements. Compared as bits, so that
  // even the sign of a zero must agree.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  TrackerParams::Kalman p;
  p.position_std = 0.08;
  p.radius_std = 0.03;
  const auto same_bits = [](const auto& a, const auto& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
  };
  for (int trial = 0; trial < 2000; ++trial) {
    Matrix6 a;
    for (int i = 0; i < 36; ++i) a.data()[i] = u(rng);
    KalmanState k;
    k.P = a * a.transpose() + 0.1 * Matrix6::Identity();
    if (trial % 2 == 1)  // block-diagonal: the x, y, r blocks only
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          if (i / 2 != j / 2) k.P(i, j) = 0.0;
    for (int i = 0; i < 6; ++i) k.x(i) = u(rng);
    if (trial % 4 < 2) k.x(1) = k.x(3) = 0.0;  // a new track's zero rates
    const Eigen::Vector3d m(u(rng), u(rng), 0.1 + 0.05 * u(rng));
    KalmanState dense = k;
    kalman_update_dense(dense, m, p);
    kalman_update(k, m, p);
    INFO("trial " << trial);
    CHECK(same_bits(k.x, dense.x));
    CHECK(same_bits(k.P, dense.P));
  }
}
