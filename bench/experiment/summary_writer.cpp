#include "bench/experiment/summary_writer.hpp"
#include "bench/experiment/method_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "bench/experiment/experiment_grid.hpp"
#include "core/input_error.hpp"
#include "core/output_error.hpp"

namespace sidestep::bench {
namespace {

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// RFC 4180: a field with a comma or a quote is quoted, its quotes doubled (a grid's
/// condition label "speed=0.8,lidar.range_max=3" has commas).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

const ExperimentSpec* find_spec(const std::vector<ExperimentSpec>& specs, const std::string& name) {
  for (const auto& s : specs)
    if (s.name == name) return &s;
  return nullptr;
}

/// The row the paper's figure stands beside: with a sweep of several values the overall
/// row (the paper's 91.12 % pools all speeds), without a sweep the only row; a sweep
/// narrowed to one value (--speeds 0.8) has no comparable row.
bool is_paper_row(const SummaryRow& row, const ExperimentSpec* spec) {
  if (!spec || row.method != spec->paper.method) return false;
  if (!spec->sweeps.empty())
    return row.is_overall() && spec->sweeps.size() == 1 && spec->sweeps.front().values.size() > 1;
  return true;
}

const SummaryRow* overall_row(const std::vector<SummaryRow>& rows, const std::string& experiment,
                              const std::string& method) {
  const SummaryRow* single = nullptr;
  int count = 0;
  for (const auto& r : rows) {
    if (r.experiment != experiment || r.method != method) continue;
    if (r.is_overall()) return &r;
    single = &r;
    ++count;
  }
  return count == 1 ? single : nullptr;
}

/// The axis labels of the grid rows (two or more axes), in order of first appearance: the
/// extra summary.csv columns. Empty when no row is a grid's (so one-axis summaries keep
/// today's columns; their value is condition_value).
std::vector<std::string> grid_axis_labels(const std::vector<SummaryRow>& rows) {
  std::vector<std::string> labels;
  for (const auto& r : rows) {
    if (r.axes.size() < 2) continue;
    for (const auto& a : r.axes)
      if (std::find(labels.begin(), labels.end(), a.label) == labels.end()) labels.push_back(a.label);
  }
  return labels;
}

/// The row's value of axis `label` (a number, a word, or "" when the row has no such axis).
std::string axis_cell(const SummaryRow& r, const std::string& label) {
  for (const auto& a : r.axes)
    if (a.label == label) return a.value.number ? csv_number(*a.value.number) : csv_field(a.value.text);
  return {};
}

std::ofstream open_or_throw(const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw_output_error(path, "--out", "cannot write");
  return out;
}

void write_margin_section(std::ostream& md, const ExperimentSpec& spec, const std::vector<SummaryRow>& rows) {
  const SummaryRow* ours_p = overall_row(rows, spec.name, spec.paper.method);
  const SummaryRow* ours_b = overall_row(rows, spec.name, spec.paper.margin_over);
  md << "\nMargin of `" << spec.paper.method << "` over `" << spec.paper.margin_over
     << "` (the paper's \"" << fixed(100.0 * *spec.paper.margin, 1)
     << " %\" can be read two ways):\n\n"
     << "| reading | paper: " << spec.paper.margin_over << " implied | paper margin | ours: "
     << spec.paper.margin_over << " | ours margin |\n|---|---|---|---|---|\n";
  const double p_paper = spec.paper.success_rate.value_or(NAN);
  const MarginReadings paper = paper_margin_readings(p_paper, *spec.paper.margin);
  const double p = ours_p ? ours_p->success_rate : NAN;
  const double b = ours_b ? ours_b->success_rate : NAN;
  md << "| percentage points (p - b) | " << format_percent(paper.baseline_if_points) << " | "
     << fixed(100.0 * *spec.paper.margin, 1) << " pp | " << format_percent(b) << " | "
     << fixed(100.0 * (p - b), 1) << " pp |\n";
  md << "| relative ((p - b) / b) | " << format_percent(paper.baseline_if_relative) << " | "
     << fixed(100.0 * *spec.paper.margin, 1) << " % | " << format_percent(b) << " | "
     << (b > 0 ? fixed(100.0 * (p - b) / b, 1) + " %" : std::string("n/a")) << " |\n";
}

void write_experiment_section(std::ostream& md, const std::string& name, const ExperimentSpec* spec,
                              const std::vector<SummaryRow>& rows) {
  md << "\n## " << name << "\n\n";
  long have = 0;
  for (const auto& r : rows)
    if (r.experiment == name && !r.is_overall()) have += r.trials;
  if (spec) {
    md << "- scenario: `" << spec->scenario_file.filename().string() << "`; " << spec->trials
       << " trials per method per condition; methods: ";
    for (std::size_t i = 0; i < spec->methods.size(); ++i) md << (i ? ", " : "") << "`" << spec->methods[i] << "`";
    md << "; base seed " << spec->seed << "\n";
    for (const Sweep& axis : spec->sweeps) {
      md << "- sweep: `" << axis.key << "` (" << axis.label << (axis.unit.empty() ? "" : ", " + axis.unit) << ") = ";
      for (std::size_t i = 0; i < axis.values.size(); ++i) md << (i ? ", " : "") << axis.values[i].text;
      md << "\n";
    }
    if (spec->sweeps.size() > 1)
      md << "- grid: " << condition_count(*spec) << " conditions (every combination of the axes), no pooled row\n";
    const long expected = spec->trials * static_cast<long>(spec->methods.size()) *
                          static_cast<long>(condition_count(*spec));
    if (have != expected) md << "- **incomplete: " << have << " of " << expected << " trials**\n";
    md << "- the paper: " << (spec->paper.text.empty() ? std::string("no figure") : spec->paper.text) << "\n";
  }
  md << "\n| method | condition | trials | successes | success rate [95 % Wilson] | collisions | active | passive "
        "| timeouts | mean time to goal [s] | median MOTA | median phantom movers / scan | real-time factor | the paper |\n"
        "|---|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const auto& r : rows) {
    if (r.experiment != name) continue;
    std::string paper = "";
    if (is_paper_row(r, spec))
      paper = spec->paper.success_rate ? format_percent(*spec->paper.success_rate) : "no rate (see above)";
    const std::string cond = r.condition.empty() ? "-" : (r.is_overall() ? "**all**" : r.condition);
    md << "| " << r.method << " | " << cond << " | " << r.trials << " | " << r.successes << " | "
       << format_percent(r.success_rate) << " [" << format_percent(r.wilson.low) << ", "
       << format_percent(r.wilson.high) << "] | " << r.collisions << " | " << r.collisions_active << " | "
       << r.collisions_passive << " | " << r.timeouts << " | " << fixed(r.mean_time_to_goal_s, 2) << " | "
       << fixed(r.median_mota, 2) << " | " << fixed(r.median_phantom_dynamic_per_scan, 2) << " | "
       << fixed(r.real_time_factor, 1) << " | " << paper << " |\n";
  }
  if (spec && spec->paper.margin && spec->sweeps.size() <= 1) write_margin_section(md, *spec, rows);
}

}  // namespace

