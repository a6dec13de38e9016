// The header's frame list: names and parents of the poses frame_transforms writes.

#include "tripodyn/gen/frame_poses.hpp"

#include <algorithm>

#include "emit_plan.hpp"

namespace tripodyn::gen {

namespace {

using detail::joined;
using detail::quoted_list;

// Index of the frame called `name` in spec.frames, "-1" for the world.
std::string frame_index(const ModelSpec& spec, const std::string& name) {
  const auto f = std::find_if(spec.frames.begin(), spec.frames.end(), [&](const Frame& g) { return g.name == name; });
  return f == spec.frames.end() ? "-1" : std::to_string(f - spec.frames.begin());
}

}  // namespace

void emit_frame_names(std::ostream& h, const ModelSpec& spec) {
  std::vector<std::string> names, parents, contact_frames;
  for (const auto& f : spec.frames) {
    parents.push_back(frame_index(spec, f.parent));
    names.push_back(f.name);
  }
  for (const auto& c : spec.contacts) contact_frames.push_back(frame_index(spec, c.frame));
  h << "  /// The model file's frames, in its order; frame_transforms writes frame f's world pose\n"
    << "  /// at T[12 f], 3 x 4 column-major (rotation columns, then origin). frame_parents: -1 the world.\n";
  h << "  static constexpr int n_frames = " << spec.frames.size() << ";\n";
  h << "  static constexpr std::array<const char*, n_frames> frame_names{" << quoted_list(names) << "};\n";
  h << "  static constexpr std::array<int, n_frames> frame_parents{" << joined(parents, ", ") << "};\n";
  h << "  /// contact_frames[c]: the frame contact c is fixed in (an index into frame_names, -1 the world).\n";
  h << "  static constexpr std::array<int, n_contacts> contact_frames{" << joined(contact_frames, ", ") << "};\n";
}

}  // namespace tripodyn::gen
