#pragma once
/// `sidestep run --record FILE.jsonl`: one JSON object per line. The tracker's `sidestep
/// track` replays it, so the format is fixed (version 1):
///   {"type":"header","format":"sidestep-record","version":1,"scenario":PATH,"method":M,"seed":N}
///   {"type":"tick","tick":k,"t":s,"robot":{"x","y","theta","v","omega"},"command":{"v","omega"},
///    "scan":{"stamp","angle_min","angle_increment","range_min","range_max",
///            "sensor_pose":{"x","y","theta"},"ranges":[...]},
///    "agents":[{"id","kind","x","y","vx","vy","radius"}]}
/// "robot" is ground truth; "scan.sensor_pose" is the pose the stack was given (ground truth
/// unless robot.pose_noise_* is set). In "ranges" a no-return (+inf) is written as -1 and an invalid reading (NaN) as 0, the
/// convention of the leg-tracker CSV data.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/snapshot/snapshot.hpp"
#include "bench/trial/trial.hpp"

namespace sidestep::bench {

class TrialRecorder {
 public:
  /// Opens `out` and writes the header. Throws OutputError when the file cannot be written.
  TrialRecorder(const std::filesystem::path& out, const std::string& scenario, const std::string& method,
                std::uint64_t seed);
  /// Writes one tick line; use as the trial's TickObserver.
  void write(const FrameSnapshot& frame);
  TickObserver observer() {
    return [this](const FrameSnapshot& f) { write(f); };
  }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

/// A range as the record writes it: +inf -> -1, NaN -> 0, otherwise itself.
double record_range(double r);

}  // namespace sidestep::bench
