#pragma once
/// JUnit XML for CI dashboards: one <testsuite> per experiment x method x condition, one
/// <testcase> per trial, a <failure> for a collision or a timeout (type = the outcome).
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "bench/experiment/trial_rows.hpp"

namespace sidestep::bench {

/// Writes the XML document for `trials` (any order; written in record_order) to `xml`.
void write_junit_xml(std::ostream& xml, const std::vector<TrialRow>& trials);
/// The same document as a string.
std::string junit_xml(const std::vector<TrialRow>& trials);

/// Streams the document to `path` (parent directories created). Throws InputError if it cannot.
void write_junit(const std::filesystem::path& path, const std::vector<TrialRow>& trials);

}  // namespace sidestep::bench
