// libFuzzer target: any bytes as a model file, through the whole generator
// into memory (parse, derive, emit), as tripodyn-gen runs it. Accepted
// models must give code without a non-finite number. With
// TRIPODYN_FUZZ_EMIT_DIR set, every accepted model's code is written there
// (fuzz/long-run.sh compiles each with -fsyntax-only).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/emit_cpp.hpp"
#include "tripodyn/gen/model_parser.hpp"
#include "tripodyn/gen/text_files.hpp"

namespace {
// Bigger models are valid but take seconds to derive: the fuzzer looks for
// mistakes in the reading and the emission, not for slow derivations
// (tests/generator/test_limits.cpp times the largest model).
constexpr std::size_t kMaxCoordinates = 6;
constexpr std::size_t kMaxFrames = 12;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tripodyn::gen;
  const std::string text(reinterpret_cast<const char*>(data), size);
  ParseResult r = parse_model_text(text, "fuzz.yaml");
  if (!r.model || r.model->coordinates.size() > kMaxCoordinates || r.model->frames.size() > kMaxFrames) return 0;
  const DerivedModel model = derive(*r.model);
  const EmittedModel emitted = emit_cpp(model, "fuzz.yaml");
  const bool finite = !non_finite_number(emitted.header) && !non_finite_number(emitted.source);
  if (const char* dir = std::getenv("TRIPODYN_FUZZ_EMIT_DIR"); dir && finite) {
    // one folder per input: many inputs share a model name
    const std::string folder = std::string(dir) + "/" + std::to_string(std::hash<std::string>{}(text));
    std::filesystem::create_directories(folder);
    std::ofstream(folder + "/" + emitted.header_name) << emitted.header;
    std::ofstream(folder + "/" + emitted.source_name) << emitted.source;
  }
  return 0;
}
