// libFuzzer target: any bytes as a URDF file, through the importer
// (tripodyn-gen --from-urdf without the file). The contract
// (docs/model-format.md, "From and to URDF"): a model file that the model
// reader accepts, or errors that are each one line with a place in the file;
// never a crash, a hang or a leak.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "tripodyn/gen/model_parser.hpp"
#include "tripodyn/gen/urdf_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool floating : {false, true}) {
    tripodyn::gen::UrdfImportOptions options;
    options.floating_base = floating;
    const tripodyn::gen::UrdfImportResult r = tripodyn::gen::import_urdf_text(text, options, "fuzz.urdf");
    if (r.yaml.has_value() == !r.diagnostics.empty()) std::abort();  // exactly one of the two
    for (const auto* list : {&r.diagnostics, &r.warnings})
      for (const auto& d : *list) {
        const std::string line = d.format();
        if (line.find('\n') != std::string::npos || line.find('\r') != std::string::npos) std::abort();
        if (d.line < 1 || d.column < 1) std::abort();
      }
    if (r.yaml && !tripodyn::gen::parse_model_text(*r.yaml, "fuzz.yaml").model) std::abort();
  }
  return 0;
}
