#pragma once
/// Progress of a batch of trials on stderr: a live bar on a terminal (done/total, successes
/// so far, trials/s, ETA), otherwise one line per 10 % for CI logs. The clock it reads is
/// the wall clock of the harness, never the simulated loop's.
#include <chrono>
#include <cstdio>
#include <string>

namespace sidestep::bench {

/// What the runner reports; called with the runner's lock held, from any worker thread.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  /// `total` trials in this run, of which `done` (with `successes`) were already finished
  /// (--resume).
  virtual void start(const std::string& title, long total, long done, long successes) = 0;
  virtual void update(long done, long successes) = 0;
  virtual void finish() = 0;
};

/// Writes to a FILE* (stderr); `live` picks the bar (true) or the 10 % lines (false).
class StreamProgress final : public ProgressSink {
 public:
  StreamProgress(std::FILE* stream, bool live) : stream_(stream), live_(live) {}
  /// live = isatty(stderr).
  static StreamProgress for_stderr();

  void start(const std::string& title, long total, long done, long successes) override;
  void update(long done, long successes) override;
  void finish() override;

 private:
  std::string status_text(long done, long successes) const;
  std::FILE* stream_;
  bool live_;
  std::string title_;
  long total_ = 0, resumed_ = 0, done_ = 0, successes_ = 0;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point started_{};
  std::chrono::steady_clock::time_point last_draw_{};
};

/// Renders "12m05s" / "3.4s" for ETAs and wall times.
std::string format_duration(double seconds);

}  // namespace sidestep::bench
