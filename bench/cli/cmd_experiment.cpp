// `sidestep experiment`, `sidestep merge` and `sidestep reproduce` (issue 5).
#include <fstream>
#include <iostream>
#include <sstream>

#include "bench/cli/commands.hpp"
#include "bench/experiment/experiment_command.hpp"
#include "bench/experiment/experiment_merge.hpp"
#include "bench/experiment/experiment_reproduce.hpp"
#include "bench/experiment/progress.hpp"
#include "bench/trial/stack.hpp"
#include "core/input_error.hpp"

namespace sidestep::cli {
namespace {

namespace fs = std::filesystem;

/// The process's own command line (from /proc/self/cmdline), for the summaries' "command".
std::string own_command_line(const std::string& fallback) {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (raw.empty()) return fallback;
  std::string out, arg;
  auto flush = [&] {
    if (!out.empty()) out += ' ';
    out += arg.find_first_of(" \t\"'") == std::string::npos ? arg : "'" + arg + "'";
    arg.clear();
  };
  for (const char c : raw) {
    if (c == '\0') flush();
    else arg += c;
  }
  if (!arg.empty()) flush();
  const auto slash = out.find(' ');
  const std::string argv0 = out.substr(0, slash);
  const std::string rest = slash == std::string::npos ? std::string() : out.substr(slash);
  return fs::path(argv0).filename().string() + rest;
}

/// --jobs given explicitly must be >= 1 (absent means all cores).
void require_positive_jobs(const CLI::Option& option, int jobs) {
  if (option.count() > 0 && jobs < 1)
    throw InputError(describe_input_error("<command line>", 0, "--jobs", "must be >= 1 (leave it out for all cores)",
                                          std::to_string(jobs)));
}

void print_file(const fs::path& path) {
  std::ifstream in(path);
  std::cout << in.rdbuf();
}

struct ExperimentFlags {
  bench::ExperimentArgs args;
  long trials = 0;
  std::string speeds, methods, out, junit;
  std::uint64_t seed = 0;
  double require_success = 0.0;
};

void register_experiment(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<ExperimentFlags>();
  CLI::App* cmd = app.add_subcommand("experiment", "run an experiment's trials in parallel: trials.jsonl, summary.csv, summary.md");
  cmd->add_option("target", flags->args.target, "NAME (scenarios/NAME.yaml) or a scenario FILE")->required();
  auto* trials = cmd->add_option("--trials", flags->trials, "trials per method per condition (default: the experiment block's)");
  auto* speeds = cmd->add_option("--speeds", flags->speeds, "values of the block's speed axis: LIST (0.4,0.8) or A:B:STEP (0.4:1.2:0.1)");
  cmd->add_option("--sweep", flags->args.sweeps,
                  "sweep KEY=VALUES (0,0.2 | A:B:STEP | on,off) over any --set key; repeat for a grid")
      ->allow_extra_args(false);  // one KEY=VALUES per flag: never swallows the NAME after it
  auto* methods = cmd->add_option("--methods", flags->methods, "comma-separated stacks (proposed,baseline,direct)");
  auto* jobs = cmd->add_option("--jobs", flags->args.jobs, "worker threads (default: all cores)");
  auto* seed = cmd->add_option("--seed", flags->seed, "base seed of the per-trial seeds (default: the block's, 1)");
  cmd->add_option("--out", flags->out, "output directory (default: out/NAME, out/NAME-shard-K-of-N)");
  cmd->add_option("--shard", flags->args.shard, "run only shard K of N (1-based), e.g. 2/4");
  cmd->add_flag("--resume", flags->args.resume, "keep DIR/trials.jsonl and run only the missing trials");
  auto* gate = cmd->add_option("--require-success", flags->require_success, "exit 3 when any condition's success rate is below RATE (0..1)");
  cmd->add_option("--junit", flags->junit, "write JUnit XML, one testcase per trial");
  cmd->add_option("--set", flags->args.sets, "scenario override KEY=VALUE for every condition (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--stop-after", flags->args.stop_after, "start at most K new trials, then stop (kill drill)")->group("");
  cmd->callback([flags, trials, speeds, methods, seed, gate, jobs, &exit_code] {
    bench::ExperimentArgs args = flags->args;
    require_positive_jobs(*jobs, args.jobs);
    if (trials->count()) args.trials = flags->trials;
    if (speeds->count()) args.speeds = flags->speeds;
    if (methods->count()) args.methods = flags->methods;
    if (seed->count()) args.seed = flags->seed;
    if (gate->count()) args.require_success = flags->require_success;
    args.out = flags->out;
    args.junit = flags->junit;
    const bench::StackRegistry registry = bench::builtin_stacks();
    const bench::PreparedExperiment prepared = bench::prepare_experiment(args, registry.names());
    bench::StreamProgress progress = bench::StreamProgress::for_stderr();
    const auto outcome = bench::run_prepared_experiment(prepared, args, own_command_line("sidestep experiment"), {}, &progress);
    print_file(prepared.out_dir / "summary.md");
    std::cerr << "sidestep: wrote " << (prepared.out_dir / "trials.jsonl").string() << " ("
              << outcome.report.records.size() << " records), summary.csv, summary.md"
              << (args.junit.empty() ? "" : ", " + args.junit.string()) << "\n";
    if (!outcome.below_gate.empty()) {
      for (const auto& line : outcome.below_gate) std::cerr << "sidestep: --require-success failed: " << line << "\n";
      exit_code = 3;
    }
  });
}

void register_merge(CLI::App& app, int&) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("merge", "merge experiment output directories (shards) and rewrite the summaries");
  cmd->add_option("dirs", *dirs, "output directories with trials.jsonl")->required();
  cmd->add_option("--out", *out, "merged output directory")->required();
  cmd->callback([dirs, out] {
    std::vector<fs::path> inputs(dirs->begin(), dirs->end());
    const bench::MergeResult merged = bench::merge_outputs(inputs);
    bench::write_merged(merged, *out, own_command_line("sidestep merge"));
    print_file(fs::path(*out) / "summary.md");
    std::cerr << "sidestep: merged " << merged.records.size() << " records (" << merged.duplicates
              << " identical duplicates dropped" << (merged.partial_lines ? ", partial last lines dropped" : "")
              << ") into " << *out << "\n";
  });
}

void register_reproduce(CLI::App& app, int&) {
  auto args = std::make_shared<bench::ReproduceArgs>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "run the paper's four simulation studies (3,800 trials; --quick: 380) and write summary.md");
  cmd->add_flag("--quick", args->quick, "10 % of the trials: 5+5+5+5 + 9 speeds x 20 x 2 methods = 380");
  cmd->add_flag("--extended", args->extended,
                "also the baseline on every paper study, and the extended studies (issues 11-12; 50 trials per cell)");
  auto* jobs = cmd->add_option("--jobs", args->jobs, "worker threads (default: all cores)");
  cmd->add_option("--out", *out, "output directory (default: results/, or out/quick with --quick)");
  cmd->add_flag("--resume", args->resume, "continue each study's trials.jsonl");
  cmd->callback([args, out, jobs] {
    require_positive_jobs(*jobs, args->jobs);
    bench::ReproduceArgs a = *args;
    a.out = *out;
    const fs::path dir = !a.out.empty() ? a.out : (a.quick ? fs::path("out/quick") : fs::path("results"));
    a.out = dir;
    bench::run_reproduce(a, own_command_line("sidestep reproduce"), bench::builtin_stacks().names());
    print_file(dir / "summary.md");
    std::cerr << "sidestep: wrote " << (dir / "summary.md").string() << "\n";
  });
}

}  // namespace

void register_experiment_commands(CLI::App& app, int& exit_code) {
  register_experiment(app, exit_code);
  register_merge(app, exit_code);
  register_reproduce(app, exit_code);
}

}  // namespace sidestep::cli
