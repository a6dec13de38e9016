#pragma once
/// @file model_dispatch.hpp
/// Calls a generic lambda with the static type of a compiled-in model, for
/// the analysis commands that run the templated runtime directly:
///     with_model(name, [&]<class M>() { ...; return exit_ok; });
/// Every model of cli_models.hpp is instantiated; a model an analysis does
/// not apply to is rejected at run time with a usage error.

#include <string_view>

#include "cli_common.hpp"
#include "cli_models.hpp"
#include "model_registry.hpp"

namespace tripodyn::cli {

template <class F>
int with_model(std::string_view name, F&& f) {
#define TRIPODYN_CLI_DISPATCH(m) \
  if (name == #m) return f.template operator()<tripodyn::models::m>();
  TRIPODYN_CLI_MODELS(TRIPODYN_CLI_DISPATCH)
#undef TRIPODYN_CLI_DISPATCH
  find_model(name);  // throws the usage error listing the models
  throw UsageError("unknown model");
}

/// Index of coordinate `name` of M, or -1.
template <class M>
int coordinate_index(std::string_view name) {
  for (int i = 0; i < M::nq; ++i)
    if (name == M::coordinate_names[static_cast<std::size_t>(i)]) return i;
  return -1;
}

/// "d, phi1".
template <class M>
std::string coordinate_list() {
  std::string s;
  for (int i = 0; i < M::nq; ++i) s += (i ? ", " : "") + std::string(M::coordinate_names[static_cast<std::size_t>(i)]);
  return s;
}

}  // namespace tripodyn::cli
