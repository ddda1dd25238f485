#include <catch2/catch.hpp>

#include <string>

#include "core/xml_escape.hpp"

TEST_CASE("xml_escape: the five entities, tab and newline kept, other control characters dropped") {
  CHECK(sidestep::xml_escape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  CHECK(sidestep::xml_escape(std::string("x\ty\nz\x01\x1f!")) == "x\ty\nz!");  // 0x01, 0x1f dropped
  CHECK(sidestep::xml_escape("") == "");
}
