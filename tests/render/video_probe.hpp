#pragma once
/// What ffprobe says about a video file, for the tests that write real videos through
/// ffmpeg (they skip with a WARN when ffmpeg is not installed).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sidestep::render::testing {

/// The first video stream of a file as ffprobe decodes it (every frame is decoded to be
/// counted). `ok` is false when ffprobe failed or printed nothing.
struct VideoProbe {
  bool ok = false;
  int width = 0;
  int height = 0;
  long frames = 0;
  std::string codec;
};

inline VideoProbe probe_video(const std::filesystem::path& ffprobe,
                              const std::filesystem::path& file) {
  const std::string command = "'" + ffprobe.string() +
                              "' -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=codec_name,width,height,nb_read_frames "
                              "-of default=noprint_wrappers=1 '" +
                              file.string() + "' 2>/dev/null";
  VideoProbe probe;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return probe;
  std::string text;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) text += buffer;
  const int status = ::pclose(pipe);
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "width") probe.width = std::stoi(value);
    if (key == "height") probe.height = std::stoi(value);
    if (key == "nb_read_frames") probe.frames = std::stol(value);
    if (key == "codec_name") probe.codec = value;
  }
  probe.ok = status == 0 && probe.width > 0;
  return probe;
}

/// Whether bytes 4..7 of `file` are "ftyp", the first box of an MP4 (ISO BMFF) file.
inline bool has_mp4_header(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char head[8] = {};
  in.read(head, sizeof head);
  return in.gcount() == 8 && std::string(head + 4, 4) == "ftyp";
}

}  // namespace sidestep::render::testing
