#include "tracker/kalman.hpp"

#include <Eigen/Dense>

namespace sidestep::tracker {

Matrix6 transition_matrix(double s) {
  Matrix6 f = Matrix6::Identity();
  for (int b = 0; b < 3; ++b) f(2 * b, 2 * b + 1) = s;
  return f;
}

Eigen::Matrix<double, 6, 3> noise_gain(double s) {
  Eigen::Matrix<double, 6, 3> g = Eigen::Matrix<double, 6, 3>::Zero();
  for (int b = 0; b < 3; ++b) {
    g(2 * b, b) = 0.5 * s * s;
    g(2 * b + 1, b) = s;
  }
  return g;
}

Eigen::Matrix<double, 3, 6> measurement_matrix() {
  Eigen::Matrix<double, 3, 6> h = Eigen::Matrix<double, 3, 6>::Zero();
  h(0, 0) = 1.0;
  h(1, 2) = 1.0;
  h(2, 4) = 1.0;
  return h;
}

Eigen::Matrix3d process_noise(const TrackerParams::Kalman& p) {
  const double a2 = p.accel_std * p.accel_std;
  return Eigen::Vector3d(a2, a2, p.radius_rate_std * p.radius_rate_std).asDiagonal();
}

Eigen::Matrix3d measurement_noise(const TrackerParams::Kalman& p) {
  const double q2 = p.position_std * p.position_std;
  return Eigen::Vector3d(q2, q2, p.radius_std * p.radius_std).asDiagonal();
}

KalmanState kalman_init(const Eigen::Vector3d& m, const TrackerParams::Kalman& p) {
  KalmanState k;
  k.x << m(0), 0.0, m(1), 0.0, m(2), 0.0;
  const double q2 = p.position_std * p.position_std;
  const double v2 = p.initial_speed_std * p.initial_speed_std;
  k.P = (Eigen::Matrix<double, 6, 1>() << q2, v2, q2, v2, p.radius_std * p.radius_std,
         p.initial_radius_rate_std * p.initial_radius_rate_std)
            .finished()
            .asDiagonal();
  return k;
}

void kalman_predict(KalmanState& k, double s, const TrackerParams::Kalman& p) {
  if (!(s > 0.0)) return;
  // F and G are block diagonal (eq. (8), (9)), so eq. (15) and (18) act on 2x2 blocks:
  // (F P F^T)_IJ = A P_IJ A^T for every block pair (cross blocks included) and G Q G^T has
  // only the diagonal blocks q_b B B^T. Written out, each entry is the same sum of the same
  // nonzero products as the dense 6x6 product (whose other terms are exact zeros), so the
  // result is the dense one's, bit for bit (tests/tracker/test_kalman.cpp checks).
  for (int b = 0; b < 3; ++b) k.x(2 * b) += s * k.x(2 * b + 1);  // eq. (15): x <- x + s xd
  Matrix6& P = k.P;
  for (int i = 0; i < 6; i += 2) {
    for (int j = 0; j < 6; j += 2) {
      const double m00 = P(i, j), m01 = P(i, j + 1), m10 = P(i + 1, j), m11 = P(i + 1, j + 1);
      const double fp00 = m00 + s * m10, fp01 = m01 + s * m11;  // A M
      P(i, j) = fp00 + fp01 * s;                                  // (A M) A^T
      P(i, j + 1) = fp01;
      P(i + 1, j) = m10 + m11 * s;
    }
  }
  const Eigen::Matrix3d q = process_noise(p);
  const double half_s2 = 0.5 * s * s;
  for (int b = 0; b < 3; ++b) {  // + G Q G^T, eq. (18)
    const double g0q = half_s2 * q(b, b), g1q = s * q(b, b);
    P(2 * b, 2 * b) += g0q * half_s2;
    P(2 * b, 2 * b + 1) += g0q * s;
    P(2 * b + 1, 2 * b) += g1q * half_s2;
    P(2 * b + 1, 2 * b + 1) += g1q * s;
  }
}

void kalman_add_maneuver_noise(KalmanState& k, double s, const TrackerParams::Kalman& p) {
  const double dq = p.maneuver_accel_std * p.maneuver_accel_std - p.accel_std * p.accel_std;
  if (!(s > 0.0) || !(dq > 0.0)) return;
  const double half_s2 = 0.5 * s * s;
  for (int b = 0; b < 2; ++b) {  // the x and y blocks of G Q G^T, eq. (18)
    k.P(2 * b, 2 * b) += dq * half_s2 * half_s2;
    k.P(2 * b, 2 * b + 1) += dq * half_s2 * s;
    k.P(2 * b + 1, 2 * b) += dq * half_s2 * s;
    k.P(2 * b + 1, 2 * b + 1) += dq * s * s;
  }
}

void kalman_update(KalmanState& k, const Eigen::Vector3d& m, const TrackerParams::Kalman& p) {
  // H picks x, y and r (eq. (11)): P H^T, H P H^T and K H P are computed as the selections
  // they are. A dense entry is the one nonzero term plus exact zeros, among them +0 from P's
  // positive diagonal (so a zero entry comes out +0: the `+ 0.0`); K H P's dense sums add its
  // three nonzero terms in this order. A non-finite P or gain (0 * inf is NaN in the dense
  // sums) or a diagonal entry <= 0 takes the dense form.
  if (!k.P.allFinite() || !(k.P.diagonal().array() > 0.0).all()) return kalman_update_dense(k, m, p);
  constexpr int kPicked[3] = {0, 2, 4};
  Matrix6& P = k.P;
  Eigen::Matrix<double, 6, 3> pht;  // P H^T: P's columns 0, 2, 4
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 6; ++i) pht(i, j) = P(i, kPicked[j]) + 0.0;
  Eigen::Matrix3d s;  // H P H^T: P H^T's rows 0, 2, 4
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) s(i, j) = pht(kPicked[i], j);
  s += measurement_noise(p);
  const Eigen::Matrix<double, 6, 3> gain = pht * s.inverse();  // eq. (16)
  if (!gain.allFinite()) return kalman_update_dense(k, m, p);
  k.x += gain * (m - measurement_matrix() * k.x);  // eq. (14), as the dense form (18 products)
  Matrix6 khp;  // K H P: K's columns against P's rows 0, 2, 4
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) khp(i, j) = (gain(i, 0) * P(0, j) + gain(i, 1) * P(2, j)) + gain(i, 2) * P(4, j);
  P -= khp;                       // eq. (19)
  P = 0.5 * (P + P.transpose());  // keep it symmetric against round-off
}

void kalman_update_dense(KalmanState& k, const Eigen::Vector3d& m, const TrackerParams::Kalman& p) {
  const Eigen::Matrix<double, 3, 6> h = measurement_matrix();
  const Eigen::Matrix<double, 6, 3> pht = k.P * h.transpose();
  const Eigen::Matrix3d s = h * pht + measurement_noise(p);
  const Eigen::Matrix<double, 6, 3> gain = pht * s.inverse();  // eq. (16)
  k.x += gain * (m - h * k.x);                                 // eq. (14)
  k.P -= gain * h * k.P;                                       // eq. (19)
  k.P = 0.5 * (k.P + k.P.transpose());  // keep it symmetric against round-off
}

}  // namespace sidestep::tracker
