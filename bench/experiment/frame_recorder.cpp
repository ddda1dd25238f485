#include "bench/experiment/frame_recorder.hpp"

#include <algorithm>
#include <utility>

namespace sidestep::bench {

TickObserver frame_observer(std::shared_ptr<render::FrameSink> sink) {
  if (!sink) return {};
  return [sink = std::move(sink)](const FrameSnapshot& s) { sink->consume(s); };
}

TickObserver combine_observers(std::vector<TickObserver> parts) {
  parts.erase(std::remove_if(parts.begin(), parts.end(),
                             [](const TickObserver& o) { return !o; }),
              parts.end());
  if (parts.empty()) return {};
  if (parts.size() == 1) return std::move(parts.front());
  return [parts = std::move(parts)](const FrameSnapshot& s) {
    for (const auto& o : parts) o(s);
  };
}

}  // namespace sidestep::bench
