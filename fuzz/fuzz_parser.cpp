// libFuzzer target: any bytes as a model file, through the parser only.
// The contract (docs/model-format.md): a model, or diagnostics that are
// each one line with a place in the file; never a crash, a hang or a leak.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "tripodyn/gen/model_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const tripodyn::gen::ParseResult r = tripodyn::gen::parse_model_text(text, "fuzz.yaml");
  if (r.model.has_value() == !r.diagnostics.empty()) std::abort();  // exactly one of the two
  for (const auto& d : r.diagnostics) {
    const std::string line = d.format();
    if (line.find('\n') != std::string::npos || line.find('\r') != std::string::npos) std::abort();
    if (d.line < 1 || d.column < 1) std::abort();
  }
  return 0;
}
