// The registry of the compiled-in models: one ModelAdapter per model of
// TRIPODYN_BUILT_MODELS (the X-macro TRIPODYN_CLI_MODELS and the model
// headers come from cli_models.hpp, written by CMake at configure time).

#include "model_registry.hpp"

#include <fmt/format.h>

#include "cli_common.hpp"
#include "cli_models.hpp"
#include "model_adapter.hpp"

namespace tripodyn::cli {

const std::vector<const Model*>& models() {
#define TRIPODYN_CLI_ADAPTER(m) \
  static const ModelAdapter<tripodyn::models::m> adapter_##m;
  TRIPODYN_CLI_MODELS(TRIPODYN_CLI_ADAPTER)
#undef TRIPODYN_CLI_ADAPTER
#define TRIPODYN_CLI_POINTER(m) &adapter_##m,
  static const std::vector<const Model*> all{TRIPODYN_CLI_MODELS(TRIPODYN_CLI_POINTER)};
#undef TRIPODYN_CLI_POINTER
  return all;
}

std::vector<std::string> model_names() {
  std::vector<std::string> v;
  for (const Model* m : models()) v.emplace_back(m->name());
  return v;
}

const Model& find_model(std::string_view n) {
  for (const Model* m : models())
    if (m->name() == n) return *m;
  throw UsageError(fmt::format("unknown model '{}' (compiled-in models: {})", n, join(model_names())));
}

}  // namespace tripodyn::cli