std::string format_percent(double fraction) {
  if (!std::isfinite(fraction)) return "n/a";
  return fixed(100.0 * fraction, 1) + " %";
}

MarginReadings paper_margin_readings(double proposed_rate, double margin) {
  return {proposed_rate - margin, proposed_rate / (1.0 + margin)};
}

void write_summary_csv(const std::filesystem::path& path, const std::vector<SummaryRow>& rows,
                       const std::vector<ExperimentSpec>& specs) {
  const std::vector<std::string> axis_columns = grid_axis_labels(rows);
  std::ofstream out = open_or_throw(path);
  out << "experiment,method,condition,condition_value,";
  for (const auto& label : axis_columns) out << label << ",";
  out << "trials,successes,success_rate,wilson_low,wilson_high,"
         "collisions,collisions_active,collisions_passive,timeouts,mean_time_to_goal_s,mean_path_length_m,mean_min_clearance_m,mean_abs_jerk,"
         "mean_angular_velocity_variation,mean_time_intimate_s,mean_time_personal_s,mean_perception_us,"
         "mean_planning_us,mean_mota,sim_time_s,wall_time_s,real_time_factor,paper_success_rate,median_mota,median_phantom_dynamic_per_scan\n";
  for (const auto& r : rows) {
    const ExperimentSpec* spec = find_spec(specs, r.experiment);
    const std::string paper = is_paper_row(r, spec) && spec->paper.success_rate
                                  ? csv_number(*spec->paper.success_rate)
                                  : std::string();
    out << csv_field(r.experiment) << "," << csv_field(r.method) << "," << csv_field(r.condition) << ","
        << (r.condition_value ? csv_number(*r.condition_value) : std::string()) << ",";
    for (const auto& label : axis_columns) out << axis_cell(r, label) << ",";
    out << r.trials << ","
        << r.successes << "," << csv_number(r.success_rate) << "," << csv_number(r.wilson.low) << ","
        << csv_number(r.wilson.high) << "," << r.collisions << "," << r.collisions_active << ","
        << r.collisions_passive << "," << r.timeouts << ","
        << csv_number(r.mean_time_to_goal_s) << "," << csv_number(r.mean_path_length_m) << ","
        << csv_number(r.mean_min_clearance_m) << "," << csv_number(r.mean_abs_jerk) << ","
        << csv_number(r.mean_angular_velocity_variation) << "," << csv_number(r.mean_time_intimate_s) << ","
        << csv_number(r.mean_time_personal_s) << "," << csv_number(r.mean_perception_us) << ","
        << csv_number(r.mean_planning_us) << "," << csv_number(r.mean_mota) << "," << csv_number(r.sim_time_s)
        << "," << csv_number(r.wall_time_s) << "," << csv_number(r.real_time_factor) << "," << paper << ","
        << csv_number(r.median_mota) << "," << csv_number(r.median_phantom_dynamic_per_scan) << "\n";
  }
}

void write_summary_md(const std::filesystem::path& path, const std::string& title, const SummaryHeader& header,
                      const std::vector<ExperimentSpec>& specs, const std::vector<SummaryRow>& rows) {
  std::ostringstream md;
  md << "# " << title << "\n\n";
  for (const auto& [k, v] : header) md << "- " << k << ": " << v << "\n";
  write_method_comparison(md, rows, "proposed", "baseline");
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  for (const auto& r : rows)
    if (std::find(names.begin(), names.end(), r.experiment) == names.end()) names.push_back(r.experiment);
  for (const auto& n : names) write_experiment_section(md, n, find_spec(specs, n), rows);
  md << "\nEvery number above was computed from trials.jsonl by `sidestep`; the paper's figures are "
        "quoted from its text (Section IV-A).\n";
  std::ofstream out = open_or_throw(path);
  out << md.str();
}

std::vector<SummaryRow> write_summaries(const std::filesystem::path& dir, const std::string& title,
                                        const SummaryHeader& header, const std::vector<ExperimentSpec>& specs,
                                        const std::vector<TrialRow>& trials) {
  const std::vector<SummaryRow> rows = summarize(trials);
  write_summary_csv(dir / "summary.csv", rows, specs);
  write_summary_md(dir / "summary.md", title, header, specs, rows);
  return rows;
}

}  // namespace sidestep::bench
