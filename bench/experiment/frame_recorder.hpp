#pragma once
/// Bench-side glue between the trial loop and the renderer: TickObservers that feed a
/// render::FrameSink (`sidestep run --frames DIR [--every N] [--size WxH] [--video F.mp4]`).
/// Rendering is off unless an observer is set: run_trial builds no snapshot at all when
/// TrialRequest::observer is empty, and combine_observers() keeps it empty when every
/// part is empty.
#include <memory>
#include <vector>

#include "bench/render/frame_sink.hpp"
#include "bench/trial/trial.hpp"

namespace sidestep::bench {

/// An observer that hands every snapshot to `sink`; the observer shares ownership, so the
/// caller can keep the pointer to finish() the sink and read its stats after the trial.
TickObserver frame_observer(std::shared_ptr<render::FrameSink> sink);

/// One observer calling each non-empty observer of `parts` in order, or an empty observer
/// when none is set (so the trial still skips building snapshots).
TickObserver combine_observers(std::vector<TickObserver> parts);

}  // namespace sidestep::bench
