// URDF -> model file (see urdf_import.hpp). The file is read by
// urdf_xml_scan.cpp and urdf_read.cpp (every number from its attribute
// text); here the tree is checked, links joined by fixed joints are merged
// into the nearest link a movable joint (or the root) carries, and the
// model file is written and read back by the model reader.

#include "tripodyn/gen/urdf_import.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "parse/model_reader.hpp"  // the format's name rules, limits and inertia test
#include "tripodyn/gen/model_parser.hpp"
#include "tripodyn/gen/text_files.hpp"
#include "urdf_inertia.hpp"
#include "urdf_numbers.hpp"
#include "urdf_reader.hpp"

namespace tripodyn::gen {
namespace {

using namespace urdf_detail;

/// A URDF name as a model-file name (docs/model-format.md, "Names"): other
/// characters than letters, digits and _ become _, runs of _ one _, no _ in
/// front, "n" before a digit, at most the longest name; a name the format
/// reserves (a C++ keyword, a function of expressions, ...) gets a _ after it.
std::string identifier(const std::string& name) {
  std::string id;
  for (char c : name) {
    const char d = std::isalnum(static_cast<unsigned char>(c)) && static_cast<unsigned char>(c) < 0x80 ? c : '_';
    if (d == '_' && (id.empty() || id.back() == '_')) continue;
    id += d;
  }
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "n" + id;
  if (id.size() > detail::kMaxNameLength - 1) id.resize(detail::kMaxNameLength - 1);
  while (id.size() > 1 && id.back() == '_') id.pop_back();
  const bool reserved = !detail::name_problem(id).empty() || detail::ginac_constants().count(id) ||
                        detail::expression_functions().count(id) || id == "pi";
  return reserved ? id + "_" : id;
}

/// URDF text as a one-line double-quoted YAML scalar: printable ASCII, no
/// quote or backslash (a name holding &#10; or ": " stays inside the value).
std::string quoted(const std::string& text) {
  std::string s;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    s += u < 0x20 || u >= 0x7f || c == '"' || c == '\\' ? '_' : c;
    if (s.size() >= 200) break;
  }
  return "\"" + s + "\"";
}

/// The steps of a URDF origin: Tx Ty Tz Rz(yaw) Ry(pitch) Rx(roll), the
/// angles as the file gives them (no conversion, so none is rounded), zeros left out.
void origin_steps(const Origin& o, std::vector<std::string>& steps) {
  const std::array<std::pair<const char*, double>, 6> all = {
      {{"tx", o.xyz[0]}, {"ty", o.xyz[1]}, {"tz", o.xyz[2]}, {"rz", o.rpy[2]}, {"ry", o.rpy[1]}, {"rx", o.rpy[0]}}};
  for (const auto& [key, v] : all)
    if (v != 0) steps.push_back(fmt::format("{{{}: {}}}", key, number_text(v)));
}

/// sign * q + offset as an expression of the model format.
std::string amount(const std::string& q, double sign, double offset) {
  std::string s = (sign < 0 ? "-" : "") + q;
  if (offset > 0) s += " + " + number_text(offset);
  if (offset < 0) s += " - " + number_text(-offset);
  return s;
}

/// The motion of a joint: `kind` 'r' (rotation) or 't' (translation) by
/// sign * q + offset about or along the unit `axis`. An axis of the frame is
/// one step; any other axis is turned onto z first (Rz(phi) Ry(theta)) and back after.
void motion_steps(char kind, const std::array<double, 3>& a, const std::string& q, double sign, double offset,
                  std::vector<std::string>& steps) {
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    if (a[static_cast<std::size_t>(j)] == 0 && a[static_cast<std::size_t>(k)] == 0) {
      const double s = a[static_cast<std::size_t>(i)] < 0 ? -1 : 1;
      steps.push_back(fmt::format("{{{}{}: {}}}", kind, "xyz"[i], amount(q, s * sign, s * offset)));
      return;
    }
  }
  const double phi = std::atan2(a[1], a[0]), theta = std::acos(std::clamp(a[2], -1.0, 1.0));
  steps.push_back(fmt::format("{{rz: {}}}", number_text(phi)));
  steps.push_back(fmt::format("{{ry: {}}}", number_text(theta)));
  steps.push_back(fmt::format("{{{}z: {}}}", kind, amount(q, sign, offset)));
  steps.push_back(fmt::format("{{ry: {}}}", number_text(-theta)));
  steps.push_back(fmt::format("{{rz: {}}}", number_text(-phi)));
}

