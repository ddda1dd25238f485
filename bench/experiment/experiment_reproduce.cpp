#include "bench/experiment/experiment_reproduce.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <thread>

#include "bench/experiment/experiment_record.hpp"
#include "bench/experiment/paper_figures.hpp"
#include "bench/experiment/progress.hpp"
#include "bench/render/figures.hpp"
#include "bench/experiment/summary_writer.hpp"
#include "core/input_error.hpp"

namespace sidestep::bench {
namespace fs = std::filesystem;

std::vector<std::string> reproduce_studies() { return {"zshape3", "zshape6", "forest", "person", "headon"}; }

std::vector<ExtendedStudy> extended_studies() {
  return {
      {"headon_stress", "issue 11: head-on speed x actuation delay x lidar range, both stacks"},
      {"headon_stress_predict", "issue 12: the stress grid's delayed cells with latency compensation (predict), both stacks"},
      {"headon_compute", "issue 11: head-on speed x compute time as latency (delays.compute_scale), both stacks"},
      {"crossing", "issue 12: a walker crossing at 90 degrees, 0.4-1.4 m/s"},
      {"overtaking", "issue 12: overtaking a slower walker in a 2.5 m corridor"},
      {"doorway", "issue 12: a walker coming through a 0.9 m doorway toward the robot"},
      {"crowd", "issue 12: 7 scripted walkers crossing, oncoming, ahead, pacing and standing"},
      {"crowd_social", "issue 12: the same crowd, reacting (social force)"},
      {"stopgo", "issue 12: a head-on walker who stops and goes"},
      {"headon_range3", "issue 12: head-on with the lidar limited to 3 m"},
      {"headon_delay", "issue 12: head-on with 0.2 s actuation delay"},
  };
}

long quick_trials(long full_trials) { return std::max(1L, std::lround(static_cast<double>(full_trials) / 10.0)); }

namespace {

std::string first_line_of_command(const std::string& command) {
  std::FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {};
  char buf[256];
  std::string out;
  if (std::fgets(buf, sizeof buf, pipe)) out = buf;
  const int status = pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return status == 0 ? out : std::string();
}

}  // namespace

std::string machine_description() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(line.find_first_not_of(" \t", colon + 1));
      break;
    }
  }
  return std::to_string(std::max(1u, std::thread::hardware_concurrency())) + " cores (nproc), " + model;
}

std::string git_revision() {
  const std::string dir = SIDESTEP_SOURCE_DIR;
  const std::string rev = first_line_of_command("git -C '" + dir + "' rev-parse --short HEAD 2>/dev/null");
  if (rev.empty()) return "unknown (not a git checkout)";
  const std::string dirty = first_line_of_command("git -C '" + dir + "' status --porcelain --untracked-files=no 2>/dev/null");
  return dirty.empty() ? rev : rev + " (with uncommitted changes)";
}

void write_reproduce_plots(const fs::path& out_dir, const std::vector<SummaryRow>& rows) {
  // One figure per swept experiment: success rate against the swept value per method.
  std::map<std::string, render::SuccessRateFigure> figures;
  for (const SummaryRow& r : rows) {
    if (r.is_overall() || !r.condition_value) continue;
    render::SuccessRateFigure& fig = figures[r.experiment];
    auto series = std::find_if(fig.series.begin(), fig.series.end(),
                               [&](const render::SpeedSeries& s) { return s.method == r.method; });
    if (series == fig.series.end()) {
      fig.series.push_back(render::SpeedSeries{r.method, {}});
      series = fig.series.end() - 1;
    }
    series->points.push_back(render::SpeedPoint{*r.condition_value, r.successes, r.trials, r.wilson.low, r.wilson.high});
  }
  for (auto& [name, fig] : figures) {
    fig.title = name + ": success rate against obstacle speed (95 % Wilson intervals)";
    for (auto& s : fig.series)
      std::sort(s.points.begin(), s.points.end(),
                [](const render::SpeedPoint& a, const render::SpeedPoint& b) { return a.speed < b.speed; });
    render::write_svg(out_dir / (name + "_success_rate.svg"), render::success_rate_svg(fig));
  }
}

std::vector<SummaryRow> run_reproduce(const ReproduceArgs& args, const std::string& command_line,
                                      const std::vector<std::string>& known_methods, const TrialFunction& trial) {
  if (args.jobs < 0) throw InputError(describe_input_error("<command line>", 0, "--jobs", "must be >= 1", std::to_string(args.jobs)));
  const fs::path out = !args.out.empty() ? args.out : (args.quick ? fs::path("out/quick") : fs::path("results"));
  const auto started = std::chrono::steady_clock::now();
  std::vector<ExperimentSpec> specs;
  std::optional<PreparedExperiment> headon;  // for Figs. 7-8
  std::vector<TrialRow> records;
  long planned = 0;
  std::vector<std::string> studies = reproduce_studies();
  if (args.extended)
    for (const ExtendedStudy& e : extended_studies()) studies.push_back(e.scenario);
  for (const std::string& study : studies) {
    ExperimentArgs ea;
    ea.target = study;
    ea.jobs = args.jobs;
    ea.resume = args.resume;
    ea.out = out / study;
    PreparedExperiment prepared = prepare_experiment(ea, known_methods);
    std::vector<std::string>& methods = prepared.spec.methods;
    if (args.extended && std::find(methods.begin(), methods.end(), "baseline") == methods.end())
      methods.push_back("baseline");  // every study compares the stacks (the trials are paired by seed)
    if (args.quick) {
      prepared.spec.trials = quick_trials(prepared.spec.trials);
      ea.trials = prepared.spec.trials;
    }
    StreamProgress progress = StreamProgress::for_stderr();
    const ExperimentOutcome outcome =
        run_prepared_experiment(prepared, ea, command_line + "  [study " + study + "]", trial, &progress);
    planned += outcome.report.planned;
    specs.push_back(prepared.spec);
    if (study == "headon") headon = prepared;
    records.insert(records.end(), outcome.report.records.begin(), outcome.report.records.end());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  double sim_total = 0.0, trial_wall = 0.0;
  for (const auto& r : records) {
    if (std::isfinite(r.sim_time_s)) sim_total += r.sim_time_s;
    if (std::isfinite(r.wall_time_s)) trial_wall += r.wall_time_s;
  }
  char rtf[96];
  std::snprintf(rtf, sizeof rtf, "%.0f s simulated in %.0f s of trial wall time (real-time factor %.1f per core)",
                sim_total, trial_wall, trial_wall > 0 ? sim_total / trial_wall : 0.0);
  const SummaryHeader header{
      {"command", "`" + command_line + "`"},
      {"git revision", git_revision()},
      {"wall time", format_duration(wall) + (args.resume ? " (this invocation; resumed trials not counted)" : "")},
      {"machine", machine_description()},
      {"trials", std::to_string(records.size()) + " of " + std::to_string(planned) +
                     (args.quick ? " (--quick: 10 % of the paper's 3,800)" : " (the paper's sizes)") +
                     (args.extended ? " + the extended studies (--extended)" : "")},
      {"simulated", rtf},
  };
  const std::vector<SummaryRow> rows =
      write_summaries(out, std::string("sidestep reproduce") + (args.quick ? " --quick" : "") +
                               (args.extended ? " --extended" : ""), header, specs, records);
  write_reproduce_plots(out, rows);
  if (headon) write_paper_trial_figures(out, *headon);
  return rows;
}

}  // namespace sidestep::bench
