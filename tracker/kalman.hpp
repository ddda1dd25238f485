#pragma once
/// Section III-B-2, eq. (6)-(19): one Kalman filter per obstacle, state
/// A = [x, xd, y, yd, r, rd], constant-velocity model per coordinate.
#include <Eigen/Core>

#include "tracker/params.hpp"
#include "tracker/types.hpp"

namespace sidestep::tracker {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// Eq. (8): F = diag(A, A, A), A = [1 s; 0 1].
Matrix6 transition_matrix(double s);
/// Eq. (9): G = diag(B, B, B), B = [s^2/2; s].
Eigen::Matrix<double, 6, 3> noise_gain(double s);
/// Eq. (11): H picks x, y and r.
Eigen::Matrix<double, 3, 6> measurement_matrix();
/// Eq. (12): Q = diag(accel_std^2, accel_std^2, radius_rate_std^2).
Eigen::Matrix3d process_noise(const TrackerParams::Kalman& p);
/// Eq. (12): R = diag(position_std^2, position_std^2, radius_std^2).
Eigen::Matrix3d measurement_noise(const TrackerParams::Kalman& p);

/// A new filter at measurement m = (x, y, r): zero rates, P = diag(R, initial rate variances).
KalmanState kalman_init(const Eigen::Vector3d& m, const TrackerParams::Kalman& p);

/// Eq. (15) and (18) over a sampling period s [s] (the actual stamp difference):
/// A <- F A, P <- F P F^T + G Q G^T. s <= 0 leaves the state unchanged.
void kalman_predict(KalmanState& k, double s, const TrackerParams::Kalman& p);

/// Kalman::maneuver_nis: the last prediction over period s [s] redone with maneuver_accel_std
/// for x and y, i.e. P += G diag(dq, dq, 0) G^T with dq = maneuver_accel_std^2 - accel_std^2
/// (nothing when dq <= 0 or s <= 0). The state is unchanged.
void kalman_add_maneuver_noise(KalmanState& k, double s, const TrackerParams::Kalman& p);

/// Eq. (14), (16), (19) with measurement m = (x, y, r):
/// K = P H^T (H P H^T + R)^-1, A <- A + K (m - H A), P <- P - K H P.
/// H's products are computed as the selections they are, with the dense form's bits (tested).
void kalman_update(KalmanState& k, const Eigen::Vector3d& m, const TrackerParams::Kalman& p);
/// kalman_update with the dense products of eq. (14), (16), (19) as written (the reference).
void kalman_update_dense(KalmanState& k, const Eigen::Vector3d& m, const TrackerParams::Kalman& p);

}  // namespace sidestep::tracker