/// The model reader's reason why a tensor is no rigid body's, for a URDF link.
std::string urdf_wording(std::string why) {
  const std::string defaults = " at the default parameters";
  if (const auto at = why.find(defaults); at != std::string::npos) why.erase(at, defaults.size());
  if (!why.empty() && why.find("no rigid body") == std::string::npos) why += " (no rigid body has it)";
  return why;
}

std::string steps_text(const std::vector<std::string>& steps) {
  std::string list;
  for (const auto& s : steps) list += (list.empty() ? "" : ", ") + s;
  return list.empty() ? "{tx: 0}" : list;  // a frame at its parent's origin
}

/// Builds the model file from a robot read by read_urdf_robot().
class Importer {
 public:
  Importer(const Robot& robot, const UrdfImportOptions& options, const std::string& file, UrdfImportResult& result)
      : robot_(robot), options_(options), file_(file), result_(result) {}

  std::optional<std::string> run() {
    if (!tree() || !coordinates() || !frames() || !bodies()) return std::nullopt;
    return write();
  }

  /// Where in the URDF a name of the written model comes from (for the model reader's messages).
  std::map<std::string, Place> origin_of;

 private:
  const Robot& robot_;
  const UrdfImportOptions& options_;
  const std::string& file_;
  UrdfImportResult& result_;

  std::map<std::string, std::size_t> link_index_;
  std::vector<int> parent_joint_;                // per link: the joint whose child it is, -1 for the root
  std::vector<std::size_t> order_;               // links, parents before children
  std::size_t root_ = 0;
  std::vector<std::size_t> host_;                // per link: the link it is merged into
  std::vector<std::vector<const Origin*>> chain_;  // per link: the fixed origins from its host to it
  std::vector<std::string> frame_of_;            // per host link: its frame name
  struct Coordinate {
    std::string name;
    double sign = 1, offset = 0;
  };
  std::vector<Coordinate> coordinate_of_;        // per joint (name empty for a fixed joint)
  std::vector<std::string> coordinate_lines_, frame_lines_, body_lines_;

  bool error(Place at, std::string message) {
    result_.diagnostics.push_back({file_, at.line, at.column, std::move(message)});
    return false;
  }
  std::string line_of(Place p) const { return "line " + std::to_string(p.line); }

  bool tree();
  bool coordinates();
  bool check_coordinate_paths();
  bool frames();
  bool bodies();
  std::string write() const;
};

