#pragma once
// The vectorised sincos that every generated trig() calls. Its text is
// generator/data/tripodyn_sincos.inc, embedded by CMake; the generator
// writes it once per output folder, as tripodyn_sincos.hpp, which the
// models generated there include: the generated code needs no library, and
// the tests check the same file.

#include <string>

namespace tripodyn::gen {

/// generator/data/tripodyn_sincos.inc, verbatim.
extern const char* const kSincosKernelSource;

/// The file name of the kernel header in an output folder.
inline constexpr const char* kSincosKernelHeader = "tripodyn_sincos.hpp";

/// The text of tripodyn_sincos.hpp: the kernel verbatim, with the includes
/// it needs, in an unnamed namespace of tripodyn::models.
std::string sincos_kernel_header();

}  // namespace tripodyn::gen
