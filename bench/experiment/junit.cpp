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

std::string suite_name(const TrialRecord& r) {
  std::string s = r.key.experiment + "." + r.key.method;
  if (!r.key.condition.empty()) s += "." + r.key.condition;
  return s;
}

void write_case(std::ostream& xml, const TrialRecord& r) {
  const TrialResult& t = r.result;
  xml << "    <testcase classname=\"" << xml_escape(suite_name(r)) << "\" name=\"trial " << r.key.trial
      << " (seed " << r.seed << ")\" time=\"" << seconds(t.wall_time_s) << "\"";
  if (t.outcome == Outcome::success) {
    xml << "/>\n";
    return;
  }
  char detail[160];
  std::snprintf(detail, sizeof detail, "%s after %.2f s of sim time, min clearance %.3f m; re-run with seed %llu",
                to_string(t.outcome), t.sim_time_s, t.min_clearance_m,
                static_cast<unsigned long long>(r.seed));
  xml << ">\n      <failure type=\"" << to_string(t.outcome) << "\" message=\"" << xml_escape(detail)
      << "\"/>\n    </testcase>\n";
}

}  // namespace

std::string junit_xml(std::vector<TrialRecord> records) {
  std::sort(records.begin(), records.end(), record_order);
  long failures_total = 0;
  double time_total = 0;
  for (const auto& r : records) {
    failures_total += r.result.outcome != Outcome::success;
    time_total += r.result.wall_time_s > 0 ? r.result.wall_time_s : 0.0;
  }
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"sidestep\" tests=\""
      << records.size() << "\" failures=\"" << failures_total << "\" time=\"" << seconds(time_total) << "\">\n";
  for (std::size_t i = 0; i < records.size();) {
    std::size_t j = i;
    long failures = 0;
    double time = 0;
    while (j < records.size() && suite_name(records[j]) == suite_name(records[i])) {
      failures += records[j].result.outcome != Outcome::success;
      time += records[j].result.wall_time_s > 0 ? records[j].result.wall_time_s : 0.0;
      ++j;
    }
    xml << "  <testsuite name=\"" << xml_escape(suite_name(records[i])) << "\" tests=\"" << (j - i)
        << "\" failures=\"" << failures << "\" errors=\"0\" time=\"" << seconds(time) << "\">\n";
    for (std::size_t k = i; k < j; ++k) write_case(xml, records[k]);
    xml << "  </testsuite>\n";
    i = j;
  }
  xml << "</testsuites>\n";
  return xml.str();
}

void write_junit(const std::filesystem::path& path, const std::vector<TrialRecord>& records) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << junit_xml(records);
  if (!out) throw_output_error(path, "--junit", "cannot write");
}

}  // namespace sidestep::bench
