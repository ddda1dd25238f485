#include "bench/render/video_pipe.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string_view>

extern char** environ;

namespace sidestep::render {

std::filesystem::path find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path || program.empty()) return {};
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    const std::filesystem::path candidate =
        std::filesystem::path(dir.empty() ? "." : std::string(dir)) / program;
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) {
      return candidate;
    }
    if (colon == std::string_view::npos) return {};
    rest.remove_prefix(colon + 1);
  }
}

VideoPipe::VideoPipe(const std::filesystem::path& file, int width, int height, double fps)
    : file_(file), frame_bytes_(static_cast<std::size_t>(width) * height * 4) {
  const std::filesystem::path ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) {
    status_ = "ffmpeg is not installed (apt-get install ffmpeg): no video written to " +
              file.string();
    return;
  }
  if (width <= 0 || height <= 0 || !(fps > 0.0)) {
    status_ = "video: bad frame size or rate, no video written";
    return;
  }
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    status_ = "video: cannot create a pipe to ffmpeg";
    return;
  }
  char fps_text[32];
  std::snprintf(fps_text, sizeof fps_text, "%.6g", fps);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::vector<std::string> args = {ffmpeg.string(), "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size, "-r",
                                   fps_text, "-i", "-", "-vf",
                                   "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p",
                                   file.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const int rc = posix_spawn(&child_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    child_ = -1;
    status_ = "video: cannot start " + ffmpeg.string();
    return;
  }
  fd_ = fds[1];
  status_ = "writing " + file.string();
}

VideoPipe::~VideoPipe() { finish(); }

bool VideoPipe::write_frame(const std::vector<std::uint8_t>& rgba) {
  if (fd_ < 0) return false;
  if (rgba.size() != frame_bytes_) {
    status_ = "video: frame size changed, video stopped";
    finish();
    return false;
  }
  // Block SIGPIPE in this thread so a dead ffmpeg gives EPIPE instead of killing us.
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  const std::uint8_t* p = rgba.data();
  std::size_t left = rgba.size();
  bool failed = false;
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failed = true;
      break;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (failed) {
    const timespec zero{0, 0};
    while (sigtimedwait(&block, nullptr, &zero) > 0) {
    }  // discard the pending SIGPIPE
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (failed) {
    status_ = "video: ffmpeg stopped reading; " + file_.string() + " is incomplete";
    ::close(fd_);
    fd_ = -1;
    if (child_ > 0) ::waitpid(child_, nullptr, 0);
    child_ = -1;
    return false;
  }
  ++frames_;
  return true;
}

bool VideoPipe::finish() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
    int wstatus = 0;
    pid_t r = -1;
    do {
      r = ::waitpid(child_, &wstatus, 0);
    } while (r < 0 && errno == EINTR);
    child_ = -1;
    ok_ = r > 0 && WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0 && frames_ > 0;
    status_ = ok_ ? "wrote " + std::to_string(frames_) + " frames to " + file_.string()
                  : "video: ffmpeg failed; " + file_.string() + " may be missing or broken";
  }
  return ok_;
}

}  // namespace sidestep::render
