#pragma once
// The headers the generator writes once per output folder, which the
// models generated there include: tripodyn_sincos.hpp, the vectorised
// sincos that every generated trig() calls, and
// tripodyn_factorization_support.hpp, what every emitted
// mass_matrix_factorize and mass_matrix_solve call (the pivot test, the
// vector of the repeated branches). Their texts are generator/data/*.inc,
// embedded by CMake: the generated code needs no library, the headers are
// the same for every model, and the tests check the same files.

#include <string>
#include <vector>

namespace tripodyn::gen {

/// generator/data/tripodyn_sincos.inc, verbatim.
extern const char* const kSincosKernelSource;
/// generator/data/tripodyn_factorization_support.inc, verbatim.
extern const char* const kFactorizationSupportSource;

/// The file names of the two headers in an output folder.
inline constexpr const char* kSincosKernelHeader = "tripodyn_sincos.hpp";
inline constexpr const char* kFactorizationSupportHeader = "tripodyn_factorization_support.hpp";

/// The text of tripodyn_sincos.hpp: the kernel verbatim, with the includes
/// it needs, in an unnamed namespace of tripodyn::models.
std::string sincos_kernel_header();
/// The text of tripodyn_factorization_support.hpp, likewise.
std::string factorization_support_header();

struct SupportHeader {
  std::string name, text;
};
/// Both headers, as written into (or compared with) an output folder.
std::vector<SupportHeader> support_headers();

}  // namespace tripodyn::gen
