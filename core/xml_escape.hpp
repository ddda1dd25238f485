#pragma once
/// The one XML text escaper, for the SVG figures and the JUnit report.
#include <string>

namespace sidestep {

/// `text` with &, <, >, " and ' as XML entities and the control characters XML 1.0 forbids
/// (all below 0x20 but tab and newline) dropped.
std::string xml_escape(const std::string& text);

}  // namespace sidestep
