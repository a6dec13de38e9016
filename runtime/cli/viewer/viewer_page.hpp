#pragma once
/// @file viewer_page.hpp
/// The self-contained HTML page of `tripodyn view`: three.js and its
/// OrbitControls inlined (Debian's libjs-three, MIT licence), the frame
/// poses and foot positions of every row of a Motion as JSON, and the
/// player (viewer_page.js): links, joints, feet, ground, support polygon,
/// play/pause, time slider, speed, mouse orbit, and window.tripodynViewer
/// for tests.

#include <string>

#include "model_registry.hpp"
#include "viewer/motion_csv.hpp"

namespace tripodyn::cli {

/// Folder of three.min.js and examples/js/controls/OrbitControls.js: the
/// environment's TRIPODYN_THREE_JS_DIR, else the one found at build time.
std::string three_js_dir();

/// The page; throws UsageError if three.js is not found, RuntimeFailure for a
/// pose that is not finite (naming the row).
std::string viewer_page(const Model& model, const ParameterValues& params, const Motion& motion,
                        const std::string& source_name);

}  // namespace tripodyn::cli
