#pragma once
// The text of generator/data/tripodyn_sincos.inc (the vectorised sincos),
// embedded by CMake: the emitter writes it verbatim into every generated
// .cpp, so the generated code needs no library and the tests check the
// same file.

namespace tripodyn::gen {

extern const char* const kSincosKernelSource;

}  // namespace tripodyn::gen
