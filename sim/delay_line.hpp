#pragma once
/// Delays in whole physics ticks, and a first-in first-out line of items in transit (scans
/// on their way to the stack, commands on their way to the wheels).
#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <utility>

namespace sidestep::sim {

/// [ticks] a delay of `seconds` at `rate_hz` physics: round(seconds * rate_hz), halves away
/// from zero (std::lround), never below 0. E.g. 0.2 s at 100 Hz = 20, 0.004 s = 0, 0.005 s = 1.
std::int64_t delay_ticks(double seconds, double rate_hz);

/// [ticks] one item's delay: delay_ticks(base_s + u) with u uniform in [-jitter_s, +jitter_s]
/// from `rng`. Draws from `rng` only when jitter_s > 0, so jitter-free trials keep their bits.
std::int64_t jittered_delay_ticks(double base_s, double jitter_s, double rate_hz, std::mt19937_64& rng);

/// Items leave in the order they entered: an item is due at max(sent + delay, the previous
/// item's due tick), so a short jittered delay never overtakes a long earlier one.
template <class T>
class DelayLine {
 public:
  /// Sends `item` at tick `now` with a delay of `ticks` (>= 0).
  void push(std::int64_t now, std::int64_t ticks, T item) {
    last_due_ = std::max(last_due_, now + ticks);
    items_.emplace_back(last_due_, std::move(item));
  }
  /// True when the oldest item is due at or before tick `now`.
  bool ready(std::int64_t now) const { return !items_.empty() && items_.front().first <= now; }
  /// The oldest item (call only when ready()).
  T pop() {
    T item = std::move(items_.front().second);
    items_.pop_front();
    return item;
  }
  std::size_t size() const { return items_.size(); }

 private:
  std::deque<std::pair<std::int64_t, T>> items_;  // (due tick, item), due ticks non-decreasing
  std::int64_t last_due_ = std::numeric_limits<std::int64_t>::min();
};

}  // namespace sidestep::sim
