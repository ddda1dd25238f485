#include "bench/logs/replay_readers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string_view>

#include "bench/io/json_bounds.hpp"
#include "sim/bounded_input.hpp"
#include "core/input_error.hpp"
#include "core/limits.hpp"
#include "core/angle.hpp"

namespace sidestep::bench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void fail(const fs::path& file, long line, const std::string& key, const std::string& msg,
                       const std::string& value = {}) {
  throw InputError(describe_input_error(file.string(), static_cast<int>(line), key, msg, value));
}

std::ifstream open_or_fail(const fs::path& p) {
  std::ifstream in(p);
  if (!in) fail(p, 0, "", "cannot open file");
  return in;
}

/// Splits on `sep` (runs of spaces count as one separator when sep == ' ').
void split(std::string_view s, char sep, std::vector<std::string_view>& out) {
  out.clear();
  if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  std::size_t i = 0;
  while (i <= s.size()) {
    if (sep == ' ') {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
      if (i == s.size()) break;
    }
    std::size_t j = i;
    while (j < s.size() && s[j] != sep && !(sep == ' ' && s[j] == '\t')) ++j;
    out.push_back(s.substr(i, j - i));
    i = j + 1;
  }
}

double to_number(std::string_view v, const fs::path& file, long line, const std::string& key) {
  double x = 0.0;
  const char* b = v.data();
  const char* e = v.data() + v.size();
  const auto r = std::from_chars(b, e, x);
  if (v.empty() || r.ec != std::errc() || r.ptr != e || !std::isfinite(x))
    fail(file, line, key, "not a finite number", std::string(v));
  return x;
}

const json& key_or_fail(const json& j, const char* key, const fs::path& file, long line) {
  if (!j.is_object() || !j.contains(key)) fail(file, line, key, "missing");
  return j.at(key);
}

double json_number(const json& j, const char* key, const fs::path& file, long line) {
  const json& v = key_or_fail(j, key, file, line);
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(file, line, key, "not a finite number", json_brief(v));
  return v.get<double>();
}

/// `x` as a whole number for an index or id; InputError unless it is one within +-2^53
/// (exact in a double, so the conversion to an integer is defined).
std::int64_t whole_number(double x, const fs::path& file, long line, const std::string& key) {
  if (x != std::floor(x) || std::abs(x) > 9007199254740992.0)
    fail(file, line, key, "not a whole number within +-2^53", std::to_string(x));
  return static_cast<std::int64_t>(x);
}

}  // namespace

const char* to_string(ReplayFormat f) {
  switch (f) {
    case ReplayFormat::leg_tracker_csv: return "csv";
    case ReplayFormat::carmen: return "carmen";
    case ReplayFormat::jsonl: return "jsonl";
  }
  return "unknown";
}

ReplayFormat parse_replay_format(const std::string& name) {
  if (name == "csv") return ReplayFormat::leg_tracker_csv;
  if (name == "carmen") return ReplayFormat::carmen;
  if (name == "jsonl") return ReplayFormat::jsonl;
  throw InputError(describe_input_error("<command line>", 0, "--format", "expected csv, carmen or jsonl", name));
}

ReplayFormat detect_replay_format(const fs::path& input) {
  if (fs::is_directory(input)) return ReplayFormat::leg_tracker_csv;
  const std::string ext = input.extension().string();
  if (ext == ".csv") return ReplayFormat::leg_tracker_csv;
  if (ext == ".jsonl" || ext == ".json") return ReplayFormat::jsonl;
  if (ext == ".log" || ext == ".clf" || ext == ".carmen") return ReplayFormat::carmen;
  std::ifstream in = open_or_fail(input);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line[first] == '{') return ReplayFormat::jsonl;
    if (line.find("scan_index") != std::string::npos) return ReplayFormat::leg_tracker_csv;
    return ReplayFormat::carmen;
  }
  fail(input, 0, "", "empty file: cannot tell its format (pass --format)");
}

Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return Pose2{a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrap_angle(a.theta + b.theta)};
}