bool Importer::tree() {
  const auto& links = robot_.links;
  for (std::size_t i = 0; i < links.size(); ++i) link_index_[links[i].name] = i;
  parent_joint_.assign(links.size(), -1);
  for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
    const Joint& x = robot_.joints[j];
    for (const std::string* l : {&x.parent, &x.child})
      if (!link_index_.count(*l))
        return error(x.where, "joint '" + x.name + "': unknown " + (l == &x.parent ? "parent" : "child") + " link '" + *l + "'");
    const std::size_t c = link_index_.at(x.child);
    if (parent_joint_[c] >= 0) {
      const Joint& first = robot_.joints[static_cast<std::size_t>(parent_joint_[c])];
      return error(x.where, "joint '" + x.name + "': link '" + x.child + "' is already the child of joint '" + first.name + "' (" +
                                line_of(first.where) + "): kinematic loops are not supported");
    }
    parent_joint_[c] = static_cast<int>(j);
  }
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < links.size(); ++i)
    if (parent_joint_[i] < 0) roots.push_back(i);
  if (links.empty()) return error(robot_.root_where, "the robot has no link");
  if (roots.size() > 1)
    return error(links[roots[1]].where, "link '" + links[roots[1]].name + "' is a second root (no joint has it as child; link '" +
                                            links[roots[0]].name + "' is the first): a URDF robot is one tree");
  if (roots.empty()) return error(robot_.root_where, "every link is the child of a joint: the joints form a loop");
  root_ = roots[0];
  // parents before children, children in the order of the file's joints
  std::vector<std::vector<std::size_t>> children(links.size());
  for (const Joint& x : robot_.joints) children[link_index_.at(x.parent)].push_back(link_index_.at(x.child));
  order_ = {root_};
  for (std::size_t k = 0; k < order_.size(); ++k)
    for (std::size_t c : children[order_[k]]) order_.push_back(c);
  if (order_.size() != links.size())
    for (std::size_t i = 0; i < links.size(); ++i)
      if (std::find(order_.begin(), order_.end(), i) == order_.end())
        return error(links[i].where, "link '" + links[i].name + "' is not connected to the root link '" + links[root_].name +
                                         "' (its joints form a loop)");
  // each link's host: itself if a movable joint carries it (or it is the root), else its parent's host
  host_.assign(links.size(), 0);
  chain_.assign(links.size(), {});
  for (std::size_t l : order_) {
    host_[l] = l;
    if (parent_joint_[l] < 0) continue;
    const Joint& x = robot_.joints[static_cast<std::size_t>(parent_joint_[l])];
    if (x.type != "fixed") continue;
    const std::size_t p = link_index_.at(x.parent);
    host_[l] = host_[p];
    chain_[l] = chain_[p];
    chain_[l].push_back(&x.origin);
  }
  return true;
}

bool Importer::coordinates() {
  const auto& joints = robot_.joints;
  std::map<std::string, std::size_t> joint_index;
  for (std::size_t j = 0; j < joints.size(); ++j) joint_index[joints[j].name] = j;
  coordinate_of_.assign(joints.size(), {});
  std::map<std::string, Place> taken;
  const auto take = [&](const std::string& q, Place at, const std::string& what) {
    if (const auto [first, fresh] = taken.emplace(q, at); !fresh)
      return error(at, what + ": its name as a coordinate name, '" + q + "', is taken (" + line_of(first->second) + ")");
    origin_of[q] = at;
    return true;
  };
  const std::string base = identifier(robot_.links[root_].name);
  if (options_.floating_base)
    for (const char* c : {"x", "y", "z", "yaw", "pitch", "roll"}) {
      const std::string q = base + "_" + c;
      if (!take(q, robot_.links[root_].where, "the floating base")) return false;
      coordinate_lines_.push_back(fmt::format("  - {}: \"floating base {}\"", q, c));
    }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const Joint& x = joints[j];
    if (x.type == "fixed" || x.mimic) continue;
    const std::string q = identifier(x.name);
    if (!take(q, x.where, "joint '" + x.name + "'")) return false;
    coordinate_of_[j].name = q;
    coordinate_lines_.push_back(fmt::format("  - {}: {}", q, quoted(x.type + " joint " + x.name + " (" + x.parent + " -> " + x.child + ")")));
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const Joint& x = joints[j];
    if (x.type == "fixed" || !x.mimic) continue;
    const Mimic& m = *x.mimic;
    const std::string what = "joint '" + x.name + "' mimics '" + m.joint + "'";
    const auto of = joint_index.find(m.joint);
    if (of == joint_index.end()) return error(m.where, what + ", which is not a joint of the robot");
    const Joint& y = joints[of->second];
    if (y.type == "fixed") return error(m.where, what + ", a fixed joint");
    if (y.mimic) return error(m.where, what + ", which is itself a mimic joint (give the joint it mimics)");
    if ((x.type == "prismatic") != (y.type == "prismatic"))
      return error(m.where, what + ": one slides and the other turns, and a coordinate is either an angle or a length");
    if (m.multiplier != 1 && m.multiplier != -1)
      return error(m.where, what + " with multiplier " + number_text(m.multiplier) +
                                ": a model coordinate drives a joint as +q or -q (docs/model-format.md, the rules on coordinates)");
    coordinate_of_[j] = {coordinate_of_[of->second].name, m.multiplier, m.offset};
  }
  const std::size_t n = coordinate_lines_.size();
  if (n > detail::kMaxCoordinates)
    return error(robot_.root_where, "the robot has " + std::to_string(n) + " coordinates" +
                                        (options_.floating_base ? " (6 of them the floating base)" : "") + ", more than the limit of " +
                                        std::to_string(detail::kMaxCoordinates) + " of a model");
  if (n == 0)
    return error(robot_.root_where,
                 "the robot has no revolute, continuous or prismatic joint (and no --floating-base): a model needs a coordinate");
  return check_coordinate_paths();
}

