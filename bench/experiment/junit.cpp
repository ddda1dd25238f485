#include "bench/experiment/junit.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "core/output_error.hpp"
#include "core/xml_escape.hpp"

namespace sidestep::bench {
namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s > 0 ? s : 0.0);
  return buf;
}

std::string suite_name(const TrialRow& r) {
  std::string s = r.group->experiment + "." + r.group->method;
  if (!r.group->condition.empty()) s += "." + r.group->condition;
  return s;
}

void write_case(std::ostream& xml, const TrialRow& t) {
  xml << "    <testcase classname=\"" << xml_escape(suite_name(t)) << "\" name=\"trial " << t.trial
      << " (seed " << t.seed << ")\" time=\"" << seconds(t.wall_time_s) << "\"";
  if (t.outcome == Outcome::success) {
    xml << "/>\n";
    return;
  }
  char detail[160];
  std::snprintf(detail, sizeof detail, "%s after %.2f s of sim time, min clearance %.3f m; re-run with seed %llu",
                to_string(t.outcome), t.sim_time_s, t.min_clearance_m,
                static_cast<unsigned long long>(t.seed));
  xml << ">\n      <failure type=\"" << to_string(t.outcome) << "\" message=\"" << xml_escape(detail)
      << "\"/>\n    </testcase>\n";
}

}  // namespace

void write_junit_xml(std::ostream& xml, const std::vector<TrialRow>& trials) {
  std::vector<const TrialRow*> rows;
  rows.reserve(trials.size());
  for (const TrialRow& t : trials) rows.push_back(&t);
  std::sort(rows.begin(), rows.end(), [](const TrialRow* a, const TrialRow* b) { return row_order(*a, *b); });
  long failures_total = 0;
  double time_total = 0;
  for (const TrialRow* r : rows) {
    failures_total += r->outcome != Outcome::success;
    time_total += r->wall_time_s > 0 ? r->wall_time_s : 0.0;
  }
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"sidestep\" tests=\""
      << rows.size() << "\" failures=\"" << failures_total << "\" time=\"" << seconds(time_total) << "\">\n";
  for (std::size_t i = 0; i < rows.size();) {
    const std::string suite = suite_name(*rows[i]);
    std::size_t j = i;
    long failures = 0;
    double time = 0;
    for (; j < rows.size() && suite_name(*rows[j]) == suite; ++j) {
      failures += rows[j]->outcome != Outcome::success;
      time += rows[j]->wall_time_s > 0 ? rows[j]->wall_time_s : 0.0;
    }
    xml << "  <testsuite name=\"" << xml_escape(suite) << "\" tests=\"" << (j - i)
        << "\" failures=\"" << failures << "\" errors=\"0\" time=\"" << seconds(time) << "\">\n";
    for (std::size_t k = i; k < j; ++k) write_case(xml, *rows[k]);
    xml << "  </testsuite>\n";
    i = j;
  }
  xml << "</testsuites>\n";
}

std::string junit_xml(const std::vector<TrialRow>& trials) {
  std::ostringstream xml;
  write_junit_xml(xml, trials);
  return xml.str();
}

void write_junit(const std::filesystem::path& path, const std::vector<TrialRow>& trials) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  write_junit_xml(out, trials);
  if (!out) throw_output_error(path, "--junit", "cannot write");
}

}  // namespace sidestep::bench