LegTrackerMeta read_leg_tracker_meta(const fs::path& meta_json) {
  const std::string text = read_file_bounded(meta_json, kMaxDocumentBytes);
  check_json_depth(text, meta_json.string(), 0);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number overflow
    fail(meta_json, 0, "", "not valid JSON: " + shorten_for_message(e.what()));
  }
  LegTrackerMeta m;
  const double beams = json_number(j, "beams", meta_json, 0);
  if (beams < 1 || beams != std::floor(beams) || beams > kMaxBeams)
    fail(meta_json, 0, "beams", "not an integer in [1, " + std::to_string(static_cast<long>(kMaxBeams)) + "]", std::to_string(beams));
  m.beams = static_cast<std::size_t>(beams);
  m.angle_min = json_number(j, "angle_min", meta_json, 0);
  m.angle_increment = json_number(j, "angle_increment", meta_json, 0);
  m.range_min = json_number(j, "range_min", meta_json, 0);
  m.range_max = json_number(j, "range_max", meta_json, 0);
  if (j.contains("scan_files")) {
    if (!j["scan_files"].is_array()) fail(meta_json, 0, "scan_files", "not an array", json_brief(j["scan_files"]));
    for (const json& f : j["scan_files"]) {
      if (!f.is_string()) fail(meta_json, 0, "scan_files", "not a file name", json_brief(f));
      m.scan_files.push_back(f.get<std::string>());
    }
  }
  if (j.contains("static_tf") && j["static_tf"].is_object()) {
    for (const auto& [name, v] : j["static_tf"].items()) {
      if (name.rfind("base_link->", 0) != 0) continue;
      // [[x, y, z, yaw]]
      const json& t = v.is_array() && !v.empty() && v[0].is_array() ? v[0] : v;
      if (!t.is_array() || t.size() < 4 || !t[0].is_number() || !t[1].is_number() || !t[3].is_number())
        fail(meta_json, 0, "static_tf." + name, "expected [[x, y, z, yaw]]", json_brief(v));
      m.laser_in_base = Pose2{t[0].get<double>(), t[1].get<double>(), t[3].get<double>()};
    }
  }
  return m;
}

std::vector<OdomSample> read_odom_csv(const fs::path& odom_csv) {
  std::ifstream in = open_or_fail(odom_csv);
  std::vector<OdomSample> out;
  std::string line;
  std::vector<std::string_view> f;
  long n = 0;
  static constexpr const char* kCols[] = {"stamp", "x", "y", "yaw"};
  while (std::getline(in, line)) {
    ++n;
    if (n == 1 && line.rfind("stamp", 0) == 0) continue;  // header
    if (line.empty() || line == "\r") continue;
    split(line, ',', f);
    if (f.size() < 4) fail(odom_csv, n, "", "expected stamp,x,y,yaw,... (truncated line)", line.substr(0, 80));
    OdomSample s;
    s.stamp = to_number(f[0], odom_csv, n, kCols[0]);
    s.pose.x = to_number(f[1], odom_csv, n, kCols[1]);
    s.pose.y = to_number(f[2], odom_csv, n, kCols[2]);
    s.pose.theta = to_number(f[3], odom_csv, n, kCols[3]);
    if (!out.empty() && s.stamp < out.back().stamp) fail(odom_csv, n, "stamp", "decreases", std::string(f[0]));
    out.push_back(s);
  }
  if (out.empty()) fail(odom_csv, 0, "", "no odometry rows");
  return out;
}

Pose2 interpolate_odom(const std::vector<OdomSample>& odom, double t) {
  if (odom.empty()) return Pose2{};
  if (t <= odom.front().stamp) return odom.front().pose;
  if (t >= odom.back().stamp) return odom.back().pose;
  const auto it = std::upper_bound(odom.begin(), odom.end(), t, [](double v, const OdomSample& s) { return v < s.stamp; });
  const OdomSample& b = *it;
  const OdomSample& a = *(it - 1);
  const double span = b.stamp - a.stamp;
  const double f = span > 0.0 ? (t - a.stamp) / span : 0.0;
  return Pose2{a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
               wrap_angle(a.pose.theta + f * wrap_angle(b.pose.theta - a.pose.theta))};
}

