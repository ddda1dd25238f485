// Figs. 7 and 8 of the paper from re-run head-on trials.
#include "bench/experiment/paper_figures.hpp"

#include <cmath>

#include "bench/render/figure_inputs.hpp"
#include "bench/render/figures.hpp"
#include "bench/experiment/seed.hpp"
#include "bench/trial/trial.hpp"

namespace sidestep::bench {

namespace {

/// A trial's ticks as the figure builders read them (same fields as a --record file).
render::TrialRecording record_in_memory(const sim::Scenario& scenario, const std::string& method,
                                        std::uint64_t seed, std::vector<std::vector<Vec2>>& walls,
                                        Outcome& outcome) {
  render::TrialRecording rec;
  rec.method = method;
  TrialRequest req;
  req.scenario = &scenario;
  req.method = method;
  req.seed = seed;
  req.observer = [&](const FrameSnapshot& s) {
    if (walls.empty() && s.map != nullptr) walls = s.map->wall_polylines;
    render::RecordedTick t;
    t.tick = s.tick;
    t.t = s.time_s;
    t.robot = s.robot_pose;
    t.v = s.robot_v;
    t.omega = s.robot_omega;
    t.command = s.command;
    for (const auto& a : s.agents) t.agents.push_back({a.id, a.kind, a.position, a.velocity, a.radius});
    rec.ticks.push_back(std::move(t));
  };
  outcome = run_trial(req).outcome;
  return rec;
}

}  // namespace

std::vector<std::filesystem::path> write_paper_trial_figures(const std::filesystem::path& out_dir,
                                                             const PreparedExperiment& headon) {
  std::vector<render::TrajectoryPanel> trajectories;
  std::vector<render::MotionPanel> motions;
  const std::vector<Condition> conditions = conditions_of(headon.spec);
  char letter = 'a';
  for (const std::string& method : headon.spec.methods) {
    for (const double speed : kPaperFigureSpeeds) {
      for (std::size_t c = 0; c < conditions.size(); ++c) {
        if (!conditions[c].value || std::abs(*conditions[c].value - speed) > 1e-9) continue;
        const std::uint64_t seed = derive_trial_seed(headon.spec.seed, headon.spec.name, conditions[c].label, 0);
        std::vector<std::vector<Vec2>> walls;
        Outcome outcome = Outcome::timeout;
        const render::TrialRecording rec = record_in_memory(headon.scenarios[c], method, seed, walls, outcome);
        char title[160];
        std::snprintf(title, sizeof title, "(%c) %s, obstacle %.1f m/s, trial 0: %s", letter++, method.c_str(), speed,
                      to_string(outcome));
        render::TrajectoryPanel tp = render::trajectory_panel(rec, title, headon.scenarios[c].robot.radius);
        tp.walls = walls;
        trajectories.push_back(std::move(tp));
        motions.push_back(render::motion_panel(rec, title));
      }
    }
  }
  std::vector<std::filesystem::path> written;
  if (trajectories.empty()) return written;
  written.push_back(out_dir / "fig7_headon_trajectories.svg");
  render::write_svg(written.back(), render::trajectory_svg(trajectories, 3));
  written.push_back(out_dir / "fig8_headon_motion.svg");
  render::write_svg(written.back(), render::motion_svg(motions, 3));
  return written;
}

}  // namespace sidestep::bench
