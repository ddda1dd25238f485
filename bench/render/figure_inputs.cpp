#include "bench/render/figure_inputs.hpp"

#include <cmath>
#include <map>

#include "core/angle.hpp"

namespace sidestep::render {

TrajectoryPanel trajectory_panel(const TrialRecording& rec, const std::string& title,
                                 double robot_radius, double interval_s) {
  TrajectoryPanel panel;
  panel.title = title;
  FootprintSeries robot{"robot", robot_radius, true, {}};
  std::map<std::int64_t, FootprintSeries> agents;  // by id: stable, ascending order
  if (rec.ticks.empty() || !(interval_s > 0.0)) {
    panel.series.push_back(robot);
    return panel;
  }
  const double t0 = rec.ticks.front().t;
  double next = t0;
  for (const auto& tick : rec.ticks) {
    if (tick.t < next - 1e-9) continue;
    // The next footprint is due at the following multiple of the interval.
    next = t0 + (std::floor((tick.t - t0) / interval_s + 1e-9) + 1.0) * interval_s;
    robot.samples.push_back({tick.t, Vec2(tick.robot.x, tick.robot.y)});
    for (const auto& a : tick.agents) {
      auto [it, inserted] = agents.try_emplace(a.id);
      if (inserted) it->second = FootprintSeries{a.kind + " " + std::to_string(a.id), a.radius,
                                                 false, {}};
      it->second.samples.push_back({tick.t, a.position});
    }
  }
  panel.series.push_back(std::move(robot));
  for (auto& [id, s] : agents) panel.series.push_back(std::move(s));
  return panel;
}

MotionPanel motion_panel(const TrialRecording& rec, const std::string& title) {
  MotionPanel panel;
  panel.title = title;
  double unwrapped = 0.0, previous_raw = 0.0;
  for (std::size_t i = 0; i < rec.ticks.size(); ++i) {
    const auto& t = rec.ticks[i];
    unwrapped = i == 0 ? t.robot.theta : unwrapped + wrap_angle(t.robot.theta - previous_raw);
    previous_raw = t.robot.theta;
    panel.samples.push_back({t.t, t.v, t.omega, unwrapped});
  }
  return panel;
}

}  // namespace sidestep::render