ReplayLog read_leg_tracker(const LegTrackerInputs& in) {
  const bool is_dir = fs::is_directory(in.input);
  if (!is_dir && !fs::exists(in.input)) fail(in.input, 0, "", "no such file or folder");
  const fs::path folder = is_dir ? in.input : in.input.parent_path();
  const fs::path meta_path = in.meta ? *in.meta : folder / "meta.json";
  if (!fs::exists(meta_path)) fail(meta_path, 0, "", "meta.json not found (pass --meta)");
  const LegTrackerMeta meta = read_leg_tracker_meta(meta_path);

  std::vector<fs::path> files;
  if (!is_dir) {
    files.push_back(in.input);
  } else if (!meta.scan_files.empty()) {
    for (const auto& f : meta.scan_files) files.push_back(folder / f);
  } else {
    for (const auto& e : fs::directory_iterator(folder)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("scans_", 0) == 0 && e.path().extension() == ".csv") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
  }
  if (files.empty()) fail(folder, 0, "", "no scans_NNN.csv files");

  std::vector<OdomSample> odom;
  if (in.odom) odom = read_odom_csv(*in.odom);

  ReplayLog log;
  log.format = ReplayFormat::leg_tracker_csv;
  log.world_frame = in.odom ? "odom" : "laser";
  log.source = meta_path.string();
  std::map<long, std::size_t> by_index;
  std::vector<std::string_view> f;
  std::string line;
  for (const fs::path& file : files) {
    log.source += " " + file.string();
    std::ifstream s = open_or_fail(file);
    long n = 0;
    while (std::getline(s, line)) {
      ++n;
      if (n == 1 && line.rfind("scan_index", 0) == 0) continue;
      if (line.empty() || line == "\r") continue;
      split(line, ',', f);
      if (f.size() != meta.beams + 3)
        fail(file, n, "", "expected " + std::to_string(meta.beams + 3) + " fields (scan_index,bag_time,stamp,r0..r" +
                              std::to_string(meta.beams - 1) + "), got " + std::to_string(f.size()),
             std::string(f.empty() ? std::string_view{} : f.back()).substr(0, 40));
      ReplayFrame fr;
      const double idx = to_number(f[0], file, n, "scan_index");
      if (idx < 0 || idx != std::floor(idx)) fail(file, n, "scan_index", "not a non-negative integer", std::string(f[0]));
      fr.index = whole_number(idx, file, n, "scan_index");
      to_number(f[1], file, n, "bag_time");
      fr.scan.stamp = to_number(f[2], file, n, "stamp");
      fr.scan.angle_min = meta.angle_min;
      fr.scan.angle_increment = meta.angle_increment;
      fr.scan.range_min = meta.range_min;
      fr.scan.range_max = meta.range_max;
      fr.scan.ranges.resize(meta.beams);
      for (std::size_t i = 0; i < meta.beams; ++i) {
        const std::string_view v = f[i + 3];
        int mm = 0;
        const auto r = std::from_chars(v.data(), v.data() + v.size(), mm);
        if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size() || mm < -1)
          fail(file, n, "r" + std::to_string(i), "expected integer millimetres (>0, 0 invalid, -1 no return)", std::string(v));
        fr.scan.ranges[i] = mm > 0 ? mm / 1000.0 : (mm == 0 ? kNaN : kInf);
      }
      fr.scan.sensor_pose = in.odom ? compose(interpolate_odom(odom, fr.scan.stamp), meta.laser_in_base) : Pose2{};
      if (by_index.count(fr.index)) fail(file, n, "scan_index", "repeated", std::string(f[0]));
      by_index[fr.index] = log.frames.size();
      log.frames.push_back(std::move(fr));
    }
  }

  if (in.gt) {
    log.has_ground_truth = true;
    std::ifstream g = open_or_fail(*in.gt);
    long n = 0;
    while (std::getline(g, line)) {
      ++n;
      if (n == 1 && line.rfind("scan_index", 0) == 0) continue;
      if (line.empty() || line == "\r") continue;
      split(line, ',', f);
      if (f.size() != 5) fail(*in.gt, n, "", "expected scan_index,bag_time,person_id,x,y (5 fields), got " + std::to_string(f.size()), line.substr(0, 60));
      const long idx = whole_number(to_number(f[0], *in.gt, n, "scan_index"), *in.gt, n, "scan_index");
      const auto it = by_index.find(idx);
      if (it == by_index.end()) fail(*in.gt, n, "scan_index", "no scan with this index", std::string(f[0]));
      ReplayFrame& fr = log.frames[it->second];
      tracker::MotObject o;
      o.id = whole_number(to_number(f[2], *in.gt, n, "person_id"), *in.gt, n, "person_id");
      const Pose2 p = compose(fr.scan.sensor_pose, Pose2{to_number(f[3], *in.gt, n, "x"), to_number(f[4], *in.gt, n, "y"), 0.0});
      o.x = p.x;
      o.y = p.y;
      fr.annotated = true;
      fr.ground_truth.push_back(o);
    }
  }
  return log;
}

