#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/logs/replay.hpp"
#include "bench/logs/replay_readers.hpp"
#include "core/input_error.hpp"

namespace fs = std::filesystem;
using namespace sidestep;

namespace {

/// A fresh folder under the build tree for one test's files.
fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(SIDESTEP_BINARY_DIR) / "test_scratch" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const char* kMeta = R"({"beams": 4, "angle_min": -0.1, "angle_increment": 0.1, "range_min": 0.03,
  "range_max": 11.0, "scan_files": ["scans_000.csv"],
  "static_tf": {"base_link->laser": [[0.5, 0.0, 0.0, 0.0]]}})";

/// The InputError message of f(), or "" when it does not throw.
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("replay_readers: leg_tracker CSV ranges, meta.json beside the scans") {
  const fs::path d = scratch("leg_csv");
  write(d / "meta.json", kMeta);
  write(d / "scans_000.csv",
        "scan_index,bag_time,stamp,r0,r1,r2,r3\n"
        "0,100.0,100.01,1500,0,-1,2000\n"
        "1,100.1,100.11,1501,1502,1503,1504\n");
  const auto log = bench::read_leg_tracker({d, {}, {}, {}});
  REQUIRE(log.frames.size() == 2);
  const Scan& s = log.frames[0].scan;
  CHECK(s.stamp == 100.01);
  CHECK(s.angle_min == -0.1);
  CHECK(s.ranges[0] == 1.5);           // millimetres -> metres
  CHECK(std::isnan(s.ranges[1]));      // 0: invalid
  CHECK(std::isinf(s.ranges[2]));      // -1: no return
  CHECK(log.frames[1].index == 1);
  CHECK(log.world_frame == "laser");
  CHECK(s.sensor_pose.x == 0.0);       // no odom: the laser frame is the world
  CHECK(bench::detect_replay_format(d) == bench::ReplayFormat::leg_tracker_csv);
  CHECK(bench::detect_replay_format(d / "scans_000.csv") == bench::ReplayFormat::leg_tracker_csv);
}

TEST_CASE("replay_readers: odom puts the laser in the odom frame, gt is transformed with it") {
  const fs::path d = scratch("leg_odom");
  write(d / "meta.json", kMeta);
  write(d / "scans_000.csv", "scan_index,bag_time,stamp,r0,r1,r2,r3\n7,10.0,10.5,1000,1000,1000,1000\n");
  // base_link at t = 10.5 interpolates to (1, 2, pi/2); laser 0.5 m ahead: (1, 2.5, pi/2).
  write(d / "odom.csv", "stamp,x,y,yaw,v_x,omega_z\n10.0,1.0,1.0,1.5707963267948966,0,0\n11.0,1.0,3.0,1.5707963267948966,0,0\n");
  // gt (1, 0) in the laser frame: 1 m along the laser's x = world +y: (1, 3.5).
  write(d / "gt.csv", "scan_index,bag_time,person_id,x,y\n7,10.05,3,1.0,0.0\n");
  const auto log = bench::read_leg_tracker({d, {}, d / "odom.csv", d / "gt.csv"});
  const Pose2& p = log.frames[0].scan.sensor_pose;
  CHECK(p.x == Approx(1.0));
  CHECK(p.y == Approx(2.5));
  CHECK(p.theta == Approx(M_PI / 2));
  REQUIRE(log.frames[0].annotated);
  REQUIRE(log.frames[0].ground_truth.size() == 1);
  CHECK(log.frames[0].ground_truth[0].id == 3);
  CHECK(log.frames[0].ground_truth[0].x == Approx(1.0));
  CHECK(log.frames[0].ground_truth[0].y == Approx(3.5));
}

