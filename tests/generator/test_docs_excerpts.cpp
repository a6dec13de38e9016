// docs/generated-code.md cannot drift from the generator: every code block
// marked `<!-- verbatim: generated/FILE -->` must appear in FILE, line for
// line and in order (a line `// ...` stands for lines left out).
//
// Run from the repository root (ctest does).

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "process_helpers.hpp"

namespace test_docs_excerpts {

using tripodyn::test::lines_of;
using tripodyn::test::slurp;

namespace {

bool is_elision(const std::string& line) { return line.find_first_not_of(' ') != std::string::npos && line.substr(line.find_first_not_of(' ')) == "// ..."; }

}  // namespace

TEST_CASE("the code blocks of docs/generated-code.md are verbatim excerpts of generated/", "[docs]") {
  const auto doc = lines_of(slurp("docs/generated-code.md"));
  REQUIRE(!doc.empty());
  const std::string marker = "<!-- verbatim: ";
  int blocks = 0;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    if (doc[i].rfind(marker, 0) != 0) continue;
    const std::string file = doc[i].substr(marker.size(), doc[i].find(" -->") - marker.size());
    const auto source = lines_of(slurp(file));
    INFO(file);
    REQUIRE(!source.empty());
    REQUIRE(i + 1 < doc.size());
    REQUIRE(doc[i + 1] == "```cpp");
    std::size_t at = 0;  // next line of the source to look from
    for (std::size_t j = i + 2; j < doc.size() && doc[j] != "```"; ++j) {
      if (is_elision(doc[j]) || doc[j].empty()) continue;
      INFO("docs/generated-code.md line " << j + 1 << ": " << doc[j]);
      std::size_t k = at;
      while (k < source.size() && source[k] != doc[j]) ++k;
      CHECK(k < source.size());
      if (k < source.size()) at = k + 1;
    }
    ++blocks;
  }
  CHECK(blocks >= 5);
}

}  // namespace test_docs_excerpts
