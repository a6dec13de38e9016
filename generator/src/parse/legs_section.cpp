// The model file's `legs`: which contact is the foot of which leg, and the
// frame the leg is mounted on. The analyses address legs by index through
// the generated header's `legs` (their coordinates, their mount angle), so
// nothing about a model is copied by hand into the runtime.

#include <algorithm>
#include <map>
#include <set>

#include "model_reader.hpp"

namespace tripodyn::gen::detail {

void ModelReader::read_legs(const YAML::Node& n) {
  if (!n) return;
  if (!expect_seq(n, "legs")) return;
  if (!within_limit(n, "legs", kMaxContacts)) return;
  std::map<std::string, SourceLocation> names;
  for (const auto& item : n) {
    if (!expect_map(item, "a leg")) continue;
    check_keys(item, {"name", "contact", "mount", "doc"}, "leg");
    auto name = name_field(item, "name", "leg");
    if (!name) continue;
    if (const auto first = names.find(*name); first != names.end()) {
      error(item["name"], "leg '" + *name + "' is defined twice (first at line " + std::to_string(first->second.line) + ")");
      continue;
    }
    names[*name] = at(item["name"]);
    text_field(item["doc"], "leg '" + *name + "' doc");
    Leg leg;
    leg.name = *name;
    leg.where = at(item["name"]);
    auto contact = name_field(item, "contact", "leg '" + leg.name + "'");
    auto mount = name_field(item, "mount", "leg '" + leg.name + "'");
    if (!contact || !mount) continue;
    leg.contact = *contact;
    leg.contact_where = at(item["contact"]);
    leg.mount = *mount;
    leg.mount_where = at(item["mount"]);
    spec_.legs.push_back(leg);
  }
}

namespace {

// Indices of the coordinates that frame f's steps hold.
std::set<int> coordinates_of(const ModelSpec& spec, const Frame& f) {
  std::set<int> out;
  for (const auto& s : f.steps)
    for (std::size_t k = 0; k < spec.q.size(); ++k)
      if (s.amount.has(spec.q[k])) out.insert(static_cast<int>(k));
  return out;
}

}  // namespace

// Each leg: its contact exists, its mount is a frame above the contact's
// frame, turned about z only by a constant; the coordinates of the frames
// below the mount down to the foot are consecutive.
void ModelReader::check_legs() {
  std::map<std::string, const Frame*> frame_of;
  for (const auto& f : spec_.frames) frame_of[f.name] = &f;
  std::set<std::string> used_contacts;
  for (auto& leg : spec_.legs) {
    const auto c = std::find_if(spec_.contacts.begin(), spec_.contacts.end(), [&](const Contact& x) { return x.name == leg.contact; });
    if (c == spec_.contacts.end()) {
      error(leg.contact_where, "leg '" + leg.name + "': '" + leg.contact + "' is not a contact of the model");
      continue;
    }
    if (!used_contacts.insert(leg.contact).second) {
      error(leg.contact_where, "leg '" + leg.name + "': contact '" + leg.contact + "' is the foot of another leg already");
      continue;
    }
    leg.contact_index = static_cast<int>(c - spec_.contacts.begin());
    const auto mount = frame_of.find(leg.mount);
    if (mount == frame_of.end()) {
      error(leg.mount_where, "leg '" + leg.name + "': unknown frame '" + leg.mount + "'");
      continue;
    }
    // the frames from the foot's up to (not including) the mount
    std::set<int> coordinates;
    bool found = false;
    for (std::string f = c->frame; f != "world";) {
      if (f == leg.mount) {
        found = true;
        break;
      }
      const Frame& frame = *frame_of.at(f);
      const std::set<int> own = coordinates_of(spec_, frame);
      coordinates.insert(own.begin(), own.end());
      f = frame.parent;
    }
    if (!found) {
      error(leg.mount_where, "leg '" + leg.name + "': frame '" + leg.mount + "' is not above the foot's frame '" + c->frame + "'");
      continue;
    }
    if (!coordinates_of(spec_, *mount->second).empty()) {
      error(leg.mount_where, "leg '" + leg.name + "': the mount frame '" + leg.mount + "' moves with a coordinate; a mount is fixed");
      continue;
    }
    if (coordinates.empty() || *coordinates.rbegin() - *coordinates.begin() + 1 != static_cast<int>(coordinates.size())) {
      error(leg.where, "leg '" + leg.name + "': the coordinates from the mount to the foot must be consecutive (list them together)");
      continue;
    }
    leg.first_coordinate = *coordinates.begin();
    leg.n_coordinates = static_cast<int>(coordinates.size());
    // the mount's turn: its rotations, every one about z, by constants
    ex turn = 0;
    bool about_z = true;
    for (const auto& s : mount->second->steps)
      if (s.kind == Step::Kind::Rotation) {
        if (s.axis != 2 && !s.amount.is_zero()) about_z = false;
        if (s.axis == 2) turn += s.amount;
      }
    bool runtime = false;
    for (const auto& p : spec_.parameters)
      if (p.runtime && turn.has(p.symbol)) runtime = true;
    if (!about_z || runtime) {
      error(leg.mount_where, "leg '" + leg.name + "': the mount frame '" + leg.mount +
                                 "' must be turned about z only, by an angle that is not a runtime parameter");
      continue;
    }
    leg.mount_angle = rounded_at_defaults(turn);
  }
}

}  // namespace tripodyn::gen::detail