/// A coordinate drives at most one joint on each path from the root (a mimic
/// joint below the joint it mimics would need a second step of it).
bool Importer::check_coordinate_paths() {
  for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
    const std::string& q = coordinate_of_[j].name;
    if (q.empty()) continue;
    for (int k = parent_joint_[link_index_.at(robot_.joints[j].parent)]; k >= 0;
         k = parent_joint_[link_index_.at(robot_.joints[static_cast<std::size_t>(k)].parent)])
      if (coordinate_of_[static_cast<std::size_t>(k)].name == q)
        return error(robot_.joints[j].mimic ? robot_.joints[j].mimic->where : robot_.joints[j].where,
                     "joint '" + robot_.joints[j].name + "' and joint '" + robot_.joints[static_cast<std::size_t>(k)].name +
                         "' above it move with one coordinate: a coordinate may drive one joint of each path from the root");
  }
  return true;
}

bool Importer::frames() {
  const auto& links = robot_.links;
  frame_of_.assign(links.size(), "");
  std::map<std::string, std::size_t> first_with;
  for (std::size_t l : order_) {
    if (host_[l] != l) continue;
    const std::string id = l == root_ && !options_.floating_base ? "world" : identifier(links[l].name);
    if (id == "world" && l != root_) return error(links[l].where, "link '" + links[l].name + "': the name 'world' is only for the root link");
    if (const auto [first, fresh] = first_with.emplace(id, l); !fresh)
      return error(links[l].where, "link '" + links[l].name + "': its name as a model name, '" + id + "', is that of link '" +
                                       links[first->second].name + "' (" + line_of(links[first->second].where) + ")");
    frame_of_[l] = id;
    origin_of[id] = links[l].where;
  }
  if (first_with.size() - (options_.floating_base ? 0 : 1) > detail::kMaxFrames)
    return error(robot_.root_where, "the robot has " + std::to_string(first_with.size()) + " links that move (after merging those on fixed joints), more than the limit of " +
                                        std::to_string(detail::kMaxFrames) + " frames of a model");
  if (options_.floating_base) {
    std::string list;
    for (const char* c : {"x", "y", "z", "yaw", "pitch", "roll"}) list += (list.empty() ? "" : ", ") + frame_of_[root_] + "_" + c;
    frame_lines_.push_back(fmt::format("  - {{name: {}, parent: world, floating: [{}]}}", frame_of_[root_], list));
  }
  for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
    const Joint& x = robot_.joints[j];
    if (x.type == "fixed") continue;
    const std::size_t p = link_index_.at(x.parent), c = link_index_.at(x.child);
    std::vector<std::string> steps;
    for (const Origin* o : chain_[p]) origin_steps(*o, steps);  // the fixed joints between the parent's host and the parent
    origin_steps(x.origin, steps);
    const Coordinate& q = coordinate_of_[j];
    motion_steps(x.type == "prismatic" ? 't' : 'r', x.axis, q.name, q.sign, q.offset, steps);
    frame_lines_.push_back(fmt::format("  - {{name: {}, parent: {}, steps: [{}]}}", frame_of_[c], frame_of_[host_[p]], steps_text(steps)));
  }
  return true;
}

