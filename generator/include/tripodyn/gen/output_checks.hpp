#pragma once
/// @file output_checks.hpp
/// Checks on the derived dynamics before they are emitted: every function
/// must be finite in double precision at the default parameters (baked
/// values whose products overflow would give code that does not compile,
/// or inf at run time).

#include <string>

#include "tripodyn/gen/derive.hpp"

namespace tripodyn::gen {

/// "" if every output of every function is finite at the default parameters
/// and at least one of two fixed states, else which output is not.
std::string non_finite_output(const DerivedModel& model);

}  // namespace tripodyn::gen
