// Sweeps and grids: axis value lists, the conditions of a grid (labels, order, counts,
// seeds), the flags that add or narrow axes, their errors, and that a grid's trials do not
// depend on --jobs.
#include <catch2/catch.hpp>

#include <fstream>
#include <set>

#include "bench/experiment/experiment_command.hpp"
#include "bench/experiment/experiment_figures.hpp"
#include "bench/experiment/summary_writer.hpp"
#include "core/input_error.hpp"
#include "tests/bench/test_experiment_fakes.hpp"

using namespace sidestep::bench;
using sidestep::testing::fake_grid_spec;
using sidestep::testing::fake_spec;
using sidestep::testing::run_fake;
using sidestep::testing::scratch_dir;
using Catch::Matchers::Contains;

namespace {
const std::vector<std::string> kKnown{"baseline", "direct", "proposed"};

std::vector<std::string> texts(const std::vector<AxisValue>& values) {
  std::vector<std::string> out;
  for (const auto& v : values) out.push_back(v.text);
  return out;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

TEST_CASE("experiment_grid: value lists hold numbers, words and drift-free ranges") {
  CHECK(texts(parse_axis_values("0,0.2", "v")) == std::vector<std::string>{"0", "0.2"});
  const auto words = parse_axis_values("scripted,social_force", "v");
  CHECK(texts(words) == std::vector<std::string>{"scripted", "social_force"});
  CHECK_FALSE(words[0].number);
  // 0 + 3 * 0.1 is 0.30000000000000004 in doubles; each value is A + i * STEP rounded to
  // 1e-9, so the texts (what --set applies, and the labels) are exact.
  const auto range = parse_axis_values("0:0.3:0.1", "v");
  CHECK(texts(range) == std::vector<std::string>{"0", "0.1", "0.2", "0.3"});
  CHECK(*range[3].number == 0.3);
  CHECK(texts(parse_axis_values("on,off", "v")) == std::vector<std::string>{"on", "off"});
  CHECK(texts(parse_axis_values("1e-3", "v")) == std::vector<std::string>{"0.001"});
}

TEST_CASE("experiment_grid: a bad value list names the flag, the key and the text") {
  CHECK_THROWS_WITH(parse_sweep_flag("lidar.range_max="), Contains("--sweep lidar.range_max") && Contains("empty"));
  CHECK_THROWS_WITH(parse_sweep_flag("lidar.range_max=3,,5"), Contains("empty value") && Contains("'3,,5'"));
  CHECK_THROWS_WITH(parse_sweep_flag("lidar.range_max=5:3:1"), Contains("B must be >= A") && Contains("'5:3:1'"));
  CHECK_THROWS_WITH(parse_sweep_flag("lidar.range_max=0:1:0"), Contains("STEP must be > 0"));
  CHECK_THROWS_WITH(parse_sweep_flag("lidar.range_max=3,3"), Contains("duplicate value 3"));
  CHECK_THROWS_WITH(parse_sweep_flag("lidar.range_max=3,nan"), Contains("'nan' is neither"));
  CHECK_THROWS_WITH(parse_sweep_flag("lidar.range_max=3,a b"), Contains("--sweep"));
  CHECK_THROWS_WITH(parse_sweep_flag("lidar.range_max"), Contains("expected KEY=VALUES"));
  CHECK_THROWS_WITH(parse_sweep_flag("=1,2"), Contains("dotted scenario key"));
  CHECK_THROWS_WITH(parse_sweep_flag("lidar..range=1"), Contains("dotted scenario key"));
}

TEST_CASE("experiment_grid: three axes give 8 conditions, first axis outermost, every axis in the label") {
  const ExperimentSpec spec = fake_grid_spec(3);
  // The block's axis first, then the --sweep axes sorted by key: delays.actuation_s,
  // people.0.behaviour (given in the other order).
  REQUIRE(spec.sweeps.size() == 3);
  CHECK(spec.sweeps[1].key == "delays.actuation_s");
  CHECK(spec.sweeps[2].label == "people.0.behaviour");
  const auto conds = conditions_of(spec);
  REQUIRE(conds.size() == 8);  // 2 x 2 x 2
  CHECK(conds[0].label == "speed=0.4,delays.actuation_s=0,people.0.behaviour=scripted");
  CHECK(conds[1].label == "speed=0.4,delays.actuation_s=0,people.0.behaviour=social_force");
  CHECK(conds[2].label == "speed=0.4,delays.actuation_s=0.2,people.0.behaviour=scripted");
  CHECK(conds[7].label == "speed=0.8,delays.actuation_s=0.2,people.0.behaviour=social_force");
  CHECK(conds[5].overrides == std::vector<std::string>{"obstacles.0.speed=0.8", "delays.actuation_s=0",
                                                       "people.0.behaviour=social_force"});
  CHECK_FALSE(conds[5].value);  // condition_value is a one-axis sweep's only
  std::set<std::string> labels;
  for (const auto& c : conds) {
    CHECK(labels.insert(c.label).second);
    CHECK(parse_condition_label(c.label) == c.axes);
  }
  // The flags' order changes neither labels nor seeds.
  ExperimentSpec swapped = fake_spec(3);
  swapped.name = "fakegrid";
  apply_sweep_flags(swapped, std::nullopt, {"delays.actuation_s=0,0.2", "people.0.behaviour=scripted,social_force"});
  for (std::size_t i = 0; i < conds.size(); ++i) CHECK(conditions_of(swapped)[i].label == conds[i].label);
}

TEST_CASE("experiment_grid: a grid plans conditions x methods x trials, seeded by the full label") {
  const ExperimentSpec spec = fake_grid_spec(3);
  const auto plan = plan_trials(spec, {}, Shard{});
  REQUIRE(plan.size() == 48);  // 8 conditions x 2 methods x 3 trials
  std::set<std::uint64_t> seeds;
  for (const auto& job : plan) {
    CHECK(job.identity.seed == derive_trial_seed(7, "fakegrid", job.identity.key.condition,
                                                 static_cast<std::uint64_t>(job.identity.key.trial)));
    CHECK(job.identity.axes.size() == 3);
    seeds.insert(job.identity.seed);
  }
  CHECK(seeds.size() == 24);  // methods share a trial's seed (paired), conditions do not
  // One axis keeps today's label, so the paper's head-on seeds are unchanged.
  const auto one = plan_trials(fake_spec(1), {}, Shard{});
  CHECK(one[0].identity.key.condition == "speed=0.4");
  CHECK(one[0].identity.seed == derive_trial_seed(7, "fake", "speed=0.4", 0));
  CHECK(one[0].identity.condition_value == 0.4);
}

TEST_CASE("experiment_grid: --speeds narrows the speed axis, --sweep of a block key replaces it") {
  ExperimentSpec spec = fake_spec(1);
  apply_sweep_flags(spec, std::string("1.2"), {"lidar.range_max=3,20"});
  REQUIRE(spec.sweeps.size() == 2);
  CHECK(texts(spec.sweeps[0].values) == std::vector<std::string>{"1.2"});
  CHECK(conditions_of(spec)[1].label == "speed=1.2,lidar.range_max=20");
  ExperimentSpec replaced = fake_spec(1);
  apply_sweep_flags(replaced, std::nullopt, {"obstacles.0.speed=0.5:0.7:0.1"});
  REQUIRE(replaced.sweeps.size() == 1);
  CHECK(conditions_of(replaced)[2].label == "speed=0.7");
}

TEST_CASE("experiment_grid: duplicate axes, a swept --set key and a missing speed axis are errors") {
  ExperimentSpec spec = fake_spec(1);
  CHECK_THROWS_WITH(apply_sweep_flags(spec, std::nullopt, {"a.b=1", "a.b=2"}), Contains("duplicate axis 'a.b'"));
  spec = fake_spec(1);
  CHECK_THROWS_WITH(apply_sweep_flags(spec, std::string("0.4"), {"obstacles.0.speed=1"}),
                    Contains("duplicate axis 'obstacles.0.speed'"));
  spec = fake_spec(1);
  spec.overrides = {"lidar.range_max=5"};
  CHECK_THROWS_WITH(apply_sweep_flags(spec, std::nullopt, {"lidar.range_max=3,20"}),
                    Contains("--set") && Contains("also swept"));
  ExperimentSpec none;
  none.name = "z";
  CHECK_THROWS_WITH(apply_sweep_flags(none, std::string("0.4"), {}), Contains("--speeds") && Contains("no sweep"));
  none.sweeps = {Sweep{"a.b", "a.b", "", {1.0}}, Sweep{"c.d", "c.d", "", {1.0}}};
  CHECK_THROWS_WITH(apply_sweep_flags(none, std::string("0.4"), {}), Contains("no axis labelled 'speed'"));
  ExperimentSpec huge = fake_spec(1);
  CHECK_THROWS_WITH(apply_sweep_flags(huge, std::nullopt, {"a.b=1:1000:1", "c.d=1:20:1"}), Contains("conditions"));
}

TEST_CASE("experiment_grid: the block's sweep as a list of axes") {
  const auto spec = parse_experiment_block(YAML::Load("experiment:\n"
                                                      "  sweep:\n"
                                                      "    - {key: obstacles.0.speed, label: speed, unit: m/s, values: [0.4, 0.8]}\n"
                                                      "    - {key: delays.actuation_s, unit: s, values: \"0:0.3:0.1\"}\n"
                                                      "    - {key: people.0.behaviour, values: [scripted, social_force]}\n")["experiment"],
                                           "x.yaml", kKnown);
  REQUIRE(spec.sweeps.size() == 3);
  CHECK(spec.sweeps[1].label == "delays.actuation_s");  // a list axis is labelled by its key
  CHECK(spec.sweeps[1].line == 4);
  CHECK(condition_count(spec) == 16);  // 2 x 4 x 2
  CHECK(conditions_of(spec)[15].label == "speed=0.8,delays.actuation_s=0.3,people.0.behaviour=social_force");
  auto bad = [&](const std::string& axes) {
    return parse_experiment_block(YAML::Load("experiment:\n  sweep:\n" + axes)["experiment"], "x.yaml", kKnown);
  };
  CHECK_THROWS_WITH(bad("    - {key: a.b, values: [1]}\n    - {key: a.b, values: [2]}\n"),
                    Contains("x.yaml:4") && Contains("experiment.sweep.1.key") && Contains("duplicate axis"));
  CHECK_THROWS_WITH(bad("    - {key: a.b, values: [1, \"x y\"]}\n"), Contains("experiment.sweep.0.values.1") && Contains("'x y'"));
  CHECK_THROWS_WITH(bad("    - {key: a.b, values: []}\n"), Contains("must not be empty"));
  CHECK_THROWS_WITH(bad("    []\n"), Contains("at least one axis"));
}

TEST_CASE("experiment_grid: jobs 1 and jobs 2 give the same grid records, carrying every axis") {
  const ExperimentSpec spec = fake_grid_spec(2);  // 32 trials
  RunOptions one, two;
  one.jobs = 1;
  two.jobs = 2;
  const auto d1 = scratch_dir("grid-jobs1"), d2 = scratch_dir("grid-jobs2");
  run_fake(spec, d1, one);
  run_fake(spec, d2, two);
  auto a = read_trials_file(d1 / "trials.jsonl").records, b = read_trials_file(d2 / "trials.jsonl").records;
  std::sort(a.begin(), a.end(), record_order);
  std::sort(b.begin(), b.end(), record_order);
  REQUIRE(a.size() == 32);
  REQUIRE(b.size() == 32);
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(same_deterministic_fields(a[i], b[i]));
    CHECK(a[i].axes == b[i].axes);
  }
  // The axes object: numbers as numbers, words as strings, in axis order.
  const auto j = record_to_json(a[0]);
  CHECK(j["axes"].dump() == R"({"speed":0.4,"delays.actuation_s":0.0,"people.0.behaviour":"scripted"})");
}

TEST_CASE("experiment_grid: a grid's summary has one row per method per condition and its figures") {
  const ExperimentSpec spec = fake_grid_spec(2);
  const auto dir = scratch_dir("grid-summary");
  const RunReport r = run_fake(spec, dir, RunOptions{});
  const auto rows = write_summaries(dir, "t", {}, {spec}, r.records);
  CHECK(rows.size() == 16);  // 8 conditions x 2 methods; a grid has no pooled "all" row
  for (const auto& row : rows) CHECK_FALSE(row.is_overall());
  const std::string csv = read_text(dir / "summary.csv");
  CHECK_THAT(csv, Contains("experiment,method,condition,condition_value,speed,delays.actuation_s,people.0.behaviour,trials,"));
  CHECK_THAT(csv, Contains("fakegrid,baseline,\"speed=0.4,delays.actuation_s=0,people.0.behaviour=scripted\",,0.4,0,scripted,2,"));
  const auto files = write_grid_figures(dir, {spec}, rows);
  // One success-by-axis figure per axis, one heat map per pair of axes: 3 + 3.
  REQUIRE(files.size() == 6);
  CHECK(files[3].filename() == "fakegrid_heatmap_speed_delays.actuation_s.svg");
  const std::string heat = read_text(files[3]);
  long cells = 0;
  for (auto p = heat.find("class=\"cell\""); p != std::string::npos; p = heat.find("class=\"cell\"", p + 1)) ++cells;
  CHECK(cells == 8);  // 2 methods x 2 speeds x 2 delays
  CHECK_THAT(heat, Contains("n=4"));  // each cell pools the 2 behaviours x 2 trials
  const std::string words = read_text(files[2]);  // the word axis: categorical ticks
  CHECK_THAT(words, Contains(">social_force</text>"));
  // A one-axis experiment gets no grid figures.
  CHECK(write_grid_figures(dir, {fake_spec(2)}, rows).empty());
}

TEST_CASE("experiment_grid: real conditions load with every axis applied, bad keys name the flag") {
  ExperimentArgs args;
  args.target = "headon";
  args.speeds = "0.8";
  args.sweeps = {"lidar.range_max=3,20", "robot.max_v=0.5,0.7"};
  const PreparedExperiment p = prepare_experiment(args, kKnown);
  REQUIRE(p.scenarios.size() == 4);
  CHECK(p.scenarios[1].lidar.range_max == 3.0);
  CHECK(p.scenarios[1].robot.max_v == 0.7);
  CHECK(p.scenarios[2].lidar.range_max == 20.0);
  CHECK(p.scenarios[3].obstacles.at(0).route.speed == 0.8);
  args.sweeps = {"lidar.range_maxx=3,20"};
  CHECK_THROWS_WITH(prepare_experiment(args, kKnown), Contains("--sweep lidar.range_maxx") && Contains("'3'"));
  args.sweeps = {"lidar.range_max=3,-1"};
  CHECK_THROWS_WITH(prepare_experiment(args, kKnown), Contains("lidar.range_max") && Contains("'-1'"));
  args.sweeps = {"robot.max_v=fast"};
  CHECK_THROWS_WITH(prepare_experiment(args, kKnown), Contains("robot.max_v") && Contains("'fast'"));
}

TEST_CASE("experiment_grid: an experiment file naming its scenario runs that scene and holds nothing else") {
  const auto dir = scratch_dir("grid-scene");
  std::filesystem::copy_file(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios/headon.yaml", dir / "headon.yaml");
  std::ofstream(dir / "stress.yaml") << "experiment:\n"
                                        "  scenario: headon.yaml\n"
                                        "  trials: 3\n"
                                        "  methods: [direct]\n"
                                        "  sweep:\n"
                                        "    - {key: obstacles.0.speed, label: speed, values: [0.4, 1.2]}\n"
                                        "    - {key: lidar.range_max, values: [3, 5, 20]}\n";
  ExperimentArgs args;
  args.target = (dir / "stress.yaml").string();
  const PreparedExperiment p = prepare_experiment(args, kKnown);
  CHECK(p.spec.name == "stress");
  CHECK(p.spec.scene_file == dir / "headon.yaml");
  REQUIRE(p.scenarios.size() == 6);  // 2 speeds x 3 ranges
  CHECK(p.scenarios[5].obstacles.at(0).route.speed == 1.2);
  CHECK(p.scenarios[5].lidar.range_max == 20.0);
  CHECK(p.scenarios[0].goals.points.at(0).x() == 10.0);  // headon.yaml's goal
  CHECK(plan_trials(p.spec, {}, Shard{}).size() == 18);

  std::ofstream(dir / "mixed.yaml") << "lidar: {range_max: 3}\nexperiment:\n  scenario: headon.yaml\n";
  args.target = (dir / "mixed.yaml").string();
  CHECK_THROWS_WITH(prepare_experiment(args, kKnown), Contains("mixed.yaml:1") && Contains("lidar") &&
                                                          Contains("only the experiment block"));
  std::ofstream(dir / "missing.yaml") << "experiment:\n  scenario: nowhere.yaml\n";
  args.target = (dir / "missing.yaml").string();
  CHECK_THROWS_WITH(prepare_experiment(args, kKnown), Contains("experiment.scenario") && Contains("'nowhere.yaml'"));
}
