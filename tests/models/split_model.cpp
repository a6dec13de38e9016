// One bundled model generated with every function of more than 40
// statements split into parts (tripodyn-gen --split-above 40, CMake rule in
// this folder), its namespace renamed tripodyn::split so that it links beside
// the bundled build: test_split_functions compares the two.
// TRIPODYN_SPLIT_MODEL names the model (a compile definition).

#include <vector>

#define TRIPODYN_STRINGIZE_(x) #x
#define TRIPODYN_STRINGIZE(x) TRIPODYN_STRINGIZE_(x)
#define TRIPODYN_CONCAT_(a, b) a##b
#define TRIPODYN_CONCAT(a, b) TRIPODYN_CONCAT_(a, b)

#define models split  // the generated files open `namespace tripodyn::models`
#include TRIPODYN_STRINGIZE(TRIPODYN_SPLIT_MODEL.cpp)
#undef models

#include "all_outputs.hpp"

namespace tripodyn::test {
std::vector<double> TRIPODYN_CONCAT(split_outputs_, TRIPODYN_SPLIT_MODEL)(const double* q, const double* qd, const double* qdd) {
  return all_outputs<tripodyn::split::TRIPODYN_SPLIT_MODEL>(q, qd, qdd);
}
}  // namespace tripodyn::test
