#pragma once
/// @file viewer_page.hpp
/// The page of `tripodyn view` for a registered model: the Motion read from a
/// CSV, drawn by the page of tripodyn/viewer/page.hpp (three.js inlined, the
/// poses computed by the model's generated code, the player).

#include <string>

#include "model_registry.hpp"
#include "viewer/motion_csv.hpp"

namespace tripodyn::cli {

/// The page, titled after the model and `source_name`; throws UsageError if three.js is not found (or the model
/// has no frame_transforms), RuntimeFailure for a pose that is not finite (naming the row).
std::string viewer_page(const Model& model, const ParameterValues& params, const Motion& motion,
                        const std::string& source_name);

}  // namespace tripodyn::cli