bool Importer::bodies() {
  const auto& links = robot_.links;
  std::vector<std::vector<PlacedInertial>> parts(links.size());
  std::vector<bool> warned(links.size(), false);
  for (std::size_t l : order_) {
    if (!links[l].inertial || (host_[l] == root_ && !options_.floating_base)) continue;  // a fixed root is the world
    const Inertial& in = *links[l].inertial;
    const bool zero_tensor = std::all_of(in.inertia.begin(), in.inertia.end(), [](double v) { return v == 0; });
    if (!zero_tensor) {
      if (const std::string why = urdf_wording(detail::inertia_problem(in.inertia)); !why.empty()) {
        const std::string message = "link '" + links[l].name + "': " + why;
        if (options_.strict) return error(in.where, message + "; --strict refuses it");
        result_.warnings.push_back({file_, in.where.line, in.where.column, message + "; used as given", true});
        warned[host_[l]] = true;
      }
    }
    if (in.mass == 0 && zero_tensor) continue;
    parts[host_[l]].push_back(place_inertial(in, chain_[l]));
  }
  for (std::size_t l : order_) {
    if (parts[l].empty()) continue;
    const PlacedInertial b = merge_inertials(parts[l]);
    const bool zero_tensor = std::all_of(b.inertia.begin(), b.inertia.end(), [](double v) { return v == 0; });
    const std::string why = zero_tensor ? "" : urdf_wording(detail::inertia_problem(b.inertia));
    if (!why.empty() && !warned[l]) {
      const std::string message = "link '" + links[l].name + "' with the links fixed to it: " + why;
      if (options_.strict) return error(links[l].where, message + "; --strict refuses it");
      result_.warnings.push_back({file_, links[l].where.line, links[l].where.column, message + "; used as given", true});
    }
    const Mat3& I = b.inertia;
    std::string inertia;
    if (I[1] == 0 && I[2] == 0 && I[5] == 0) {
      if (!zero_tensor) inertia = fmt::format(", inertia: {{diag: [{}]}}", numbers_text({I[0], I[4], I[8]}, ", "));
    } else {
      inertia = fmt::format(", inertia: [[{}], [{}], [{}]]", numbers_text({I[0], I[1], I[2]}, ", "),
                            numbers_text({I[1], I[4], I[5]}, ", "), numbers_text({I[2], I[5], I[8]}, ", "));
    }
    const std::string name = identifier(links[l].name);
    origin_of[name] = links[l].inertial ? links[l].inertial->where : links[l].where;
    body_lines_.push_back(fmt::format("  - {{name: {}, frame: {}, mass: {}, com: [{}]{}{}}}", name, frame_of_[l], number_text(b.mass),
                                      numbers_text({b.com[0], b.com[1], b.com[2]}, ", "), inertia,
                                      why.empty() && b.mass > 0 ? "" : ", unchecked: true"));
  }
  if (body_lines_.empty()) return error(robot_.root_where, "no link that moves has an <inertial> with a mass: a model needs a body");
  if (body_lines_.size() > detail::kMaxBodies)
    return error(robot_.root_where, "the robot has " + std::to_string(body_lines_.size()) + " bodies (after merging), more than the limit of " +
                                        std::to_string(detail::kMaxBodies) + " of a model");
  return true;
}

