// The page of `tripodyn view`: the registered model's scene along the CSV's rows, the library's page.

#include "viewer/viewer_page.hpp"

#include <fmt/format.h>

#include <limits>

#include "cli_common.hpp"
#include "tripodyn/viewer/page.hpp"

namespace tripodyn::cli {

std::string viewer_page(const Model& model, const ParameterValues& params, const Motion& motion,
                        const std::string& source_name) {
  try {
    // the motion is already thinned (thin_motion, --max-rows)
    viewer::Scene scene =
        model.viewer_scene(params, motion.t, motion.q, motion.forces, std::numeric_limits<std::size_t>::max());
    scene.held_at_posture = motion.missing;
    return viewer::page_html(scene, fmt::format("tripodyn view: {} along {}", model.name(), source_name));
  } catch (const viewer::ThreeJsMissing& e) {
    throw UsageError(e.what());
  } catch (const viewer::ViewerError& e) {
    throw RuntimeFailure(e.what());
  }
}

}  // namespace tripodyn::cli