TEST_CASE("replay_readers: a truncated or garbled CSV line names file, line and value") {
  const fs::path d = scratch("leg_bad");
  write(d / "meta.json", kMeta);
  write(d / "scans_000.csv", "scan_index,bag_time,stamp,r0,r1,r2,r3\n0,1,1,1,1,1,1\n1,2,2,1,1\n");
  std::string e = error_of([&] { bench::read_leg_tracker({d, {}, {}, {}}); });
  CHECK(e.find("scans_000.csv:3") != std::string::npos);
  CHECK(e.find("expected 7 fields") != std::string::npos);
  write(d / "scans_000.csv", "scan_index,bag_time,stamp,r0,r1,r2,r3\n0,1,1,1,12x4,1,1\n");
  e = error_of([&] { bench::read_leg_tracker({d, {}, {}, {}}); });
  CHECK(e.find("scans_000.csv:2") != std::string::npos);
  CHECK(e.find("'r1'") != std::string::npos);
  CHECK(e.find("12x4") != std::string::npos);
  write(d / "meta.json", R"({"beams": 4, "angle_min": "x"})");
  e = error_of([&] { bench::read_leg_tracker({d, {}, {}, {}}); });
  CHECK(e.find("meta.json") != std::string::npos);
  CHECK(e.find("angle_min") != std::string::npos);
}

TEST_CASE("replay_readers: CARMEN FLASER lines, no-return beams, truncated line") {
  const fs::path d = scratch("carmen");
  write(d / "log.log",
        "# comment\nPARAM robot_frontlaser_offset 0.0 nohost 0\nODOM 0 0 0 0 0 0 0.1 pippo 0.1\n"
        "FLASER 3 1.0 2.0 85.0 0.5 0.6 0.1 0.5 0.6 0.1 12.5 pippo 12.5\n");
  const auto log = bench::read_carmen(d / "log.log");
  REQUIRE(log.frames.size() == 1);
  const Scan& s = log.frames[0].scan;
  CHECK(s.ranges[0] == 1.0);
  CHECK(std::isinf(s.ranges[2]));  // >= 80 m: no return
  CHECK(s.angle_min == Approx(-M_PI / 2));
  CHECK(s.angle_increment == Approx(M_PI / 2));  // 3 beams over 180 deg
  CHECK(s.stamp == 12.5);
  CHECK(s.sensor_pose.y == 0.6);
  CHECK(bench::detect_replay_format(d / "log.log") == bench::ReplayFormat::carmen);
  write(d / "cut.log", "ODOM 0 0 0 0 0 0 0.1 pippo 0.1\nFLASER 3 1.0 2.0 85.0 0.5 0.6\n");
  const std::string e = error_of([&] { bench::read_carmen(d / "cut.log"); });
  CHECK(e.find("cut.log:2") != std::string::npos);
  CHECK(e.find("truncated") != std::string::npos);
}

TEST_CASE("replay_readers: sidestep JSONL records, agents are the ground truth") {
  const fs::path d = scratch("jsonl");
  write(d / "run.jsonl",
        R"({"type":"header","format":"sidestep-record","version":1,"scenario":"s.yaml","method":"proposed","seed":1})"
        "\n"
        R"({"type":"tick","tick":0,"t":0.0,"robot":{"x":0,"y":0,"theta":0,"v":0,"omega":0},"command":{"v":0,"omega":0},)"
        R"("scan":{"stamp":0.0,"angle_min":-1,"angle_increment":0.5,"range_min":0.05,"range_max":20,)"
        R"("sensor_pose":{"x":1,"y":2,"theta":0.5},"ranges":[1.5,-1,0,2]},)"
        R"("agents":[{"id":4,"kind":"person","x":3,"y":4,"vx":0.5,"vy":0,"radius":0.3}]})"
        "\n");
  const auto log = bench::read_sidestep_jsonl(d / "run.jsonl");
  REQUIRE(log.frames.size() == 1);
  const Scan& s = log.frames[0].scan;
  CHECK(s.ranges[0] == 1.5);
  CHECK(std::isinf(s.ranges[1]));
  CHECK(std::isnan(s.ranges[2]));
  CHECK(s.sensor_pose.theta == 0.5);
  REQUIRE(log.frames[0].ground_truth.size() == 1);
  CHECK(log.frames[0].ground_truth[0].vx == 0.5);
  CHECK(log.has_ground_truth);
  CHECK(bench::detect_replay_format(d / "run.jsonl") == bench::ReplayFormat::jsonl);

  write(d / "bad.jsonl", R"({"type":"header","format":"sidestep-record","version":1})"
                         "\n"
                         R"({"type":"tick","tick":0,"scan":{"stamp":)"
                         "\n");
  std::string e = error_of([&] { bench::read_sidestep_jsonl(d / "bad.jsonl"); });
  CHECK(e.find("bad.jsonl:2") != std::string::npos);
  CHECK(e.find("garbled") != std::string::npos);
  write(d / "nokey.jsonl", R"({"type":"header","format":"sidestep-record","version":1})"
                           "\n"
                           R"({"type":"tick","tick":0,"scan":{"stamp":0.1,"angle_min":0}})"
                           "\n");
  e = error_of([&] { bench::read_sidestep_jsonl(d / "nokey.jsonl"); });
  CHECK(e.find("nokey.jsonl:2") != std::string::npos);
  CHECK(e.find("angle_increment") != std::string::npos);
  write(d / "noheader.jsonl", R"({"type":"tick","tick":0})" "\n");
  e = error_of([&] { bench::read_sidestep_jsonl(d / "noheader.jsonl"); });
  CHECK(e.find("noheader.jsonl:1") != std::string::npos);
}

