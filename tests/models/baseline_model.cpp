// One bundled model's generated code compiled without its AVX2 clones
// (TRIPODYN_NO_TARGET_CLONES), its namespace renamed tripodyn::baseline so
// that it links beside the normal build: test_target_clones compares the two.
// TRIPODYN_BASELINE_MODEL names the model (a compile definition).

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#define TRIPODYN_STRINGIZE_(x) #x
#define TRIPODYN_STRINGIZE(x) TRIPODYN_STRINGIZE_(x)
#define TRIPODYN_CONCAT_(a, b) a##b
#define TRIPODYN_CONCAT(a, b) TRIPODYN_CONCAT_(a, b)

#define TRIPODYN_NO_TARGET_CLONES
#define models baseline  // the generated files open `namespace tripodyn::models`
#include TRIPODYN_STRINGIZE(TRIPODYN_BASELINE_MODEL.cpp)
#undef models

#include "all_outputs.hpp"

namespace tripodyn::test {
std::vector<double> TRIPODYN_CONCAT(baseline_outputs_, TRIPODYN_BASELINE_MODEL)(const double* q, const double* qd,
                                                                               const double* qdd) {
  return all_outputs<tripodyn::baseline::TRIPODYN_BASELINE_MODEL>(q, qd, qdd);
}
}  // namespace tripodyn::test
