#pragma once
/// CLEAR MOT scoring (Bernardin & Stiefelhagen 2008) with the leg_tracker benchmark
/// protocol (Leigh et al., ICRA 2015): per frame, keep last frame's matches still within
/// the gate, match the rest by the Hungarian method under the gate (0.75 m).
#include <cstdint>
#include <map>
#include <vector>

namespace sidestep::tracker {

/// A ground-truth object or a tracker hypothesis in one frame (one common frame, e.g. world).
struct MotObject {
  std::int64_t id = -1;
  double x = 0.0, y = 0.0;    ///< [m]
  double vx = 0.0, vy = 0.0;  ///< [m/s]
  bool score_velocity = true; ///< hypotheses only: include this match in the velocity RMSE
};

struct MotSummary {
  long frames = 0;
  long gt_objects = 0;  ///< ground-truth instances summed over frames
  long hypotheses = 0;  ///< hypothesis instances summed over frames
  long matches = 0;
  long misses = 0;
  long false_positives = 0;
  long id_switches = 0;
  double mota = 0.0;           ///< 1 - (misses + false_positives + id_switches) / gt_objects (0 gt: 0)
  double motp = 0.0;           ///< [m] mean distance of matches (0 matches: 0)
  double velocity_rmse = 0.0;  ///< [m/s] over matches whose hypothesis has score_velocity
  long velocity_samples = 0;
};

/// Root mean square of the norms of the given 2D errors [same unit]; 0 for none.
double rms_norm(const std::vector<double>& ex, const std::vector<double>& ey);

class ClearMot {
 public:
  static constexpr double kDefaultGate = 0.75;  ///< [m] leg_tracker's CLEAR MOT match gate
  explicit ClearMot(double gate_m = kDefaultGate) : gate_(gate_m) {}

  /// Scores one frame. Duplicate ids within a frame are allowed but make matching arbitrary.
  void add_frame(const std::vector<MotObject>& ground_truth, const std::vector<MotObject>& hypotheses);

  MotSummary summary() const;

 private:
  double gate_;
  std::map<std::int64_t, std::int64_t> last_frame_match_;  ///< gt id -> hyp id, previous frame only
  std::map<std::int64_t, std::int64_t> last_ever_match_;   ///< gt id -> hyp id it last matched (id switches)
  MotSummary s_;
  double distance_sum_ = 0.0;
  double vel_sq_sum_ = 0.0;
};

}  // namespace sidestep::tracker