TEST_CASE("replay_readers: run_replay writes one JSON line per processed scan") {
  const fs::path d = scratch("run_replay");
  write(d / "meta.json", kMeta);
  write(d / "scans_000.csv",
        "scan_index,bag_time,stamp,r0,r1,r2,r3\n0,1,1.0,1000,1000,1000,1000\n1,1,1.1,1000,1000,1000,1000\n"
        "2,1,1.1,1000,1000,1000,1000\n3,1,1.3,1000,1000,1000,1000\n");
  const auto log = bench::read_leg_tracker({d, {}, {}, {}});
  std::ostringstream out;
  const auto s = bench::run_replay(log, bench::ReplayOptions{}, &out);
  // Scan 2 repeats stamp 1.1: rejected. Scan 0 warms the centred median up.
  CHECK(s.scans == 4);
  CHECK(s.rejected == 1);
  CHECK(s.warming_up == 1);
  CHECK(s.processed == 2);
  const std::string text = out.str();
  CHECK(std::count(text.begin(), text.end(), '\n') == 2);
  CHECK_FALSE(s.mot.has_value());
}

TEST_CASE("replay_readers: sidestep track exits 2 on a garbled log") {
  const fs::path bin = fs::path(SIDESTEP_BINARY_DIR) / "sidestep";
  REQUIRE(fs::is_regular_file(bin));  // test_bench depends on the sidestep target
  const fs::path d = scratch("cli");
  write(d / "bad.log", "FLASER 180 1.0 2.0\n");
  const std::string cmd = bin.string() + " track " + (d / "bad.log").string() + " > " + (d / "out.txt").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  CHECK(WEXITSTATUS(status) == 2);
  std::ifstream in(d / "out.txt");
  const std::string msg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(msg.find("bad.log:1") != std::string::npos);
}

TEST_CASE("replay_readers: sidestep track --preset picks the tracker, per-variant flags override it") {
  const fs::path bin = fs::path(SIDESTEP_BINARY_DIR) / "sidestep";
  REQUIRE(fs::is_regular_file(bin));  // test_bench depends on the sidestep target
  const fs::path d = scratch("cli_preset");
  write(d / "meta.json", kMeta);
  write(d / "scans_000.csv",
        "scan_index,bag_time,stamp,r0,r1,r2,r3\n0,1,1.0,1000,1000,1000,1000\n1,1,1.1,1000,1000,1000,1000\n");
  const auto run = [&](const std::string& flags, std::string& text) {
    const std::string cmd = bin.string() + " track " + d.string() + " " + flags + " > " + (d / "out.txt").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    std::ifstream in(d / "out.txt");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return WEXITSTATUS(status);
  };
  std::string text;
  // Default: the experiments' tracker (least-squares circles, growing eq. (4), spatial median).
  CHECK(run("", text) == 0);
  CHECK(text.find("preset=experiments circle=lsq segmentation=growing median=spatial") != std::string::npos);
  // The paper as printed, then one variant swapped back.
  CHECK(run("--preset paper", text) == 0);
  CHECK(text.find("preset=paper circle=chord segmentation=printed") != std::string::npos);
  CHECK(run("--preset paper --circle lsq", text) == 0);
  CHECK(text.find("preset=paper circle=lsq segmentation=printed") != std::string::npos);
  // A bad value names the flag and the value, exit 2.
  CHECK(run("--preset tuned", text) == 2);
  CHECK(text.find("--preset") != std::string::npos);
  CHECK(text.find("tuned") != std::string::npos);
}