std::string Importer::write() const {
  std::ostringstream y;
  y << "# Imported from " << quoted(file_) << " by tripodyn-gen --from-urdf" << (options_.floating_base ? " --floating-base" : "")
    << ".\n# Each link a movable joint carries is a frame, each revolute, continuous or prismatic joint a\n"
    << "# coordinate (in the order of the file; a mimic joint moves with the joint it mimics); each frame's\n"
    << "# steps are the origins of the fixed joints above it, its joint's origin, then the joint's motion.\n"
    << "# Links on fixed joints are merged into the body of the link that carries them.\n";
  y << "model: " << identifier(robot_.name.empty() ? "robot" : robot_.name) << "\n";
  y << "description: " << quoted(robot_.name + ", imported from URDF") << "\n";
  std::array<double, 3> g = {0, 0, -options_.gravity};
  if (robot_.gravity) g = *robot_.gravity;
  if (g[0] == 0 && g[1] == 0) {
    y << "parameters:\n  g: {value: " << number_text(-g[2]) << ", doc: gravity" << (robot_.gravity ? "" : " (URDF does not give it)") << "}\n";
    y << "gravity: [0, 0, -g]\n";
  } else {
    y << "gravity: [" << numbers_text({g[0], g[1], g[2]}, ", ") << "]\n";
  }
  y << "coordinates:\n";
  for (const auto& c : coordinate_lines_) y << c << "\n";
  y << "frames:\n";
  for (const auto& f : frame_lines_) y << f << "\n";
  y << "bodies:\n";
  for (const auto& b : body_lines_) y << b << "\n";
  if (!options_.functions.empty()) {
    y << "functions: [";
    for (std::size_t i = 0; i < options_.functions.size(); ++i) y << (i ? ", " : "") << quoted(options_.functions[i]);
    y << "]\n";
  }
  return y.str();
}

/// The model reader's message on the written file, placed in the URDF: at
/// the link, joint or inertial its first quoted name comes from.
Diagnostic placed(const Diagnostic& d, const Importer& importer, const std::string& file) {
  const std::size_t open = d.message.find('\'');
  const std::size_t close = open == std::string::npos ? open : d.message.find('\'', open + 1);
  if (close != std::string::npos)
    if (const auto at = importer.origin_of.find(d.message.substr(open + 1, close - open - 1)); at != importer.origin_of.end())
      return {file, at->second.line, at->second.column, d.message};
  return {file, 1, 1, d.message};
}

/// One line per message: a name from the file may hold a newline (&#10;) or another control character.
void one_line(Diagnostics& list) {
  for (auto& d : list)
    for (auto& c : d.message)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
}

/// import_urdf_text() before its messages are made one line each.
UrdfImportResult import_checked_text(const std::string& text, const UrdfImportOptions& options, const std::string& shown) {
  UrdfImportResult result;
  if (text.size() > kMaxUrdfBytes) {
    result.diagnostics.push_back({shown, 1, 1, "the file is too large (more than " + std::to_string(kMaxUrdfBytes) +
                                                   " bytes; a URDF file has at most " + std::to_string(kMaxUrdfBytes) + ")"});
    return result;
  }
  if (auto d = xml_structure_problem(text, shown)) {
    result.diagnostics.push_back(*d);
    return result;
  }
  const std::optional<Robot> robot = read_urdf_robot(text, shown, result.diagnostics);
  if (!robot) return result;
  Importer importer(*robot, options, shown, result);
  std::optional<std::string> yaml = importer.run();
  if (!yaml) return result;
  // What the model reader refuses (a joint that moves no mass, say) is the robot's: said at its place in the URDF.
  const ParseResult check = parse_model_text(*yaml, shown);
  for (const auto& d : check.diagnostics) result.diagnostics.push_back(placed(d, importer, shown));
  if (check.model) result.yaml = std::move(yaml);
  return result;
}

}  // namespace

UrdfImportResult import_urdf_text(const std::string& text, const UrdfImportOptions& options, const std::string& shown) {
  UrdfImportResult result = import_checked_text(text, options, shown);
  one_line(result.diagnostics);
  one_line(result.warnings);
  return result;
}

UrdfImportResult import_urdf_file(const std::string& path, const UrdfImportOptions& options, const std::string& display_name) {
  const std::string shown = display_name.empty() ? path : display_name;
  const BoundedRead read = read_bounded_file(path, kMaxUrdfBytes, "a URDF file");
  if (!read.text) {
    UrdfImportResult result;
    const int at = read.problem == "cannot open the file" ? 0 : 1;
    result.diagnostics.push_back({shown, at, at, read.problem});
    return result;
  }
  return import_urdf_text(*read.text, options, shown);
}

}  // namespace tripodyn::gen
