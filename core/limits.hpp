#pragma once
/// The bounds every input-facing reader enforces (scenario files, --set, logs, records), so
/// no input crashes, overflows or hangs the program. One place for each number; the
/// scenario reference (scenarios/README.md, "Limits") lists them. Exceeding one is bad
/// input: an InputError naming the file, key and value, exit code 2.
#include <cstddef>
#include <string>

namespace sidestep {

/// [m, s, m/s, ...] largest magnitude of any number in a scenario. Ours: Box2D stores
/// positions as float; at 1e5 m a float still resolves 8 mm, and no sum of two scenario
/// numbers leaves float range (1e39 became inf and tripped Box2D's asserts).
inline constexpr double kMaxScenarioMagnitude = 1e5;
/// [cells] largest occupancy grid (map.bounds / map.grid_resolution): 4000 x 4000, 16 MB
/// as bytes. Ours: keeps cell indices far inside int and the planner's grids in memory.
inline constexpr double kMaxGridCells = 16e6;
/// [beams] most beams per scan (lidar.fov_deg / lidar.increment_deg + 1). Ours: 10x a
/// Hokuyo UTM-30LX (1081).
inline constexpr double kMaxBeams = 10000;
/// [Hz] highest physics.rate_hz. Ours: 100x the default; above it a trial is millions of
/// Box2D steps per simulated minute.
inline constexpr double kMaxPhysicsRateHz = 10000;
/// [points] most [x, y] points in one scenario (walls, paths, routes, goals). Ours: 100,000
/// took 45 s and 2.9 GB to set up; 10,000 sets up in well under a second.
inline constexpr std::size_t kMaxScenarioVertices = 10000;
/// [m/s, rad/s] lowest robot.max_v and robot.max_omega. Ours: the TEB's band resizing
/// inserts poses in proportion to 1/max_v (max_v 1e-4 ran for minutes).
inline constexpr double kMinRobotSpeed = 0.01;
/// [-] most Box2D velocity or position iterations per step (Box2D manual suggests 8 and 3).
inline constexpr int kMaxSolverIterations = 100;
/// [shapes, draws] most shapes per spawn region and rejection-sampling draws per shape.
/// Ours: 100x the scenarios' largest; the draws loop is count x attempts distance checks.
inline constexpr int kMaxSpawnCount = 1000;
inline constexpr int kMaxSpawnAttempts = 100000;
/// [m/s] highest speed of the robot, a moving obstacle or a person. Ours: 10x a sprinter.
inline constexpr double kMaxSpeed = 100.0;
/// [nodes] most YAML nodes in a scenario once aliases are expanded (an alias bomb of 2.5 KB
/// expands to billions). Ours: 3x a scenario at kMaxScenarioVertices (an [x, y] is 3 nodes),
/// 500x the largest in scenarios/ (about 200); walking 1,000,000 took 1.7 s under ASan.
inline constexpr std::size_t kMaxYamlNodes = 100000;
/// [levels] deepest nesting of a YAML or JSON value (scenario files use 5, records 3).
inline constexpr std::size_t kMaxNestingDepth = 64;
/// [bytes] largest scenario, meta.json or experiment.json a reader loads whole.
inline constexpr std::size_t kMaxDocumentBytes = 16u << 20;
/// [bytes] largest trials.jsonl the resume and merge readers accept (read line by line).
inline constexpr std::size_t kMaxRecordFileBytes = 1u << 30;
/// [chars] longest bad value an error message repeats (longer ones end in "…").
inline constexpr std::size_t kMaxShownValueChars = 120;

/// `value` on one line (line breaks and tabs become spaces), cut to kMaxShownValueChars
/// characters plus "…" (on a UTF-8 boundary) if longer.
inline std::string shorten_for_message(const std::string& value) {
  std::size_t cut = value.size();
  if (cut > kMaxShownValueChars) {
    cut = kMaxShownValueChars;
    while (cut > 0 && (static_cast<unsigned char>(value[cut]) & 0xC0) == 0x80) --cut;
  }
  std::string out = value.substr(0, cut);
  for (char& c : out)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  if (cut < value.size()) out += "\u2026";
  return out;
}

}  // namespace sidestep
