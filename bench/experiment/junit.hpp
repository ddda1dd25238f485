#pragma once
/// JUnit XML for CI dashboards: one <testsuite> per experiment x method x condition, one
/// <testcase> per trial, a <failure> for a collision or a timeout (type = the outcome).
#include <filesystem>
#include <string>
#include <vector>

#include "bench/experiment/experiment_record.hpp"

namespace sidestep::bench {

/// The XML document for `records` (any order; written in record_order).
std::string junit_xml(std::vector<TrialRecord> records);

/// Writes junit_xml to `path` (parent directories created). Throws InputError if it cannot.
void write_junit(const std::filesystem::path& path, const std::vector<TrialRecord>& records);

}  // namespace sidestep::bench