ReplayLog read_carmen(const fs::path& path) {
  std::ifstream in = open_or_fail(path);
  ReplayLog log;
  log.format = ReplayFormat::carmen;
  log.world_frame = "map";
  log.source = path.string();
  std::string line;
  std::vector<std::string_view> f;
  long n = 0;
  long count = 0;
  constexpr double kPi = 3.14159265358979323846;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("FLASER", 0) != 0) continue;
    split(line, ' ', f);
    if (f.size() < 2) fail(path, n, "FLASER", "missing beam count (truncated line)");
    const double nb = to_number(f[1], path, n, "num_readings");
    if (nb < 1 || nb != std::floor(nb) || nb > kMaxBeams) fail(path, n, "num_readings", "not a positive integer", std::string(f[1]));
    const std::size_t beams = static_cast<std::size_t>(nb);
    if (f.size() != beams + 11)
      fail(path, n, "FLASER", "expected " + std::to_string(beams + 11) + " fields for " + std::to_string(beams) +
                                  " readings, got " + std::to_string(f.size()) + " (truncated or garbled line)",
           std::string(f.back()).substr(0, 40));
    ReplayFrame fr;
    fr.index = count++;
    fr.scan.angle_min = -kPi / 2.0;
    fr.scan.angle_increment = beams == 180 ? kPi / 180.0 : (beams > 1 ? kPi / static_cast<double>(beams - 1) : 0.0);
    fr.scan.range_min = 0.0;
    fr.scan.range_max = 80.0;
    fr.scan.ranges.resize(beams);
    for (std::size_t i = 0; i < beams; ++i) {
      const double r = to_number(f[2 + i], path, n, "r" + std::to_string(i));
      if (r < 0.0) fail(path, n, "r" + std::to_string(i), "negative range", std::string(f[2 + i]));
      fr.scan.ranges[i] = r >= 80.0 ? kInf : r;
    }
    const std::size_t k = 2 + beams;
    fr.scan.sensor_pose = Pose2{to_number(f[k], path, n, "x"), to_number(f[k + 1], path, n, "y"),
                                to_number(f[k + 2], path, n, "theta")};
    for (std::size_t i = k + 3; i < k + 6; ++i) to_number(f[i], path, n, "odom");
    fr.scan.stamp = to_number(f[k + 6], path, n, "ipc_time");
    to_number(f[k + 8], path, n, "logger_time");
    log.frames.push_back(std::move(fr));
  }
  return log;
}

ReplayLog read_sidestep_jsonl(const fs::path& path) {
  std::ifstream in = open_or_fail(path);
  ReplayLog log;
  log.format = ReplayFormat::jsonl;
  log.world_frame = "world";
  log.source = path.string();
  log.has_ground_truth = true;
  std::string line;
  long n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    check_json_depth(line, path.string(), n);
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for a number overflow
      fail(path, n, "", "garbled JSON line", line.substr(0, 60));
    }
    if (!j.is_object()) fail(path, n, "", "expected a JSON object", line.substr(0, 60));
    const json& type = key_or_fail(j, "type", path, n);
    if (!header) {
      if (type != "header" || !j.contains("format") || j["format"] != "sidestep-record")
        fail(path, n, "format", "first line must be the sidestep-record header", line.substr(0, 60));
      if (!j.contains("version") || j["version"] != 1)
        fail(path, n, "version", "unsupported record version", j.contains("version") ? json_brief(j["version"]) : "");
      header = true;
      continue;
    }
    if (type != "tick") continue;  // other record types carry no scans
    if (!j.contains("scan") || j["scan"].is_null()) continue;
    const json& s = j["scan"];
    ReplayFrame fr;
    const double tick = json_number(j, "tick", path, n);
    fr.index = whole_number(tick, path, n, "tick");
    fr.scan.stamp = json_number(s, "stamp", path, n);
    fr.scan.angle_min = json_number(s, "angle_min", path, n);
    fr.scan.angle_increment = json_number(s, "angle_increment", path, n);
    fr.scan.range_min = json_number(s, "range_min", path, n);
    fr.scan.range_max = json_number(s, "range_max", path, n);
    const json& pose = key_or_fail(s, "sensor_pose", path, n);
    fr.scan.sensor_pose = Pose2{json_number(pose, "x", path, n), json_number(pose, "y", path, n), json_number(pose, "theta", path, n)};
    const json& ranges = key_or_fail(s, "ranges", path, n);
    if (!ranges.is_array()) fail(path, n, "ranges", "not an array", json_brief(ranges));
    fr.scan.ranges.reserve(ranges.size());
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      const json& r = ranges[i];
      if (r.is_null()) {
        fr.scan.ranges.push_back(kNaN);
        continue;
      }
      if (!r.is_number()) fail(path, n, "ranges[" + std::to_string(i) + "]", "not a number", json_brief(r));
      const double v = r.get<double>();
      fr.scan.ranges.push_back(v == -1.0 ? kInf : (v == 0.0 ? kNaN : v));
    }
    fr.annotated = true;
    fr.gt_has_velocity = true;
    if (j.contains("agents")) {
      const json& agents = j["agents"];
      if (!agents.is_array()) fail(path, n, "agents", "not an array", json_brief(agents));
      for (const json& a : agents) {
        tracker::MotObject o;
        o.id = whole_number(json_number(a, "id", path, n), path, n, "id");
        o.x = json_number(a, "x", path, n);
        o.y = json_number(a, "y", path, n);
        o.vx = a.contains("vx") ? json_number(a, "vx", path, n) : 0.0;
        o.vy = a.contains("vy") ? json_number(a, "vy", path, n) : 0.0;
        fr.ground_truth.push_back(o);
      }
    }
    log.frames.push_back(std::move(fr));
  }
  if (!header) fail(path, 0, "", "empty record: no header line");
  return log;
}

}  // namespace sidestep::bench
