#include "bench/experiment/progress.hpp"

#include <unistd.h>

#include <cmath>

namespace sidestep::bench {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  char buf[32];
  if (seconds < 60) {
    std::snprintf(buf, sizeof buf, "%.1fs", seconds);
  } else if (seconds < 3600) {
    const long s = std::lround(seconds);
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / 60);
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", m / 60, m % 60);
  }
  return buf;
}

StreamProgress StreamProgress::for_stderr() { return StreamProgress(stderr, isatty(fileno(stderr)) == 1); }

void StreamProgress::start(const std::string& title, long total, long done, long successes) {
  title_ = title;
  total_ = total;
  resumed_ = done;
  done_ = done;
  successes_ = successes;
  started_ = std::chrono::steady_clock::now();
  last_draw_ = {};
  last_decile_ = total > 0 ? static_cast<int>(10 * done / total) : 10;
  if (!live_) std::fprintf(stream_, "%s: %ld trials to run (%ld already done)\n", title.c_str(), total - done, done);
  else update(done, successes);
}

std::string StreamProgress::status_text(long done, long successes) const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  const long ran = done - resumed_;
  const double rate = elapsed > 0 ? ran / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done) / rate : NAN;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%ld/%ld  successes %ld  %.2f trials/s  ETA %s", done, total_, successes,
                rate, format_duration(eta).c_str());
  return buf;
}

void StreamProgress::update(long done, long successes) {
  done_ = done;
  successes_ = successes;
  if (live_) {
    const auto now = std::chrono::steady_clock::now();
    if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? static_cast<int>(kWidth * done / total_) : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stream_, "\r%s [%s] %s\x1b[K", title_.c_str(), bar.c_str(), status_text(done, successes).c_str());
    std::fflush(stream_);
    return;
  }
  const int decile = total_ > 0 ? static_cast<int>(10 * done / total_) : 10;
  if (decile > last_decile_) {
    last_decile_ = decile;
    std::fprintf(stream_, "%s: %3d%%  %s\n", title_.c_str(), decile * 10, status_text(done, successes).c_str());
    std::fflush(stream_);
  }
}

void StreamProgress::finish() {
  if (live_) {
    last_draw_ = {};
    update(done_, successes_);
    std::fprintf(stream_, "\n");
  }
  std::fflush(stream_);
}

}  // namespace sidestep::bench
